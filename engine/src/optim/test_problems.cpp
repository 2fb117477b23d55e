// The small dense reference set: Hock-Schittkowski problems and Rosenbrock, each with exact
// first and second derivatives. Numbering, start points and optima follow Hock & Schittkowski.
#include "lgp/optim/test_problems.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <utility>

#include "lgp/core/error.hpp"

namespace lgp::optim {

namespace {

using Eval = std::function<void(const VecX& x, VecX& phi, MatX* J)>;
// Adds sum_i w_i d^2 phi_i / dx^2 into H (H is zero on entry; fill both triangles).
using Hess = std::function<void(const VecX& x, const VecX& w, MatX& H)>;

constexpr TermType F = TermType::kF;
constexpr TermType SOS = TermType::kSos;
constexpr TermType EQ = TermType::kEq;
constexpr TermType INEQ = TermType::kIneq;
constexpr double kInf = std::numeric_limits<double>::infinity();

class SmallProblem final : public Problem {
 public:
  SmallProblem(int n, std::vector<TermType> types, Eval eval, Hess hess, VecX lo = {}, VecX hi = {})
      : n_(n),
        types_(std::move(types)),
        eval_(std::move(eval)),
        hess_(std::move(hess)),
        lo_(std::move(lo)),
        hi_(std::move(hi)) {}

  int dimension() const override { return n_; }
  std::vector<TermType> termTypes() const override { return types_; }
  bool bounds(VecX& lower, VecX& upper) const override {
    if (lo_.size() == 0) return false;
    lower = lo_;
    upper = hi_;
    return true;
  }
  void evaluate(const VecX& x, VecX& phi, MatX* J) override {
    const int m = static_cast<int>(types_.size());
    phi.resize(m);
    if (J) J->setZero(m, n_);
    eval_(x, phi, J);
  }
  bool hasTermHessian() const override { return true; }
  void termHessian(const VecX& x, const VecX& w, MatX& H) override {
    H.setZero(n_, n_);
    hess_(x, w, H);
  }

 private:
  int n_;
  std::vector<TermType> types_;
  Eval eval_;
  Hess hess_;
  VecX lo_, hi_;
};

VecX vec(std::initializer_list<double> v) {
  VecX r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) r[i++] = d;
  return r;
}

ReferenceProblem make(std::string name, std::string description, std::unique_ptr<Problem> p,
                      VecX x0, double f_opt, VecX x_opt) {
  ReferenceProblem r;
  r.name = std::move(name);
  r.description = std::move(description);
  r.problem = std::move(p);
  r.x0 = std::move(x0);
  r.optimalCost = f_opt;
  r.optimalX = std::move(x_opt);
  return r;
}

// 100 (x2 - x1^2)^2 + (1 - x1)^2 as two sos residuals; shared by HS1 and Rosenbrock.
void rosenbrockEval(const VecX& x, VecX& phi, MatX* J) {
  phi << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0];
  if (J) *J << -20.0 * x[0], 10.0, -1.0, 0.0;
}
void rosenbrockHess(const VecX&, const VecX& w, MatX& H) { H(0, 0) += -20.0 * w[0]; }

ReferenceProblem rosenbrock() {
  return make(
      "rosenbrock", "Rosenbrock, unconstrained, 2 sos",
      std::make_unique<SmallProblem>(2, std::vector{SOS, SOS}, rosenbrockEval, rosenbrockHess),
      vec({-1.2, 1.0}), 0.0, vec({1.0, 1.0}));
}

ReferenceProblem hs001() {
  return make("hs001", "HS1: Rosenbrock with bound x2 >= -1.5",
              std::make_unique<SmallProblem>(2, std::vector{SOS, SOS}, rosenbrockEval,
                                             rosenbrockHess, vec({-kInf, -1.5}), vec({kInf, kInf})),
              vec({-2.0, 1.0}), 0.0, vec({1.0, 1.0}));
}

ReferenceProblem hs006() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << 1.0 - x[0], 10.0 * (x[1] - x[0] * x[0]);
    if (J) *J << -1.0, 0.0, -20.0 * x[0], 10.0;
  };
  auto hess = [](const VecX&, const VecX& w, MatX& H) { H(0, 0) += -20.0 * w[1]; };
  return make("hs006", "HS6: 1 sos, 1 nonlinear eq",
              std::make_unique<SmallProblem>(2, std::vector{SOS, EQ}, eval, hess), vec({-1.2, 1.0}),
              0.0, vec({1.0, 1.0}));
}

ReferenceProblem hs007() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    const double s = 1.0 + x[0] * x[0];
    phi << std::log(s) - x[1], s * s + x[1] * x[1] - 4.0;
    if (J) *J << 2.0 * x[0] / s, -1.0, 4.0 * x[0] * s, 2.0 * x[1];
  };
  auto hess = [](const VecX& x, const VecX& w, MatX& H) {
    const double s = 1.0 + x[0] * x[0];
    H(0, 0) += w[0] * 2.0 * (1.0 - x[0] * x[0]) / (s * s) + w[1] * (4.0 + 12.0 * x[0] * x[0]);
    H(1, 1) += w[1] * 2.0;
  };
  return make("hs007", "HS7: f = log(1 + x1^2) - x2, 1 nonlinear eq",
              std::make_unique<SmallProblem>(2, std::vector{F, EQ}, eval, hess), vec({2.0, 2.0}),
              -std::sqrt(3.0), vec({0.0, std::sqrt(3.0)}));
}

ReferenceProblem hs014() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << x[0] - 2.0, x[1] - 1.0, x[0] - 2.0 * x[1] + 1.0, 0.25 * x[0] * x[0] + x[1] * x[1] - 1.0;
    if (J) *J << 1.0, 0.0, 0.0, 1.0, 1.0, -2.0, 0.5 * x[0], 2.0 * x[1];
  };
  auto hess = [](const VecX&, const VecX& w, MatX& H) {
    H(0, 0) += 0.5 * w[3];
    H(1, 1) += 2.0 * w[3];
  };
  const double s7 = std::sqrt(7.0);
  return make("hs014", "HS14: 2 sos, 1 linear eq, 1 quadratic ineq",
              std::make_unique<SmallProblem>(2, std::vector{SOS, SOS, EQ, INEQ}, eval, hess),
              vec({2.0, 2.0}), 9.0 - 2.875 * s7, vec({0.5 * (s7 - 1.0), 0.25 * (s7 + 1.0)}));
}

ReferenceProblem hs021() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << 0.1 * x[0], x[1], -100.0, -10.0 * x[0] + x[1] + 10.0;
    if (J) *J << 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, -10.0, 1.0;
  };
  auto hess = [](const VecX&, const VecX&, MatX&) {};
  return make("hs021", "HS21: 2 sos + constant f, 1 linear ineq, bounds",
              std::make_unique<SmallProblem>(2, std::vector{SOS, SOS, F, INEQ}, eval, hess,
                                             vec({2.0, -50.0}), vec({50.0, 50.0})),
              vec({-1.0, -1.0}), -99.96, vec({2.0, 0.0}));
}

ReferenceProblem hs028() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << x[0] + x[1], x[1] + x[2], x[0] + 2.0 * x[1] + 3.0 * x[2] - 1.0;
    if (J) *J << 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 3.0;
  };
  auto hess = [](const VecX&, const VecX&, MatX&) {};
  return make("hs028", "HS28: 2 sos, 1 linear eq",
              std::make_unique<SmallProblem>(3, std::vector{SOS, SOS, EQ}, eval, hess),
              vec({-4.0, 1.0, 1.0}), 0.0, vec({0.5, -0.5, 0.5}));
}

ReferenceProblem hs035() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * x[0] * x[0] + 2.0 * x[1] * x[1] +
               x[2] * x[2] + 2.0 * x[0] * x[1] + 2.0 * x[0] * x[2],
        x[0] + x[1] + 2.0 * x[2] - 3.0;
    if (J)
      *J << -8.0 + 4.0 * x[0] + 2.0 * x[1] + 2.0 * x[2], -6.0 + 4.0 * x[1] + 2.0 * x[0],
          -4.0 + 2.0 * x[2] + 2.0 * x[0], 1.0, 1.0, 2.0;
  };
  auto hess = [](const VecX&, const VecX& w, MatX& H) {
    Eigen::Matrix3d q;
    q << 4, 2, 2, 2, 4, 0, 2, 0, 2;
    H += w[0] * q;
  };
  return make("hs035", "HS35: quadratic f, 1 linear ineq, x >= 0",
              std::make_unique<SmallProblem>(3, std::vector{F, INEQ}, eval, hess, VecX::Zero(3),
                                             VecX::Constant(3, kInf)),
              vec({0.5, 0.5, 0.5}), 1.0 / 9.0, vec({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0}));
}

ReferenceProblem hs039() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << -x[0], x[1] - x[0] * x[0] * x[0] - x[2] * x[2], x[0] * x[0] - x[1] - x[3] * x[3];
    if (J)
      *J << -1.0, 0.0, 0.0, 0.0, -3.0 * x[0] * x[0], 1.0, -2.0 * x[2], 0.0, 2.0 * x[0], -1.0, 0.0,
          -2.0 * x[3];
  };
  auto hess = [](const VecX& x, const VecX& w, MatX& H) {
    H(0, 0) += -6.0 * x[0] * w[1] + 2.0 * w[2];
    H(2, 2) += -2.0 * w[1];
    H(3, 3) += -2.0 * w[2];
  };
  return make("hs039", "HS39: linear f, 2 nonlinear eq",
              std::make_unique<SmallProblem>(4, std::vector{F, EQ, EQ}, eval, hess),
              VecX::Constant(4, 2.0), -1.0, vec({1.0, 1.0, 0.0, 0.0}));
}

ReferenceProblem hs040() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << -x[0] * x[1] * x[2] * x[3], x[0] * x[0] * x[0] + x[1] * x[1] - 1.0,
        x[0] * x[0] * x[3] - x[2], x[3] * x[3] - x[1];
    if (J)
      *J << -x[1] * x[2] * x[3], -x[0] * x[2] * x[3], -x[0] * x[1] * x[3], -x[0] * x[1] * x[2],
          3.0 * x[0] * x[0], 2.0 * x[1], 0.0, 0.0,    //
          2.0 * x[0] * x[3], 0.0, -1.0, x[0] * x[0],  //
          0.0, -1.0, 0.0, 2.0 * x[3];
  };
  auto hess = [](const VecX& x, const VecX& w, MatX& H) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) {
          double p = -w[0];
          for (int k = 0; k < 4; ++k)
            if (k != i && k != j) p *= x[k];
          H(i, j) += p;
        }
    H(0, 0) += 6.0 * x[0] * w[1] + 2.0 * x[3] * w[2];
    H(1, 1) += 2.0 * w[1];
    H(0, 3) += 2.0 * x[0] * w[2];
    H(3, 0) += 2.0 * x[0] * w[2];
    H(3, 3) += 2.0 * w[3];
  };
  return make("hs040", "HS40: f = -x1 x2 x3 x4, 3 nonlinear eq",
              std::make_unique<SmallProblem>(4, std::vector{F, EQ, EQ, EQ}, eval, hess),
              VecX::Constant(4, 0.8), -0.25,
              vec({std::pow(2.0, -1.0 / 3.0), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12.0),
                   std::pow(2.0, -0.25)}));
}

ReferenceProblem hs043() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    const double a = x[0], b = x[1], c = x[2], d = x[3];
    phi << a * a + b * b + 2 * c * c + d * d - 5 * a - 5 * b - 21 * c + 7 * d,
        a * a + b * b + c * c + d * d + a - b + c - d - 8,
        a * a + 2 * b * b + c * c + 2 * d * d - a - d - 10,
        2 * a * a + b * b + c * c + 2 * a - b - d - 5;
    if (J)
      *J << 2 * a - 5, 2 * b - 5, 4 * c - 21, 2 * d + 7,  //
          2 * a + 1, 2 * b - 1, 2 * c + 1, 2 * d - 1,     //
          2 * a - 1, 4 * b, 2 * c, 4 * d - 1,             //
          4 * a + 2, 2 * b - 1, 2 * c, -1;
  };
  auto hess = [](const VecX&, const VecX& w, MatX& H) {
    H.diagonal() += w[0] * vec({2, 2, 4, 2}) + w[1] * vec({2, 2, 2, 2}) + w[2] * vec({2, 4, 2, 4}) +
                    w[3] * vec({4, 2, 2, 0});
  };
  return make("hs043", "HS43 (Rosen-Suzuki): quadratic f, 3 quadratic ineq",
              std::make_unique<SmallProblem>(4, std::vector{F, INEQ, INEQ, INEQ}, eval, hess),
              VecX::Zero(4), -44.0, vec({0.0, 1.0, 2.0, -1.0}));
}

ReferenceProblem hs048() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    phi << x[0] - 1.0, x[1] - x[2], x[3] - x[4], x.sum() - 5.0, x[2] - 2.0 * (x[3] + x[4]) + 3.0;
    if (J) *J << 1, 0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 0, 1, -1, 1, 1, 1, 1, 1, 0, 0, 1, -2, -2;
  };
  auto hess = [](const VecX&, const VecX&, MatX&) {};
  return make("hs048", "HS48: 3 sos, 2 linear eq",
              std::make_unique<SmallProblem>(5, std::vector{SOS, SOS, SOS, EQ, EQ}, eval, hess),
              vec({3.0, 5.0, -3.0, 2.0, -2.0}), 0.0, VecX::Ones(5));
}

ReferenceProblem hs071() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    const double s = x[0] + x[1] + x[2];
    phi << x[0] * x[3] * s + x[2], 25.0 - x.prod(), x.squaredNorm() - 40.0;
    if (J) {
      J->row(0) << x[3] * (2.0 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1.0, x[0] * s;
      J->row(1) << -x[1] * x[2] * x[3], -x[0] * x[2] * x[3], -x[0] * x[1] * x[3],
          -x[0] * x[1] * x[2];
      J->row(2) = 2.0 * x.transpose();
    }
  };
  auto hess = [](const VecX& x, const VecX& w, MatX& H) {
    Eigen::Matrix4d f = Eigen::Matrix4d::Zero();
    f(0, 0) = 2.0 * x[3];
    f(0, 1) = f(0, 2) = x[3];
    f(0, 3) = 2.0 * x[0] + x[1] + x[2];
    f(1, 3) = f(2, 3) = x[0];
    f = f + f.transpose().eval();
    f.diagonal() *= 0.5;
    Eigen::Matrix4d g = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) {
          double p = -1.0;
          for (int k = 0; k < 4; ++k)
            if (k != i && k != j) p *= x[k];
          g(i, j) = p;
        }
    H += w[0] * f + w[1] * g;
    H.diagonal().array() += 2.0 * w[2];
  };
  return make("hs071", "HS71: f = x1 x4 (x1 + x2 + x3) + x3, 1 ineq, 1 eq, bounds [1, 5]",
              std::make_unique<SmallProblem>(4, std::vector{F, INEQ, EQ}, eval, hess,
                                             VecX::Constant(4, 1.0), VecX::Constant(4, 5.0)),
              vec({1.0, 5.0, 5.0, 1.0}), 17.0140173, vec({1.0, 4.7429994, 3.8211503, 1.3794082}));
}

ReferenceProblem hs076() {
  auto eval = [](const VecX& x, VecX& phi, MatX* J) {
    const double a = x[0], b = x[1], c = x[2], d = x[3];
    phi << a * a + 0.5 * b * b + c * c + 0.5 * d * d - a * c + c * d - a - 3 * b + c - d,
        a + 2 * b + c + d - 5, 3 * a + b + 2 * c - d - 4, -b - 4 * c + 1.5;
    if (J)
      *J << 2 * a - c - 1, b - 3, 2 * c - a + d + 1, d + c - 1,  //
          1, 2, 1, 1, 3, 1, 2, -1, 0, -1, -4, 0;
  };
  auto hess = [](const VecX&, const VecX& w, MatX& H) {
    Eigen::Matrix4d q;
    q << 2, 0, -1, 0, 0, 1, 0, 0, -1, 0, 2, 1, 0, 0, 1, 1;
    H += w[0] * q;
  };
  return make("hs076", "HS76: quadratic f, 3 linear ineq, x >= 0",
              std::make_unique<SmallProblem>(4, std::vector{F, INEQ, INEQ, INEQ}, eval, hess,
                                             VecX::Zero(4), VecX::Constant(4, kInf)),
              VecX::Constant(4, 0.5), -103.0 / 22.0,
              vec({3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0}));
}

ReferenceProblem hs100() {
  const double r5 = std::sqrt(5.0), r3 = std::sqrt(3.0), r10 = std::sqrt(10.0);
  auto eval = [=](const VecX& x, VecX& phi, MatX* J) {
    phi << x[0] - 10.0, r5 * (x[1] - 12.0), x[2] * x[2], r3 * (x[3] - 11.0),
        r10 * x[4] * x[4] * x[4],
        7 * x[5] * x[5] + std::pow(x[6], 4) - 4 * x[5] * x[6] - 10 * x[5] - 8 * x[6],
        2 * x[0] * x[0] + 3 * std::pow(x[1], 4) + x[2] + 4 * x[3] * x[3] + 5 * x[4] - 127,
        7 * x[0] + 3 * x[1] + 10 * x[2] * x[2] + x[3] - x[4] - 282,
        23 * x[0] + x[1] * x[1] + 6 * x[5] * x[5] - 8 * x[6] - 196,
        4 * x[0] * x[0] + x[1] * x[1] - 3 * x[0] * x[1] + 2 * x[2] * x[2] + 5 * x[5] - 11 * x[6];
    if (J) {
      MatX& j = *J;
      j(0, 0) = 1.0;
      j(1, 1) = r5;
      j(2, 2) = 2.0 * x[2];
      j(3, 3) = r3;
      j(4, 4) = 3.0 * r10 * x[4] * x[4];
      j(5, 5) = 14 * x[5] - 4 * x[6] - 10;
      j(5, 6) = 4 * std::pow(x[6], 3) - 4 * x[5] - 8;
      j.row(6) << 4 * x[0], 12 * std::pow(x[1], 3), 1, 8 * x[3], 5, 0, 0;
      j.row(7) << 7, 3, 20 * x[2], 1, -1, 0, 0;
      j.row(8) << 23, 2 * x[1], 0, 0, 0, 12 * x[5], -8;
      j.row(9) << 8 * x[0] - 3 * x[1], 2 * x[1] - 3 * x[0], 4 * x[2], 0, 0, 5, -11;
    }
  };
  auto hess = [=](const VecX& x, const VecX& w, MatX& H) {
    H(2, 2) += 2.0 * w[2] + 20.0 * w[7] + 4.0 * w[9];
    H(4, 4) += 6.0 * r10 * x[4] * w[4];
    H(5, 5) += 14.0 * w[5] + 12.0 * w[8];
    H(5, 6) += -4.0 * w[5];
    H(6, 5) += -4.0 * w[5];
    H(6, 6) += 12.0 * x[6] * x[6] * w[5];
    H(0, 0) += 4.0 * w[6] + 8.0 * w[9];
    H(1, 1) += 36.0 * x[1] * x[1] * w[6] + 2.0 * w[8] + 2.0 * w[9];
    H(3, 3) += 8.0 * w[6];
    H(0, 1) += -3.0 * w[9];
    H(1, 0) += -3.0 * w[9];
  };
  return make("hs100", "HS100: 5 sos + polynomial f, 4 nonlinear ineq",
              std::make_unique<SmallProblem>(
                  7, std::vector{SOS, SOS, SOS, SOS, SOS, F, INEQ, INEQ, INEQ, INEQ}, eval, hess),
              vec({1.0, 2.0, 0.0, 4.0, 0.0, 1.0, 1.0}), 680.6300573,
              vec({2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227}));
}

struct Entry {
  const char* name;
  ReferenceProblem (*make)();
};

constexpr Entry kSet[] = {
    {"hs001", hs001}, {"hs006", hs006}, {"hs007", hs007},           {"hs014", hs014},
    {"hs021", hs021}, {"hs028", hs028}, {"hs035", hs035},           {"hs039", hs039},
    {"hs040", hs040}, {"hs043", hs043}, {"hs048", hs048},           {"hs071", hs071},
    {"hs076", hs076}, {"hs100", hs100}, {"rosenbrock", rosenbrock},
};

}  // namespace

std::vector<std::string> referenceProblemNames() {
  std::vector<std::string> names;
  for (const Entry& e : kSet) names.emplace_back(e.name);
  return names;
}

ReferenceProblem makeReferenceProblem(std::string_view name) {
  for (const Entry& e : kSet)
    if (name == e.name) return e.make();
  std::string known;
  for (const Entry& e : kSet) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw InputError("problem", "unknown reference problem '" + std::string(name) +
                                  "' (known: " + known + ", trajectory)");
}

}  // namespace lgp::optim
