// The linear-algebra paths of the solver: band Cholesky against Eigen's dense LLT, the
// Gauss-Newton assembler against J^T W J, and sparse vs banded vs dense Newton steps giving the
// same solution of the 1000 x 15 trajectory.
#include <gtest/gtest.h>

#include <random>

#include "lgp/optim/banded_cholesky.hpp"
#include "lgp/optim/gram_assembler.hpp"
#include "lgp/optim/solver.hpp"
#include "lgp/optim/test_problems.hpp"

namespace lgp::optim {
namespace {

MatX randomBandSpd(int n, int b, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatX a = MatX::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < std::min(n, j + b + 1); ++i) a(i, j) = a(j, i) = u(rng);
  a.diagonal().array() += 2.0 * (b + 1);  // diagonally dominant
  return a;
}

TEST(BandedCholesky, MatchesDenseLlt) {
  for (int b : {0, 1, 3, 7}) {
    const int n = 23;
    const MatX a = randomBandSpd(n, b, 7u + b);
    BandedCholesky chol;
    chol.resize(n, b);
    for (int j = 0; j < n; ++j)
      for (int i = j; i < std::min(n, j + b + 1); ++i) chol.lower(i, j) = a(i, j);
    ASSERT_TRUE(chol.factorize()) << "b = " << b;
    const MatX l = a.llt().matrixL();
    for (int j = 0; j < n; ++j)
      for (int i = j; i < std::min(n, j + b + 1); ++i)
        EXPECT_NEAR(chol.lower(i, j), l(i, j), 1e-12) << i << "," << j;
    VecX rhs = VecX::LinSpaced(n, -1.0, 2.0);
    const VecX expected = a.llt().solve(rhs);
    chol.solveInPlace(rhs);
    EXPECT_LE((rhs - expected).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

TEST(BandedCholesky, RejectsIndefiniteMatrices) {
  BandedCholesky chol;
  chol.resize(3, 1);
  chol.lower(0, 0) = 1.0;
  chol.lower(1, 0) = 2.0;  // [[1, 2], [2, 1]] is indefinite
  chol.lower(1, 1) = 1.0;
  chol.lower(2, 2) = 1.0;
  EXPECT_FALSE(chol.factorize());
}

TEST(GramAssembler, MatchesJtWJPlusExtraInBothLayouts) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 30, n = 12;
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < m; ++r) {
    if (r % 3 == 0) {  // runs of consecutive columns, as KOMO rows have
      for (int c = r % 7; c < std::min(n, r % 7 + 4); ++c) t.emplace_back(r, c, u(rng));
      for (int c = 9; c < n; ++c) t.emplace_back(r, c, u(rng));
    } else {
      for (int c = 0; c < n; ++c)
        if ((r * 7 + c * 3) % 5 == 0) t.emplace_back(r, c, u(rng));
    }
  }
  SparseJacobian J(m, n);
  J.setFromTriplets(t.begin(), t.end());
  J.makeCompressed();
  SparseHessian extra(n, n);
  std::vector<Eigen::Triplet<double>> e{{0, 5, 0.5}, {5, 0, 0.5}, {3, 3, -1.0}, {2, 9, 2.0}};
  extra.setFromTriplets(e.begin(), e.end());
  extra.makeCompressed();
  std::vector<char> use(m, 1);
  use[4] = 0;  // an f row: not in the pattern
  VecX w = VecX::LinSpaced(m, 0.5, 3.0);
  VecX wu = w;
  wu[4] = 0.0;
  MatX expected = MatX(J).transpose() * wu.asDiagonal() * MatX(J);
  expected += MatX(extra).triangularView<Eigen::Upper>();
  const MatX upper = expected.triangularView<Eigen::Upper>();

  GramAssembler assembler;
  ASSERT_TRUE(assembler.analyze(J, use, &extra));
  SparseHessian H = assembler.pattern();
  assembler.assemble(J, w, &extra, H.valuePtr());
  EXPECT_LE((MatX(H) - upper).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_TRUE(assembler.matchesJacobian(J));
  EXPECT_TRUE(assembler.matchesExtra(&extra));
  EXPECT_FALSE(assembler.matchesExtra(nullptr));

  assembler.setLayout(GramAssembler::Layout::kBandLower);
  const int b = assembler.bandwidth();
  std::vector<double> band(assembler.valueCount());
  assembler.assemble(J, w, &extra, band.data());
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      const double want = i - j <= b ? upper(j, i) : 0.0;
      if (i - j <= b)
        EXPECT_NEAR(band[j * (b + 1) + (i - j)], want, 1e-12) << i << "," << j;
      else
        EXPECT_EQ(upper(j, i), 0.0);
    }
  EXPECT_EQ(assembler.diagonalPositions()[3], 3 * (b + 1));
}

TEST(GramAssembler, RejectsUnsortedRows) {
  SparseJacobian J(1, 3);
  J.insert(0, 0) = 1.0;
  J.insert(0, 2) = 1.0;
  J.makeCompressed();
  std::swap(J.innerIndexPtr()[0], J.innerIndexPtr()[1]);
  GramAssembler assembler;
  EXPECT_FALSE(assembler.analyze(J, std::vector<char>(1, 1), nullptr));
}

TEST(GramAssembler, TrajectoryBandwidthIsThreeSlices) {
  ReferenceProblem ref = makeTrajectoryProblem(50, 15);
  VecX phi;
  SparseJacobian J;
  ref.problem->evaluateSparse(ref.x0, phi, &J);
  std::vector<char> use(J.rows(), 1);
  GramAssembler assembler;
  ASSERT_TRUE(assembler.analyze(J, use, nullptr));
  EXPECT_EQ(assembler.bandwidth(), 3 * 15 - 1);
}

struct Solved {
  Report report;
  VecX x;
};

Solved solveTrajectory(LinearSolver solver, int steps, int dofs) {
  ReferenceProblem ref = makeTrajectoryProblem(steps, dofs);
  Options options;
  options.linearSolver = solver;
  Solved s{Report(), ref.x0};
  solve(*ref.problem, options, s.x, &s.report);
  return s;
}

TEST(Solver, TrajectorySparseAndBandedGiveTheSameSolution) {
  const Solved banded = solveTrajectory(LinearSolver::kBanded, 1000, 15);
  const Solved sparse = solveTrajectory(LinearSolver::kSparse, 1000, 15);
  ASSERT_TRUE(banded.report.converged()) << banded.report.summary();
  ASSERT_TRUE(sparse.report.converged()) << sparse.report.summary();
  EXPECT_EQ(banded.report.linearSolver, LinearSolver::kBanded);
  EXPECT_EQ(sparse.report.linearSolver, LinearSolver::kSparse);
  EXPECT_EQ(banded.report.bandwidth, 44);
  EXPECT_EQ(banded.report.symbolicAnalyses, 1);
  EXPECT_EQ(sparse.report.symbolicAnalyses, 1);
  EXPECT_NEAR(banded.report.cost, sparse.report.cost, 1e-6 * std::abs(sparse.report.cost));
  EXPECT_LE((banded.x - sparse.x).lpNorm<Eigen::Infinity>(), 1e-4);
  // The obstacle is actually in the way: some inequality has a positive multiplier.
  EXPECT_GT(banded.report.multipliers.maxCoeff(), 0.0);
}

TEST(Solver, TrajectoryConvergesAtTightTolerances) {
  // At 1e-9 the last steps are below the merit's rounding; they must neither stall the solve
  // nor blow up the damping.
  ReferenceProblem ref = makeTrajectoryProblem(200, 6);
  Options options;
  options.constraintTolerance = 1e-9;
  options.gradientTolerance = 1e-9;
  VecX x = ref.x0;
  Report report;
  solve(*ref.problem, options, x, &report);
  ASSERT_TRUE(report.converged()) << report.summary();
  EXPECT_LE(report.maxEqViolation, 1e-9);
  EXPECT_LE(report.maxIneqViolation, 1e-9);
  for (const IterationRecord& r : report.trace) EXPECT_LT(r.damping, 1e6) << r.iteration;
}

TEST(Solver, AutoPicksBandedForTrajectoriesAndDenseAgrees) {
  const Solved automatic = solveTrajectory(LinearSolver::kAuto, 60, 4);
  const Solved dense = solveTrajectory(LinearSolver::kDense, 60, 4);
  ASSERT_TRUE(automatic.report.converged()) << automatic.report.summary();
  ASSERT_TRUE(dense.report.converged()) << dense.report.summary();
  EXPECT_EQ(automatic.report.linearSolver, LinearSolver::kBanded);
  EXPECT_EQ(dense.report.linearSolver, LinearSolver::kDense);
  EXPECT_LE((automatic.x - dense.x).lpNorm<Eigen::Infinity>(), 1e-4);
}

}  // namespace
}  // namespace lgp::optim
