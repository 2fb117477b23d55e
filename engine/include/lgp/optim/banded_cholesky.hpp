#pragma once
// Cholesky factorization A = L L^T of a symmetric positive definite band matrix, in place.
// Eigen 3.4 has no banded factorization (Eigen::BandMatrix is storage only, and its sparse
// solvers do not exploit a band), so KOMO-shaped Newton matrices (k-th order coupling of T time
// slices of d dofs, half-bandwidth (k+1) d - 1) get this hand-written one: O(n b^2) flops with
// no fill outside the band and contiguous inner loops.

#include <vector>

#include "lgp/core/types.hpp"

namespace lgp::optim {

class BandedCholesky {
 public:
  /// n x n matrix with half-bandwidth b (A(i, j) = 0 for |i - j| > b); all entries zero.
  void resize(int n, int bandwidth);
  int rows() const { return n_; }
  int bandwidth() const { return b_; }

  /// Lower band storage, column-major: column j holds A(j .. j + b, j) contiguously, so
  /// A(i, j) for 0 <= i - j <= b is data()[j * (b + 1) + (i - j)]. Entries past row n - 1 are
  /// padding and ignored.
  double* data() { return band_.data(); }
  const double* data() const { return band_.data(); }
  double& lower(int i, int j) { return band_[static_cast<size_t>(j) * (b_ + 1) + (i - j)]; }
  double lower(int i, int j) const { return band_[static_cast<size_t>(j) * (b_ + 1) + (i - j)]; }
  void setZero();

  /// Overwrites the band with L. False (and the band is garbage) when a pivot is not positive
  /// or not finite, i.e. A is not numerically positive definite.
  bool factorize();

  /// Solves A x = b with the factor from factorize(); b is overwritten with x.
  void solveInPlace(VecX& b) const;

 private:
  int n_ = 0;
  int b_ = 0;
  std::vector<double> band_;
};

}  // namespace lgp::optim
