#include "newton_system.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace lgp::optim::detail {

void NewtonSystem::setupDense(int n) {
  kind_ = LinearSolver::kDense;
  sparse_ = false;
  n_ = n;
  hDense_.setZero(n, n);
  aDense_.setZero(n, n);
  preallocateDenseFactor();
}

// Sizes the dense factor for n_ without a temporary Eigen::LLT(n), whose move-assignment copies
// fields that constructor leaves uninitialized (GCC 12's -Wmaybe-uninitialized under the
// sanitizers). Factorizing the zero matrix stops at the first pivot and leaves the factor's
// storage at n_ x n_, so later factorizations do not allocate.
void NewtonSystem::preallocateDenseFactor() { llt_.compute(aDense_); }

bool NewtonSystem::setupSparse(const SparseJacobian& J, const std::vector<char>& use_row,
                               const SparseHessian* extra, LinearSolver requested,
                               double bandedFillRatio) {
  sparse_ = true;
  n_ = static_cast<int>(J.cols());
  if (!assembler_.analyze(J, use_row, extra)) return false;
  const int b = assembler_.bandwidth();
  if (requested == LinearSolver::kAuto) {
    // A band Cholesky fills the whole band and nothing else; choose it when the band is not
    // much larger than the matrix itself (KOMO: ~1.2x), else let AMD ordering find less fill.
    const double band_entries = static_cast<double>(n_) * (b + 1);
    requested =
        band_entries <= bandedFillRatio * static_cast<double>(assembler_.pattern().nonZeros())
            ? LinearSolver::kBanded
            : LinearSolver::kSparse;
  }
  kind_ = requested;
  switch (kind_) {
    case LinearSolver::kBanded:
      assembler_.setLayout(GramAssembler::Layout::kBandLower);
      hBand_.assign(assembler_.valueCount(), 0.0);
      band_.resize(n_, b);
      break;
    case LinearSolver::kSparse:
      hSparse_ = assembler_.pattern();
      aSparse_ = hSparse_;
      ldlt_.analyzePattern(aSparse_);
      break;
    default:
      kind_ = LinearSolver::kDense;
      hSparse_ = assembler_.pattern();
      hDense_.setZero(n_, n_);
      aDense_.setZero(n_, n_);
      preallocateDenseFactor();
      break;
  }
  return true;
}

void NewtonSystem::assembleDense(const MatX& J, const VecX& w, const MatX* extra) {
  assert(!sparse_);
  const Eigen::Index m = J.rows();
  jw_.resize(m, n_);
  for (Eigen::Index r = 0; r < m; ++r) jw_.row(r) = std::sqrt(w[r]) * J.row(r);
  hDense_.setZero();
  hDense_.selfadjointView<Eigen::Lower>().rankUpdate(jw_.transpose());
  if (extra) hDense_.triangularView<Eigen::Lower>() += *extra;
}

void NewtonSystem::assembleSparse(const SparseJacobian& J, const VecX& w,
                                  const SparseHessian* extra) {
  assert(sparse_);
  if (kind_ == LinearSolver::kBanded) {
    assembler_.assemble(J, w, extra, hBand_.data());
    return;
  }
  assembler_.assemble(J, w, extra, hSparse_.valuePtr());
  if (kind_ == LinearSolver::kDense) hDense_ = MatX(hSparse_.transpose());  // lower triangle
}

double NewtonSystem::maxDiagonal() const {
  if (kind_ == LinearSolver::kDense) return n_ ? hDense_.diagonal().maxCoeff() : 0.0;
  const double* h = kind_ == LinearSolver::kBanded ? hBand_.data() : hSparse_.valuePtr();
  double d = 0.0;
  for (int p : assembler_.diagonalPositions()) d = std::max(d, h[p]);
  return d;
}

bool NewtonSystem::solve(double damping, const std::vector<char>& fixed, bool any_fixed,
                         const VecX& rhs, VecX& delta) {
  switch (kind_) {
    case LinearSolver::kDense: {
      aDense_.triangularView<Eigen::Lower>() = hDense_;
      aDense_.diagonal().array() += damping;
      if (any_fixed)
        for (int i = 0; i < n_; ++i)
          if (fixed[i]) {
            aDense_.row(i).head(i).setZero();
            aDense_.col(i).tail(n_ - i).setZero();
            aDense_(i, i) = 1.0;
          }
      llt_.compute(aDense_);
      if (llt_.info() != Eigen::Success) return false;
      delta = rhs;
      llt_.solveInPlace(delta);
      return delta.allFinite();
    }
    case LinearSolver::kSparse: {
      double* a = aSparse_.valuePtr();
      std::copy(hSparse_.valuePtr(), hSparse_.valuePtr() + hSparse_.nonZeros(), a);
      for (int p : assembler_.diagonalPositions()) a[p] += damping;
      if (any_fixed)
        for (int j = 0; j < n_; ++j)
          for (int p = aSparse_.outerIndexPtr()[j]; p < aSparse_.outerIndexPtr()[j + 1]; ++p) {
            const int i = aSparse_.innerIndexPtr()[p];
            if (fixed[i] || fixed[j]) a[p] = (i == j) ? 1.0 : 0.0;
          }
      ldlt_.factorize(aSparse_);
      if (ldlt_.info() != Eigen::Success) return false;
      // LDLT exists for indefinite matrices too; a descent direction needs D > 0.
      if (n_ > 0 && !(ldlt_.vectorD().minCoeff() > 0.0)) return false;
      delta = ldlt_.solve(rhs);
      return delta.allFinite();
    }
    case LinearSolver::kBanded: {
      double* band = band_.data();
      std::copy(hBand_.begin(), hBand_.end(), band);
      for (int p : assembler_.diagonalPositions()) band[p] += damping;
      const int b = band_.bandwidth();
      if (any_fixed)
        for (int f = 0; f < n_; ++f)
          if (fixed[f]) {
            for (int k = 1; k <= std::min(b, n_ - 1 - f); ++k) band_.lower(f + k, f) = 0.0;
            for (int j = std::max(0, f - b); j < f; ++j) band_.lower(f, j) = 0.0;
            band_.lower(f, f) = 1.0;
          }
      if (!band_.factorize()) return false;
      delta = rhs;
      band_.solveInPlace(delta);
      return delta.allFinite();
    }
    case LinearSolver::kAuto:
      break;
  }
  assert(false);
  return false;
}

}  // namespace lgp::optim::detail
