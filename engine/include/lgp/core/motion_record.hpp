#pragma once
// What a level-2 or level-3 solve leaves behind for the people who look at it (issue 12): the
// path it ended at (feasible or not), per-slice cost and constraint violation, the solver's
// per-iteration curve, the worst constraint terms with the bodies and the slice they concern,
// and the closest pairs of shapes at every slice. Plain values, computed once on the planner's
// refinement thread; the workbench plots, animates and explains with them, nothing recomputes.
//
// Level 1 explains itself through the same Violation type (levels::level1Violations of a
// re-run), so the workbench lists the worst terms of any level in one way.

#include <string>
#include <vector>

#include "lgp/core/trajectory.hpp"
#include "lgp/core/types.hpp"

namespace lgp {

/// One violated (or nearly violated) constraint: a term of the NLP at one slice.
struct Violation {
  std::string term;   // the feature's name: "collision", "grasp", "place pose", "support area"...
  std::string type;   // "eq" or "ineq"
  std::string label;  // one line for a list: "collision: hand / cyl3 at slice 57"
  // What it concerns, by name: model bodies (tables, objects) and robot links, as many as the
  // term involves (a collision pair: two; a support: the body and its supporter).
  std::vector<std::string> names;
  std::vector<int> bodies;  // the same as model body indices (tables then objects); robot
                            // links and other frames are not listed here
  int slice = -1;           // the slice of the path (levels 2 and 3); -1: level 1 (no time)
  double value = 0.0;       // how far it is violated, unscaled (metres, radians): eq |phi|,
                            // ineq max(0, phi); 0 when satisfied (listed as nearly violated)
  double tolerance = 0.0;   // the level's feasibility tolerance in the same unit
};

/// The closest points of two shapes at one slice (the collision rows' witnesses).
struct ClosestPair {
  std::string a, b;                                   // frame names (a body or a robot link)
  int bodyA = -1, bodyB = -1;                         // model body indices, -1 for a robot link
  Vec3 pointA = Vec3::Zero(), pointB = Vec3::Zero();  // world witness points, metres
  double distance = 0.0;  // signed: negative when they penetrate, metres
  double margin = 0.0;    // the margin the path had to keep between them, metres
};

/// A level-2 or level-3 solve as the workbench shows it.
struct MotionRecord {
  int level = 2;
  bool feasible = false;
  // The path the solve ended at, feasible or not (level 2: one slice per keyframe; its phases'
  // slices are the keyframes, the animation holds each one).
  Trajectory trajectory;
  std::vector<int> keyframes;  // slice of each pick and place, in order
  // Per slice: the sum of the squared cost terms on it, and the largest violation of its
  // constraints (unscaled: metres, radians). Same length as trajectory.slices.
  std::vector<double> sliceCost;
  std::vector<double> sliceViolation;
  // Per Newton iteration of the solve (every attempt, in order): the cost and the largest
  // constraint violation (unscaled).
  std::vector<double> solverCost;
  std::vector<double> solverViolation;
  // The worst constraint terms, largest violation first (at most 20; only violated ones when
  // infeasible, else the tightest ones with value 0 are not listed: empty).
  std::vector<Violation> worst;
  // Per slice, the closest pairs of shapes that the collision rows consider (at most 4 per
  // slice, nearest first, only pairs closer than their margin + 0.05 m). Same length as
  // trajectory.slices; empty inner vectors where nothing is near.
  std::vector<std::vector<ClosestPair>> closest;
};

}  // namespace lgp
