#include "lgp/levels/end_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lgp/optim/solver.hpp"
#include "planar_chain.hpp"
#include "term_writer.hpp"

namespace lgp::levels {

const char* termKindName(TermKind kind) {
  switch (kind) {
    case TermKind::kSupportArea:
      return "support_area";
    case TermKind::kEqualHeight:
      return "equal_height";
    case TermKind::kSpread:
      return "spread";
    case TermKind::kCentring:
      return "centring";
    case TermKind::kLoadCentring:
      return "load_centring";
    case TermKind::kNonPenetration:
      return "non_penetration";
    case TermKind::kStability:
      return "stability";
    case TermKind::kReach:
      return "reach";
  }
  return "?";
}

bool EndSpaceOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(noise >= 0) || !std::isfinite(noise)) return fail("noise must be finite and >= 0");
  if (!(penetrationScale > 0)) return fail("penetrationScale must be > 0");
  if (!(nearMargin >= 0)) return fail("nearMargin must be >= 0");
  if (!(feasibilityTolerance > 0)) return fail("feasibilityTolerance must be > 0");
  for (const PairClearance& p : pairClearance)
    if (p.a < 0 || p.b < 0 || p.a == p.b || !(p.clearance >= 0) || !std::isfinite(p.clearance))
      return fail("pairClearance: two distinct bodies and a finite clearance >= 0 expected");
  return true;
}

struct EndSpaceProblem::Impl {
  detail::TermPlan plan;
  std::vector<optim::TermType> types;
  std::vector<int> variable;  // per body: index of its x, or -1
  std::unique_ptr<detail::PlanarChain> chain;
  detail::RowSet rows;
  detail::TermScratch scratch;
  int m = 0;
};

EndSpaceProblem::EndSpaceProblem(const scene::Scene& scene, const Structure& structure,
                                 const EndSpaceOptions& options)
    : scene_(scene),
      objective_(Objective::forScene(scene)),
      structure_(structure),
      options_(options),
      impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("EndSpaceOptions: " + why);
  validateStructure(scene, structure);
  Impl& I = *impl_;
  detail::TermPlan& plan = I.plan;
  const Structure& S = structure_;
  const int n = S.numBodies();
  plan.geo.resize(n);
  for (int b = 0; b < n; ++b) plan.geo[b] = detail::geometryOf(scene, b);

  // The end-state kinematics: a transXYPhi joint per placed body on its first supporter's top
  // face, variables in support order; everything else where the scene has it.
  const std::vector<int> order = supportOrder(S);
  std::vector<int> parent(n, -1), dof(n, -1);
  std::vector<double> dz(n, 0.0);
  std::vector<Pose> fixed(n);
  for (int b : order) {
    if (!S.isTable(b) && S.placed[b]) {
      parent[b] = S.supporters[b][0];
      dof[b] = nq_;
      nq_ += 3;
      dz[b] = plan.geo[parent[b]].top + plan.geo[b].bottom;
    } else {
      fixed[b] = S.isTable(b) ? scene.tables[b].pose : scene.objects[S.objectIndex(b)].pose;
    }
  }
  I.variable = dof;
  I.chain = std::make_unique<detail::PlanarChain>(parent, dof, dz, fixed, order);
  const VecX zero = VecX::Zero(nq_);
  I.chain->forward(zero.data());

  using T = optim::TermType;
  // The scale each constraint's rows are written with (psi_terms.cpp, stability.cpp,
  // non_penetration.cpp, reach_term.cpp).
  auto scaleOf = [&](TermKind k) {
    switch (k) {
      case TermKind::kSupportArea:
      case TermKind::kEqualHeight:
      case TermKind::kStability:
        return scene.objective.supportPrecision;
      case TermKind::kNonPenetration:
      case TermKind::kReach:
        return options_.penetrationScale;
      default:
        return 1.0;
    }
  };
  auto addInfo = [&](TermKind k, T t, int body, int other, int count) {
    for (int i = 0; i < count; ++i) {
      info_.push_back({k, t, body, other, scaleOf(k)});
      I.types.push_back(t);
    }
  };
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b]) continue;
    for (int s : S.supporters[b]) {
      detail::SupportTerm st{b, s, b, s, true};
      st.inner = detail::patchOwner(plan.geo[b], b, plan.geo[s], s);
      st.outer = st.inner == b ? s : b;
      st.innerRound = plan.geo[st.inner].round;
      plan.supports.push_back(st);
      addInfo(TermKind::kSupportArea, T::kIneq, b, s, st.innerRound ? 4 : 16);
    }
  }
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b]) continue;
    const auto& sup = S.supporters[b];
    if (sup.size() >= 2) {
      plan.multiSupported.push_back(b);
      for (size_t j = 1; j < sup.size(); ++j) addInfo(TermKind::kEqualHeight, T::kEq, b, sup[j], 1);
      for (int s : sup) addInfo(TermKind::kSpread, T::kSos, b, s, 1);
    }
  }
  // Centring matters for stability over objects; a table is the ground (its area bounds the
  // placement through the support-area terms), so objects resting on a table get no centring.
  auto onObjects = [&](int b) {
    for (int s : S.supporters[b])
      if (S.isTable(s)) return false;
    return true;
  };
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b] || !onObjects(b)) continue;
    plan.centred.push_back(b);
    addInfo(TermKind::kCentring, T::kSos, b, -1, 3);
  }
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b] || !onObjects(b)) continue;
    std::vector<int> up = S.above(b);
    if (up.empty()) continue;
    up.insert(up.begin(), b);
    plan.loaded.push_back(b);
    plan.loads.push_back(std::move(up));
    addInfo(TermKind::kLoadCentring, T::kSos, b, -1, 2);
  }
  if (objective_->stability() && options_.stability) {
    plan.stability = detail::planStability(S, plan.geo, objective_->stabilityMargin());
    for (const detail::StabilityTerm& t : plan.stability)
      addInfo(TermKind::kStability, T::kIneq, t.body, -1, t.rows());
  }
  if (objective_->nonPenetration() && options_.nonPenetration) {
    // Heights are fixed by the structure (transXYPhi moves in the plane only): pairs whose
    // vertical extents overlap can collide, all others never.
    std::vector<double> lo(n), hi(n);
    for (int b = 0; b < n; ++b) {
      lo[b] = I.chain->z(b) - plan.geo[b].bottom;
      hi[b] = I.chain->z(b) + plan.geo[b].top;
    }
    auto rests = [&](int a, int b) {
      return std::find(S.supporters[a].begin(), S.supporters[a].end(), b) != S.supporters[a].end();
    };
    for (int a = S.numTables; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (!S.placed[a] && !S.placed[b]) continue;
        if (std::min(hi[a], hi[b]) - std::max(lo[a], lo[b]) <= 1e-6) continue;
        if (rests(a, b) || rests(b, a)) continue;
        plan.pairs.push_back({a, b});
        addInfo(TermKind::kNonPenetration, T::kIneq, a, b, 1);
      }
  }
  if (options_.reach) {
    plan.reach = reachOf(scene);
    if (plan.reach.bounded)
      for (int b = S.numTables; b < n; ++b)
        if (S.placed[b]) {
          plan.reached.push_back(b);
          addInfo(TermKind::kReach, T::kIneq, b, -1, 1);
        }
  }
  I.m = static_cast<int>(I.types.size());
  // The sparsity pattern is structural: record it once.
  I.rows.startPattern(nq_);
  evaluateRows(zero);
  I.rows.finishPattern();
}

EndSpaceProblem::~EndSpaceProblem() = default;

std::vector<optim::TermType> EndSpaceProblem::termTypes() const { return impl_->types; }

optim::JacobianFormat EndSpaceProblem::jacobianFormat() const {
  // Sparse at every size: the rows are local to the towers, and a dense Jacobian costs a memset
  // of m x n and a dense m x n^2 product per evaluation. Measured with callgrind (2026-12-18):
  // the <20-object bucket of `lgp bench endspace` took 555M instructions with dense Jacobians up
  // to n = 60 and 265M sparse; 150 UCT iterations on a 12-object problem 1776M against 932M, with
  // the same plan; a dense path below n = 12 saved nothing (936M).
  return optim::JacobianFormat::kSparse;
}

VecX EndSpaceProblem::initialGuess(Rng& rng) const {
  VecX x(nq_);
  for (int i = 0; i < x.size(); ++i) x[i] = rng.normal(0.0, options_.noise);
  return x;
}

std::vector<Pose> EndSpaceProblem::bodyPoses(const VecX& x) {
  impl_->chain->forward(x.data());
  std::vector<Pose> out(structure_.numBodies());
  for (int b = 0; b < structure_.numBodies(); ++b) out[b] = impl_->chain->pose(b);
  return out;
}

int EndSpaceProblem::bodyVariable(int body) const { return impl_->variable.at(body); }

void EndSpaceProblem::evaluateRows(const VecX& x) {
  Impl& I = *impl_;
  I.chain->forward(x.data());
  I.rows.rewind();
  const detail::TermPlan& T = I.plan;
  const double clearance =
      objective_->params().formulation == scene::Formulation::kStable ? objective_->clearance() : 0;
  detail::TermWriter w(*I.chain, structure_, objective_->params(), options_, clearance, T, I.rows,
                       I.scratch);
  for (const detail::SupportTerm& st : T.supports) w.supportArea(st);
  for (int b : T.multiSupported) w.multiSupport(b);
  for (int b : T.centred) w.centring(b);
  for (size_t i = 0; i < T.loaded.size(); ++i) w.loadCentring(T.loaded[i], T.loads[i]);
  for (const detail::StabilityTerm& t : T.stability) w.stability(t);
  for (const detail::PairTerm& p : T.pairs) w.nonPenetration(p);
  for (int b : T.reached) w.reach(b, T.reach);
  if (I.rows.used() != I.m) throw std::logic_error("EndSpaceProblem: term count mismatch");
}

void EndSpaceProblem::evaluate(const VecX& x, VecX& phi, MatX* J) {
  evaluateRows(x);
  const Impl& I = *impl_;
  phi.resize(I.m);
  for (int i = 0; i < I.m; ++i) phi[i] = I.rows.value(i);
  if (!J) return;
  J->setZero(I.m, nq_);
  const auto& start = I.rows.rowStart();
  const auto& cols = I.rows.columns();
  const auto& vals = I.rows.jacobian();
  for (int i = 0; i < I.m; ++i)
    for (int k = start[i]; k < start[i + 1]; ++k) (*J)(i, cols[k]) = vals[k];
}

void EndSpaceProblem::evaluateSparse(const VecX& x, VecX& phi, optim::SparseJacobian* J) {
  evaluateRows(x);
  const Impl& I = *impl_;
  phi.resize(I.m);
  for (int i = 0; i < I.m; ++i) phi[i] = I.rows.value(i);
  if (!J) return;
  const auto& start = I.rows.rowStart();
  const auto& cols = I.rows.columns();
  const auto& vals = I.rows.jacobian();
  const int nnz = static_cast<int>(vals.size());
  // The pattern is fixed (RowSet, columns sorted per row): build it once per matrix, then
  // write the values in place.
  const bool same = J->rows() == I.m && J->cols() == nq_ && J->isCompressed() &&
                    J->nonZeros() == nnz &&
                    std::equal(start.begin(), start.end(), J->outerIndexPtr()) &&
                    std::equal(cols.begin(), cols.end(), J->innerIndexPtr());
  if (!same) {
    J->resize(I.m, nq_);
    J->resizeNonZeros(nnz);
    std::copy(start.begin(), start.end(), J->outerIndexPtr());
    std::copy(cols.begin(), cols.end(), J->innerIndexPtr());
  }
  std::copy(vals.begin(), vals.end(), J->valuePtr());
}

optim::Options defaultEndSpaceSolverOptions() {
  optim::Options o;
  o.constraintTolerance = 1e-4;
  o.gradientTolerance = 1e-5;
  o.stepTolerance = 1e-3;
  o.maxEvaluations = 500;
  // The end space is a large-residual least-squares problem (spread and centring never reach
  // zero), where Gauss-Newton creeps: three steps in a row below 0.1% of the merit end an inner
  // loop (the score moves by well under 0.1 on 100-object problems). A violation that stalls for
  // two outer iterations while mu rises 25x is infeasibility.
  o.costTolerance = 1e-3;
  o.infeasibleStallIterations = 2;
  o.recordTrace = true;
  return o;
}

EndSpaceResult solveEndSpace(const scene::Scene& scene, const Structure& structure,
                             const optim::Options& solverOptions, Rng& rng,
                             const EndSpaceOptions& options, const VecX* start) {
  EndSpaceProblem problem(scene, structure, options);
  EndSpaceResult out;
  out.x = start ? *start : problem.initialGuess(rng);
  if (out.x.size() != problem.dimension())
    throw std::invalid_argument("solveEndSpace: start has the wrong size");
  if (problem.dimension() > 0) {
    optim::solve(problem, solverOptions, out.x, &out.report);
  } else {
    out.report.termination = optim::Termination::kConverged;
    out.report.message = "nothing placed: no variables";
  }
  problem.evaluate(out.x, out.termValues, nullptr);
  out.terms = problem.terms();
  for (size_t i = 0; i < out.terms.size(); ++i) {
    const double v = out.termValues[static_cast<Eigen::Index>(i)];
    switch (out.terms[i].type) {
      case optim::TermType::kSos:
        out.cost += v * v;
        break;
      case optim::TermType::kF:
        out.cost += v;
        break;
      case optim::TermType::kEq:
        out.maxEqViolation = std::max(out.maxEqViolation, std::abs(v));
        break;
      case optim::TermType::kIneq:
        out.maxIneqViolation = std::max(out.maxIneqViolation, v);
        break;
    }
  }
  out.poses = problem.bodyPoses(out.x);
  const Reward r = problem.objective().reward(scene, structure, out.poses);
  out.reward = r.reward;
  out.depth = r.depth;
  out.height = r.height;
  out.score = out.reward - out.cost;
  out.feasible = out.report.termination != optim::Termination::kNumericalFailure &&
                 out.maxEqViolation <= options.feasibilityTolerance &&
                 out.maxIneqViolation <= options.feasibilityTolerance;
  return out;
}

}  // namespace lgp::levels
