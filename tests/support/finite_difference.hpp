#pragma once
// The one finite-difference helper every derivative test uses: central differences of a vector
// function, compared against an analytic Jacobian with a tolerance relative to its scale.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <string>

namespace lgp::test {

/// Central-difference Jacobian of f at x (rows = f(x).size(), cols = x.size()).
inline Eigen::MatrixXd numericJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x,
    double eps = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  Eigen::VectorXd xp = x, xm = x;
  for (int i = 0; i < x.size(); ++i) {
    xp[i] = x[i] + eps;
    xm[i] = x[i] - eps;
    J.col(i) = (f(xp) - f(xm)) / (2 * eps);
    xp[i] = xm[i] = x[i];
  }
  return J;
}

/// Expects |analytic - numeric|_max <= tol * max(1, |numeric|_max).
inline ::testing::AssertionResult jacobianNear(const Eigen::MatrixXd& analytic,
                                               const Eigen::MatrixXd& numeric, double tol = 1e-5) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols())
    return ::testing::AssertionFailure()
           << "shape " << analytic.rows() << "x" << analytic.cols() << " vs numeric "
           << numeric.rows() << "x" << numeric.cols();
  const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
  const double err = (analytic - numeric).cwiseAbs().maxCoeff();
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  Eigen::Index r, c;
  (analytic - numeric).cwiseAbs().maxCoeff(&r, &c);
  return ::testing::AssertionFailure()
         << "max error " << err << " at (" << r << "," << c << "): analytic " << analytic(r, c)
         << " numeric " << numeric(r, c) << "\nanalytic:\n"
         << analytic << "\nnumeric:\n"
         << numeric;
}

}  // namespace lgp::test
