// The solver on problems with known answers: the Hock-Schittkowski set and Rosenbrock reach the
// literature optimum; infeasible, NaN and cancelled solves say so in the report.
#include "lgp/optim/solver.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

#include "lgp/optim/test_problems.hpp"

namespace lgp::optim {
namespace {

class ReferenceSet : public ::testing::TestWithParam<std::string> {};

// With the default options the optimum is met up to what a 1e-6 constraint tolerance allows
// (the cost moves by multiplier x violation).
TEST_P(ReferenceSet, ReachesLiteratureOptimum) {
  ReferenceProblem ref = makeReferenceProblem(GetParam());
  Options options;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  SCOPED_TRACE(report.summary());
  ASSERT_EQ(report.termination, Termination::kConverged) << report.message;
  EXPECT_NEAR(report.cost, ref.optimalCost, 1e-5 * std::max(1.0, std::abs(ref.optimalCost)));
  EXPECT_LE(report.maxEqViolation, options.constraintTolerance);
  EXPECT_LE(report.maxIneqViolation, options.constraintTolerance);
  if (ref.optimalX.size() > 0) {
    EXPECT_LE((x - ref.optimalX).lpNorm<Eigen::Infinity>(), 1e-4) << x.transpose();
  }
  // Bounds are respected at every accepted iterate, in particular the last.
  VecX lo, hi;
  if (ref.problem->bounds(lo, hi)) {
    EXPECT_TRUE((x.array() >= lo.array()).all());
    EXPECT_TRUE((x.array() <= hi.array()).all());
  }
  EXPECT_EQ(static_cast<int>(report.trace.size()), report.iterations);
}

// Tight tolerances reach the literature values to the digits they are printed with.
TEST_P(ReferenceSet, ReachesLiteratureOptimumTightly) {
  ReferenceProblem ref = makeReferenceProblem(GetParam());
  Options options;
  options.constraintTolerance = 1e-10;
  options.gradientTolerance = 1e-10;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  SCOPED_TRACE(report.summary());
  ASSERT_EQ(report.termination, Termination::kConverged) << report.message;
  EXPECT_NEAR(report.cost, ref.optimalCost, 1e-7 * std::max(1.0, std::abs(ref.optimalCost)));
  if (ref.optimalX.size() > 0) {
    EXPECT_LE((x - ref.optimalX).lpNorm<Eigen::Infinity>(), 2e-6) << x.transpose();
  }
}

TEST_P(ReferenceSet, PureGaussNewtonAlsoConverges) {
  // rai's method: Gauss-Newton, only f-term Hessians. Slower, same optimum.
  ReferenceProblem ref = makeReferenceProblem(GetParam());
  Options options;
  options.useTermHessians = false;
  options.maxIterations = 5000;
  options.maxEvaluations = 10000;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  SCOPED_TRACE(report.summary());
  ASSERT_EQ(report.termination, Termination::kConverged) << report.message;
  EXPECT_NEAR(report.cost, ref.optimalCost, 1e-5 * std::max(1.0, std::abs(ref.optimalCost)));
}

// The same problem with its second derivatives hidden: f terms get no curvature but the
// damping, constraints only Gauss-Newton. Slower, still the optimum.
class WithoutSecondDerivatives final : public Problem {
 public:
  explicit WithoutSecondDerivatives(Problem& p) : p_(p) {}
  int dimension() const override { return p_.dimension(); }
  std::vector<TermType> termTypes() const override { return p_.termTypes(); }
  bool bounds(VecX& lower, VecX& upper) const override { return p_.bounds(lower, upper); }
  void evaluate(const VecX& x, VecX& phi, MatX* J) override { p_.evaluate(x, phi, J); }

 private:
  Problem& p_;
};

TEST_P(ReferenceSet, ConvergesWithoutSecondDerivatives) {
  ReferenceProblem ref = makeReferenceProblem(GetParam());
  WithoutSecondDerivatives problem(*ref.problem);
  VecX x = ref.x0;
  Report report;
  solve(problem, Options(), x, &report);
  SCOPED_TRACE(report.summary());
  ASSERT_EQ(report.termination, Termination::kConverged) << report.message;
  EXPECT_FALSE(report.usedTermHessian);
  EXPECT_NEAR(report.cost, ref.optimalCost, 1e-5 * std::max(1.0, std::abs(ref.optimalCost)));
}

INSTANTIATE_TEST_SUITE_P(HockSchittkowski, ReferenceSet,
                         ::testing::ValuesIn(referenceProblemNames()),
                         [](const auto& info) { return info.param; });

TEST(ReferenceSetContents, HasTenHsProblemsWithEqualitiesAndInequalities) {
  int hs = 0, with_eq = 0, with_ineq = 0;
  for (const std::string& name : referenceProblemNames()) {
    if (name.rfind("hs", 0) != 0) continue;
    ++hs;
    const auto types = makeReferenceProblem(name).problem->termTypes();
    with_eq += std::count(types.begin(), types.end(), TermType::kEq) > 0;
    with_ineq += std::count(types.begin(), types.end(), TermType::kIneq) > 0;
  }
  EXPECT_GE(hs, 10);
  EXPECT_GE(with_eq, 4);
  EXPECT_GE(with_ineq, 4);
}

// min (x1 - 3)^2 + x2^2  s.t. x1 + x2 <= -1 and x1 + x2 >= 1: no feasible point.
class InfeasibleProblem final : public Problem {
 public:
  int dimension() const override { return 2; }
  std::vector<TermType> termTypes() const override {
    return {TermType::kSos, TermType::kSos, TermType::kIneq, TermType::kIneq};
  }
  void evaluate(const VecX& x, VecX& phi, MatX* J) override {
    phi.resize(4);
    phi << x[0] - 3.0, x[1], x[0] + x[1] + 1.0, 1.0 - x[0] - x[1];
    if (J) {
      J->resize(4, 2);
      *J << 1, 0, 0, 1, 1, 1, -1, -1;
    }
  }
};

TEST(Solver, InfeasibleProblemIsReportedInfeasible) {
  InfeasibleProblem p;
  Options options;
  VecX x = VecX::Zero(2);
  Report report;
  solve(p, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kInfeasible) << report.summary();
  EXPECT_LT(report.iterations, options.maxIterations);
  EXPECT_LE(report.outerIterations, 10);    // a verdict, not a long wait for muMax
  EXPECT_GT(report.maxIneqViolation, 0.5);  // the two constraints are 2 apart
  EXPECT_NE(report.message.find("violation"), std::string::npos) << report.message;
}

TEST(Solver, InconsistentEqualityIsReportedInfeasible) {
  class NoRoot final : public Problem {  // x^2 + 1 = 0
   public:
    int dimension() const override { return 1; }
    std::vector<TermType> termTypes() const override { return {TermType::kEq}; }
    void evaluate(const VecX& x, VecX& phi, MatX* J) override {
      phi.setConstant(1, x[0] * x[0] + 1.0);
      if (J) J->setConstant(1, 1, 2.0 * x[0]);
    }
  } p;
  VecX x = VecX::Constant(1, 0.7);
  Report report;
  solve(p, Options(), x, &report);
  EXPECT_EQ(report.termination, Termination::kInfeasible) << report.summary();
  EXPECT_NEAR(report.maxEqViolation, 1.0, 1e-6);  // at the least-violation point x = 0
  EXPECT_LE(report.outerIterations, 10);
}

// Rosenbrock whose second term turns NaN once x1 > 0 (e.g. a log of a negative number).
class NanProblem final : public Problem {
 public:
  int dimension() const override { return 2; }
  std::vector<TermType> termTypes() const override {
    return {TermType::kSos, TermType::kSos, TermType::kIneq};
  }
  void evaluate(const VecX& x, VecX& phi, MatX* J) override {
    phi.resize(3);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    phi << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0], x[0] > 0.0 ? nan : x[0] - 5.0;
    if (J) {
      J->resize(3, 2);
      *J << -20.0 * x[0], 10.0, -1.0, 0.0, 1.0, 0.0;
    }
  }
};

TEST(Solver, NanIsReportedWithTheTermIndex) {
  NanProblem p;
  VecX x(2);
  x << -1.2, 1.0;
  Report report;
  solve(p, Options(), x, &report);
  EXPECT_EQ(report.termination, Termination::kNumericalFailure) << report.summary();
  EXPECT_NE(report.message.find("term 2 (ineq)"), std::string::npos) << report.message;
  EXPECT_LE(x[0], 0.0);  // x is the last good iterate, not the NaN trial point
}

TEST(Solver, InfInTheJacobianIsReported) {
  class InfJacobian final : public Problem {
   public:
    int dimension() const override { return 1; }
    std::vector<TermType> termTypes() const override { return {TermType::kSos}; }
    void evaluate(const VecX& x, VecX& phi, MatX* J) override {
      phi.resize(1);
      phi[0] = std::sqrt(std::abs(x[0]));
      if (J) J->setConstant(1, 1, x[0] == 0.0 ? std::numeric_limits<double>::infinity() : 1.0);
    }
  } p;
  VecX x = VecX::Zero(1);
  Report report;
  solve(p, Options(), x, &report);
  EXPECT_EQ(report.termination, Termination::kNumericalFailure);
  EXPECT_NE(report.message.find("term 0 (sos)"), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("Jacobian"), std::string::npos) << report.message;
}

TEST(Solver, CallbackCancelStopsWithinOneIteration) {
  ReferenceProblem ref = makeReferenceProblem("rosenbrock");
  Options options;
  int calls = 0;
  options.callback = [&](const IterationRecord& rec) {
    ++calls;
    return rec.iteration == 2 ? CallbackResult::kCancel : CallbackResult::kContinue;
  };
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kCancelled);
  EXPECT_EQ(report.iterations, 3);
  EXPECT_EQ(calls, 3);
}

TEST(Solver, CallbackStopKeepsTheLastIterate) {
  ReferenceProblem ref = makeReferenceProblem("hs071");
  Options options;
  VecX last;
  options.callback = [&](const IterationRecord& rec) {
    return rec.iteration == 4 ? CallbackResult::kStop : CallbackResult::kContinue;
  };
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kStopped);
  EXPECT_EQ(report.iterations, 5);
  EXPECT_DOUBLE_EQ(report.cost, report.trace.back().cost);
}

TEST(Solver, CancelFlagFromAnotherThreadStopsWithinOneIteration) {
  // The callback hands control to a second thread at iteration 3 and waits until that thread
  // has set the flag: the solve must end before it completes another iteration.
  ReferenceProblem ref = makeTrajectoryProblem(200, 6);
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable cv;
  bool go = false, flag_set = false;
  std::thread canceller([&] {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return go; });
    cancel.store(true);
    flag_set = true;
    cv.notify_all();
  });
  Options options;
  options.cancel = &cancel;
  int iterations_when_set = -1;
  options.callback = [&](const IterationRecord& rec) {
    if (rec.iteration == 3) {
      std::unique_lock lock(mutex);
      go = true;
      cv.notify_all();
      cv.wait(lock, [&] { return flag_set; });
      iterations_when_set = rec.iteration + 1;
    }
    return CallbackResult::kContinue;
  };
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  canceller.join();
  EXPECT_EQ(report.termination, Termination::kCancelled) << report.summary();
  EXPECT_EQ(iterations_when_set, 4);
  EXPECT_LE(report.iterations, iterations_when_set + 1);
}

// costTolerance ends an inner loop after a few steps that barely lower the merit: never more
// iterations than without it, the same optimum up to what it gives away, and fewer iterations
// where Newton creeps (Rosenbrock's curved valley at least).
TEST(Solver, CostToleranceEndsSlowTailsNearTheOptimum) {
  int fewer = 0;
  for (const std::string& name : referenceProblemNames()) {
    ReferenceProblem ref = makeReferenceProblem(name);
    VecX a = ref.x0, b = ref.x0;
    Report exact, loose;
    solve(*ref.problem, Options(), a, &exact);
    Options o;
    o.costTolerance = 1e-3;
    solve(*ref.problem, o, b, &loose);
    ASSERT_TRUE(exact.converged()) << name << ": " << exact.summary();
    EXPECT_TRUE(loose.converged()) << name << ": " << loose.summary();
    EXPECT_LE(loose.iterations, exact.iterations) << name;
    EXPECT_NEAR(loose.cost, ref.optimalCost, 1e-2 * (1.0 + std::abs(ref.optimalCost))) << name;
    fewer += loose.iterations < exact.iterations;
  }
  EXPECT_GE(fewer, 1);
}

TEST(Solver, WarmStartFromTheSolutionNeedsFewIterations) {
  ReferenceProblem ref = makeReferenceProblem("hs100");
  VecX x = ref.x0;
  Report cold;
  solve(*ref.problem, Options(), x, &cold);
  ASSERT_TRUE(cold.converged()) << cold.summary();
  // A small edit: nudge the start, keep the multipliers and the penalty.
  x[6] += 1e-3;
  WarmStart warm{cold.multipliers, cold.mu};
  Report again;
  solve(*ref.problem, Options(), x, &again, &warm);
  ASSERT_TRUE(again.converged()) << again.summary();
  EXPECT_NEAR(again.cost, ref.optimalCost, 1e-6 * ref.optimalCost);
  EXPECT_LT(again.iterations, cold.iterations);
  EXPECT_LE(again.outerIterations, 2);
}

// Extended Rosenbrock in sparse form. From evaluation 4 on the Jacobian carries one more
// (structural zero) entry: the solver must notice and analyse the new pattern.
class ChangingPatternProblem final : public Problem {
 public:
  int dimension() const override { return 6; }
  std::vector<TermType> termTypes() const override {
    return std::vector<TermType>(6, TermType::kSos);
  }
  JacobianFormat jacobianFormat() const override { return JacobianFormat::kSparse; }
  void evaluateSparse(const VecX& x, VecX& phi, SparseJacobian* J) override {
    phi.resize(6);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < 3; ++i) {
      const double a = x[2 * i], b = x[2 * i + 1];
      phi[2 * i] = 10.0 * (b - a * a);
      phi[2 * i + 1] = 1.0 - a;
      t.emplace_back(2 * i, 2 * i, -20.0 * a);
      t.emplace_back(2 * i, 2 * i + 1, 10.0);
      t.emplace_back(2 * i + 1, 2 * i, -1.0);
    }
    if (++evaluations_ >= 4) t.emplace_back(0, 5, 0.0);
    if (J) {
      J->resize(6, 6);
      J->setFromTriplets(t.begin(), t.end());
    }
  }

 private:
  int evaluations_ = 0;
};

TEST(Solver, ChangedJacobianPatternIsAnalysedAgain) {
  ChangingPatternProblem p;
  VecX x = VecX::Constant(6, -1.2);
  Report report;
  solve(p, Options(), x, &report);
  ASSERT_TRUE(report.converged()) << report.summary();
  EXPECT_EQ(report.symbolicAnalyses, 2);
  EXPECT_LE((x - VecX::Ones(6)).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(Solver, ProblemWithoutVariablesIsEvaluatedAndReported) {
  class Constant final : public Problem {
   public:
    int dimension() const override { return 0; }
    std::vector<TermType> termTypes() const override { return {TermType::kSos, TermType::kF}; }
    void evaluate(const VecX&, VecX& phi, MatX* J) override {
      phi.resize(2);
      phi << 3.0, -1.0;
      if (J) J->resize(2, 0);
    }
  } p;
  VecX x(0);
  Report report;
  solve(p, Options(), x, &report);
  EXPECT_TRUE(report.converged()) << report.summary();
  EXPECT_DOUBLE_EQ(report.cost, 8.0);
  EXPECT_EQ(report.iterations, 0);
}

TEST(Options, EachInvalidFieldIsNamed) {
  struct Case {
    const char* field;
    std::function<void(Options&)> spoil;
  };
  const Case cases[] = {
      {"constraintTolerance", [](Options& o) { o.constraintTolerance = 0.0; }},
      {"gradientTolerance", [](Options& o) { o.gradientTolerance = -1.0; }},
      {"maxIterations", [](Options& o) { o.maxIterations = 0; }},
      {"costTolerance", [](Options& o) { o.costTolerance = -1e-3; }},
      {"costStallSteps", [](Options& o) { o.costStallSteps = 0; }},
      {"muMax", [](Options& o) { o.muMax = 0.5; }},
      {"muProgress", [](Options& o) { o.muProgress = 2.0; }},
      {"dampingMax", [](Options& o) { o.dampingMax = 1e-12; }},
      {"stepDecrease", [](Options& o) { o.stepDecrease = 1.0; }},
      {"wolfe", [](Options& o) { o.wolfe = 0.7; }},
      {"bandedFillRatio", [](Options& o) { o.bandedFillRatio = 0.5; }},
  };
  for (const Case& c : cases) {
    Options o;
    c.spoil(o);
    std::string why;
    EXPECT_FALSE(o.IsValid(&why)) << c.field;
    EXPECT_EQ(why.rfind(c.field, 0), 0u) << why;
  }
}

TEST(Solver, InvalidOptionsAreReportedWithTheField) {
  Options options;
  options.muIncrease = 0.5;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("muIncrease"), std::string::npos) << why;
  ReferenceProblem ref = makeReferenceProblem("hs071");
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kInvalidInput);
  EXPECT_NE(report.message.find("muIncrease"), std::string::npos) << report.message;
  EXPECT_EQ(x, ref.x0);
  EXPECT_TRUE(Options().IsValid(nullptr));
}

TEST(Solver, NonFiniteStartIsInvalidInput) {
  ReferenceProblem ref = makeReferenceProblem("hs071");
  VecX x = ref.x0;
  x[2] = std::numeric_limits<double>::infinity();
  Report report;
  solve(*ref.problem, Options(), x, &report);
  EXPECT_EQ(report.termination, Termination::kInvalidInput);
  EXPECT_NE(report.message.find("x[2]"), std::string::npos) << report.message;
  EXPECT_EQ(report.evaluations, 0);
}

TEST(Solver, SparseSolverOnADenseProblemIsInvalidInput) {
  ReferenceProblem ref = makeReferenceProblem("hs071");
  Options options;
  options.linearSolver = LinearSolver::kBanded;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kInvalidInput);
  EXPECT_NE(report.message.find("sparse Jacobian"), std::string::npos) << report.message;
}

TEST(Solver, IterationLimitIsReported) {
  ReferenceProblem ref = makeReferenceProblem("rosenbrock");
  Options options;
  options.maxIterations = 3;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  EXPECT_EQ(report.termination, Termination::kMaxIterations);
  EXPECT_EQ(report.iterations, 3);
  EXPECT_NE(report.message.find("iteration limit 3"), std::string::npos) << report.message;
}

}  // namespace
}  // namespace lgp::optim
