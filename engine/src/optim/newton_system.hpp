#pragma once
// Internal to the solver: the Newton matrix H (Gauss-Newton plus optional term Hessians) and its
// factorization (H + damping I) on one of three paths. The symbolic work (pattern, bandwidth,
// ordering) happens in setup*(); assemble*() and solve() only move numbers.

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <vector>

#include "lgp/optim/banded_cholesky.hpp"
#include "lgp/optim/gram_assembler.hpp"
#include "lgp/optim/report.hpp"

namespace lgp::optim::detail {

class NewtonSystem {
 public:
  /// Dense problem: H is n x n dense, factorized with LLT.
  void setupDense(int n);
  /// Sparse problem: analyse the pattern of sum_{use_row} J_r^T J_r + extra and pick the path
  /// (`requested` kAuto decides between banded and sparse with `bandedFillRatio`). False when
  /// J's column indices are not sorted within rows.
  bool setupSparse(const SparseJacobian& J, const std::vector<char>& use_row,
                   const SparseHessian* extra, LinearSolver requested, double bandedFillRatio);

  LinearSolver kind() const { return kind_; }
  int bandwidth() const { return sparse_ ? assembler_.bandwidth() : -1; }
  bool needsSetup(const SparseJacobian& J, const SparseHessian* extra) const {
    return !assembler_.matchesJacobian(J) || !assembler_.matchesExtra(extra);
  }

  /// H = sum_r w[r] J_r^T J_r (+ extra, full symmetric). Dense problems; w >= 0.
  void assembleDense(const MatX& J, const VecX& w, const MatX* extra);
  /// Same for sparse problems (pattern as analysed).
  void assembleSparse(const SparseJacobian& J, const VecX& w, const SparseHessian* extra);

  /// Largest diagonal entry of the assembled H (scale for damping retries).
  double maxDiagonal() const;

  /// Factorizes H + damping I with the variables marked in `fixed` removed (their rows and
  /// columns replaced by the identity) and solves for rhs. False when the matrix is not
  /// numerically positive definite; delta is then unspecified.
  bool solve(double damping, const std::vector<char>& fixed, bool any_fixed, const VecX& rhs,
             VecX& delta);

 private:
  void preallocateDenseFactor();

  LinearSolver kind_ = LinearSolver::kDense;
  bool sparse_ = false;  // the problem is sparse (H assembled through assembler_)
  int n_ = 0;

  // Dense path (also used for small sparse problems forced to kDense).
  MatX hDense_, aDense_;
  Eigen::LLT<MatX> llt_;
  MatX jw_;  // sqrt(w)-scaled Jacobian rows (dense problems)

  // Sparse problems.
  GramAssembler assembler_;
  SparseHessian hSparse_;  // undamped H, upper triangle (sparse and dense paths)
  SparseHessian aSparse_;  // what is factorized
  Eigen::SimplicialLDLT<SparseHessian, Eigen::Upper, Eigen::AMDOrdering<int>> ldlt_;
  BandedCholesky band_;
  std::vector<double> hBand_;  // undamped H in band storage
};

}  // namespace lgp::optim::detail
