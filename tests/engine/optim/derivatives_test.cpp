// Every reference problem's Jacobian and term Hessian against central finite differences,
// through the one helper in tests/support.
#include <gtest/gtest.h>

#include "lgp/optim/test_problems.hpp"
#include "support/finite_difference.hpp"

namespace lgp::optim {
namespace {

// phi(x) and the dense Jacobian for either Jacobian format.
VecX terms(Problem& p, const VecX& x, MatX* J) {
  VecX phi;
  if (p.jacobianFormat() == JacobianFormat::kSparse) {
    SparseJacobian js;
    p.evaluateSparse(x, phi, &js);
    if (J) *J = MatX(js);
  } else {
    MatX jd;
    p.evaluate(x, phi, &jd);
    if (J) *J = jd;
  }
  return phi;
}

MatX hessian(Problem& p, const VecX& x, const VecX& w) {
  if (p.jacobianFormat() == JacobianFormat::kSparse) {
    SparseHessian h;
    p.termHessianSparse(x, w, h);
    const MatX upper = MatX(h).triangularView<Eigen::Upper>();
    return MatX(upper.selfadjointView<Eigen::Upper>());
  }
  MatX h;
  p.termHessian(x, w, h);
  return h;
}

void checkDerivatives(ReferenceProblem& ref) {
  Problem& p = *ref.problem;
  const int n = p.dimension();
  const int m = static_cast<int>(p.termTypes().size());
  // A point off the start, where no derivative vanishes by symmetry.
  VecX x = ref.x0 + 0.1 * VecX::LinSpaced(n, 0.3, 1.1);
  MatX J;
  terms(p, x, &J);
  const MatX numeric =
      test::numericJacobian([&](const VecX& y) { return terms(p, y, nullptr); }, x);
  EXPECT_TRUE(test::jacobianNear(J, numeric)) << ref.name << " Jacobian";

  // d/dx (J^T w) = sum_i w_i Hessian_i
  const VecX w = VecX::LinSpaced(m, -1.0, 2.0);
  const MatX H = hessian(p, x, w);
  const MatX numeric_h = test::numericJacobian(
      [&](const VecX& y) {
        MatX jy;
        terms(p, y, &jy);
        return VecX(jy.transpose() * w);
      },
      x);
  EXPECT_TRUE(test::jacobianNear(H, numeric_h, 1e-5)) << ref.name << " term Hessian";
  EXPECT_LE((H - H.transpose()).lpNorm<Eigen::Infinity>(), 1e-12) << ref.name;
}

TEST(ReferenceProblems, DerivativesMatchFiniteDifferences) {
  for (const std::string& name : referenceProblemNames()) {
    ReferenceProblem ref = makeReferenceProblem(name);
    checkDerivatives(ref);
  }
  ReferenceProblem trajectory = makeTrajectoryProblem(12, 4);
  checkDerivatives(trajectory);
}

TEST(ReferenceProblems, OptimaAreFeasibleAndHaveTheStatedCost) {
  for (const std::string& name : referenceProblemNames()) {
    ReferenceProblem ref = makeReferenceProblem(name);
    if (ref.optimalX.size() == 0) continue;
    const auto types = ref.problem->termTypes();
    const VecX phi = terms(*ref.problem, ref.optimalX, nullptr);
    double cost = 0.0;
    for (size_t i = 0; i < types.size(); ++i) {
      if (types[i] == TermType::kF) cost += phi[i];
      if (types[i] == TermType::kSos) cost += phi[i] * phi[i];
      if (types[i] == TermType::kEq) {
        EXPECT_NEAR(phi[i], 0.0, 1e-5) << name << " term " << i;
      }
      if (types[i] == TermType::kIneq) {
        EXPECT_LE(phi[i], 1e-5) << name << " term " << i;
      }
    }
    EXPECT_NEAR(cost, ref.optimalCost, 1e-5 * std::max(1.0, std::abs(ref.optimalCost))) << name;
  }
}

TEST(ReferenceProblems, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    makeReferenceProblem("hs999");
    FAIL() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("hs071"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lgp::optim
