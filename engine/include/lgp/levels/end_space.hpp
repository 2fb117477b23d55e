#pragma once
// Level 1 of the paper (section 4.1): optimization over the effective end space. From the final
// structure, every placed object gets a transXYPhi joint on its first supporter's top face, a
// second supporter adds an equality on the heights, unmoved objects stay fixed; the scene's
// objective (levels::Objective: psi of appendix A, with static stability and non-penetration in
// the stable formulation) supplies the terms and the reward. See docs/end-space.md for the
// mapping and each term.

#include <memory>
#include <string>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/levels/objective.hpp"
#include "lgp/levels/reach.hpp"
#include "lgp/levels/structure.hpp"
#include "lgp/optim/options.hpp"
#include "lgp/optim/problem.hpp"
#include "lgp/optim/report.hpp"

namespace lgp::levels {

/// What a term of the end-space NLP stands for (for the inspector and for tests).
enum class TermKind : std::uint8_t {
  kSupportArea,     // ineq: the inner footprint within the outer body's top face (x10)
  kEqualHeight,     // eq: a further supporter's top at the height of the first one's
  kSpread,          // sos: 0.3 (1 - d), d a supporter's distance to the supporters' centre
  kCentring,        // sos: weight * (object centre - supporters' centre), 3 terms
  kLoadCentring,    // sos: weight * (centroid of the object and all above - supporters' centre)
  kNonPenetration,  // ineq: -10 * (footprint distance - clearance) of two bodies at overlapping
                    // heights
  kStability,       // ineq: the load's centre of mass inside the shrunk hull of the object's
                    // contact patches (x10)
  kReach,  // ineq: the placed object's top face within the robot's reach (levels/reach.hpp)
};
const char* termKindName(TermKind kind);

struct TermInfo {
  TermKind kind;
  optim::TermType type;
  int body = -1;   // the object the term is about
  int other = -1;  // the supporter or the other body, -1 if none
  // The factor the row's phi carries (support_precision, penetrationScale; 1 for sos terms,
  // whose weight is their meaning): phi / scale is in metres.
  double scale = 1.0;
};

struct EndSpaceOptions {
  double noise = 0.1;  // std. dev. of the N(0, noise) start (metres / radians)
  // Add the non-penetration / stability inequalities where the scene's formulation has them
  // (false drops them whatever the formulation says).
  bool nonPenetration = true;
  bool stability = true;
  // Keep every placed object's top face within the robot's reach (levels::reachOf; no rows when
  // the scene has no robot or its reach is unbounded).
  bool reach = true;
  double penetrationScale = 10;        // scale of the non-penetration inequalities
  double nearMargin = 0.05;            // non-round pairs whose bounding circles are farther apart
                                       // than this use the circle gap (a lower bound, metres)
  double feasibilityTolerance = 1e-3;  // max violation (units of the scaled terms) to count as
                                       // feasible
  /// More room between particular bodies (Structure numbering): their non-penetration rows keep
  /// this clearance where it is larger than the scene's. The planner's near-miss repair gives it
  /// to two neighbours that levels 2 or 3 could not pass between (planner/refine.hpp).
  struct PairClearance {
    int a = -1, b = -1;
    double clearance = 0;  // metres, >= 0
  };
  std::vector<PairClearance> pairClearance;
  bool IsValid(std::string* why) const;
};

/// The level-1 NLP of one structure. Variables: (x, y, phi) of each placed object's transXYPhi
/// joint, relative to its first supporter's centre frame, in support order (supportOrder).
/// Evaluated in closed form (every body stands upright, so a pose is a yaw and a position): see
/// docs/end-space.md. Terms that compare two bodies are written in one of the bodies' frames, so
/// joints above their common ancestor do not enter the row.
class EndSpaceProblem : public optim::Problem {
 public:
  EndSpaceProblem(const scene::Scene& scene, const Structure& structure,
                  const EndSpaceOptions& options = EndSpaceOptions());
  ~EndSpaceProblem() override;

  int dimension() const override { return nq_; }
  std::vector<optim::TermType> termTypes() const override;
  optim::JacobianFormat jacobianFormat() const override;
  void evaluate(const VecX& x, VecX& phi, MatX* J) override;
  void evaluateSparse(const VecX& x, VecX& phi, optim::SparseJacobian* J) override;

  const std::vector<TermInfo>& terms() const { return info_; }
  const Objective& objective() const { return *objective_; }
  /// A start point: every placed object at its supporter's centre plus N(0, noise).
  VecX initialGuess(Rng& rng) const;
  /// World pose of every body's centre at x.
  std::vector<Pose> bodyPoses(const VecX& x);
  /// Variable index of a placed body's x (then y, phi); -1 for a fixed body.
  int bodyVariable(int body) const;

  struct Impl;  // internal: geometry, term lists, scratch (end_space.cpp)

 private:
  void evaluateRows(const VecX& x);
  const scene::Scene& scene_;
  std::unique_ptr<const Objective> objective_;
  Structure structure_;
  EndSpaceOptions options_;
  int nq_ = 0;
  std::vector<TermInfo> info_;
  std::unique_ptr<Impl> impl_;
};

/// Result of one level-1 evaluation.
struct EndSpaceResult {
  VecX x;                   // the joint values
  std::vector<Pose> poses;  // world pose of every body
  double cost = 0;          // f: the sum of squared sos terms
  double reward = 0;        // r
  double score = 0;         // r - f
  int depth = 0;
  double height = 0;
  bool feasible = false;  // constraints within EndSpaceOptions::feasibilityTolerance
  double maxEqViolation = 0;
  double maxIneqViolation = 0;
  VecX termValues;  // phi at x, in the order of EndSpaceProblem::terms()
  std::vector<TermInfo> terms;
  optim::Report report;
};

/// Builds and solves the level-1 NLP. `start` (size = dimension) warm-starts it; otherwise the
/// start is initialGuess(rng).
EndSpaceResult solveEndSpace(const scene::Scene& scene, const Structure& structure,
                             const optim::Options& solverOptions, Rng& rng,
                             const EndSpaceOptions& options = EndSpaceOptions(),
                             const VecX* start = nullptr);

/// Solver options tuned for level 1 (tolerances in the units of the scaled terms).
optim::Options defaultEndSpaceSolverOptions();

}  // namespace lgp::levels
