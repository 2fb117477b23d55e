#pragma once
// A constrained non-linear program in the paper's convention: a vector of terms phi(x), each one
// of four types,
//
//   min_x   sum_{i in f} phi_i(x)  +  sum_{i in sos} phi_i(x)^2
//   s.t.    phi_i(x) = 0   (i in eq),     phi_i(x) <= 0   (i in ineq),     lower <= x <= upper.
//
// The successor library (rai) uses exactly these four types. `sos` terms get a Gauss-Newton
// Hessian for free; a scalar `f` term needs second derivatives from the problem (termHessian) to
// get any curvature at all (without them the solver sees only its gradient and the damping).

#include <Eigen/SparseCore>
#include <cstdint>
#include <string_view>
#include <vector>

#include "lgp/core/types.hpp"

namespace lgp::optim {

enum class TermType : std::uint8_t {
  kF,     // scalar cost phi_i(x), added as is; its Jacobian row is its gradient
  kSos,   // sum-of-squares cost, contributes phi_i(x)^2
  kEq,    // equality constraint phi_i(x) = 0
  kIneq,  // inequality constraint phi_i(x) <= 0
};

/// "f", "sos", "eq", "ineq".
std::string_view termTypeName(TermType type);

/// Jacobian d phi / d x of a sparse problem: rows = terms, columns = variables, compressed.
using SparseJacobian = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
/// Symmetric second-derivative matrix of a sparse problem (n x n, column-major, compressed).
/// Only the upper triangle (row <= column) is read.
using SparseHessian = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Which evaluate function the solver calls.
enum class JacobianFormat : std::uint8_t {
  kDense,   // evaluate(): small problems, no sparsity bookkeeping at all
  kSparse,  // evaluateSparse(): large problems (trajectories), structure exploited
};

/// The problem the solver sees. evaluate*() may keep scratch data in the object (it is called
/// from one thread at a time), hence non-const. Exceptions thrown by a problem propagate out of
/// solve(); non-finite values do not throw but end the solve with a numerical-failure report.
class Problem {
 public:
  virtual ~Problem() = default;

  /// Number of variables n (>= 0; with none, the terms are evaluated once and reported).
  virtual int dimension() const = 0;

  /// Type of every term; its size m is the size of phi. Called once per solve.
  virtual std::vector<TermType> termTypes() const = 0;

  /// Box bounds. Return false (the default) for none; otherwise fill both vectors (size n),
  /// using +-infinity for unbounded components. lower <= upper is required.
  virtual bool bounds(VecX& lower, VecX& upper) const {
    (void)lower;
    (void)upper;
    return false;
  }

  virtual JacobianFormat jacobianFormat() const { return JacobianFormat::kDense; }

  /// Dense problems: phi (resized to m by the problem) and, when J is not null, the Jacobian
  /// (m x n). The solver passes the same objects back, so resizing is free after the first call.
  virtual void evaluate(const VecX& x, VecX& phi, MatX* J);

  /// Sparse problems: phi (m) and, when J is not null, the compressed m x n Jacobian. Keep its
  /// sparsity pattern fixed across calls (store structural zeros): the solver analyses the
  /// pattern once and, when it changes, has to analyse it again (Report::symbolicAnalyses).
  /// Fast way: build the pattern once, then overwrite J->valuePtr() in place.
  virtual void evaluateSparse(const VecX& x, VecX& phi, SparseJacobian* J);

  /// True when termHessian / termHessianSparse are implemented.
  virtual bool hasTermHessian() const { return false; }

  /// Second derivatives: H = sum_i weights_i * d^2 phi_i / dx^2 (n x n, symmetric; overwrite
  /// H, resizing it), weights of size m. The solver uses it for the curvature of f terms
  /// (weight 1) and, unless Options::useTermHessians is off, of all other terms (weights
  /// 2 phi_i for sos, multiplier estimates for constraints). A reference solver (IPOPT in
  /// `lgp bench nlp`) uses it for the exact Hessian of the Lagrangian.
  virtual void termHessian(const VecX& x, const VecX& weights, MatX& H);
  /// Sparse variant; the pattern must not depend on the weights (store structural zeros).
  virtual void termHessianSparse(const VecX& x, const VecX& weights, SparseHessian& H);
};

}  // namespace lgp::optim
