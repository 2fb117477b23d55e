#pragma once
// The path as an optim::Problem with a sparse Jacobian (docs/komo.md). The pattern is built once
// in the constructor (every row lists only the columns it touches, all within k = 2 slices of
// each other) and evaluateSparse only overwrites values, so the solver analyses it once.

#include <memory>
#include <string>
#include <vector>

#include "lgp/komo/path.hpp"
#include "lgp/optim/problem.hpp"

namespace lgp::komo {

/// Where evaluation time went (seconds, accumulated over all evaluations since construction).
struct Timing {
  double kinematics = 0;  // kin::forward of every slice
  double collision = 0;   // collision::update, signed distances and their Jacobians
  double features = 0;    // the other features' values and Jacobians, scaled into phi and J
  int evaluations = 0;    // evaluateSparse calls
};

/// Value of one term over its slices at some x (for reports).
struct TermValue {
  std::string name;  // the feature's name
  optim::TermType type = optim::TermType::kSos;
  int first = 0, last = 0;  // its slices
  double cost = 0;          // sos: sum of squares of the scaled phi; else 0
  double violation = 0;     // eq: max |phi|, ineq: max(0, max phi), scaled; else 0
};

/// A counted collision pair at one slice, with its distance (PathProblem::nearPairs).
struct NearPair {
  CollisionPair pair;                // shapes and frames (pair.margin: the mode's override)
  double margin = 0;                 // the margin its collision row keeps, metres
  collision::DistanceResult result;  // signed distance (metres) and world witness points
};

class PathProblem final : public optim::Problem {
 public:
  /// Builds the pattern. The path (and its models) must outlive the problem and stay unchanged.
  explicit PathProblem(const Path& path);
  ~PathProblem() override;

  int dimension() const override;
  std::vector<optim::TermType> termTypes() const override;
  bool bounds(VecX& lower, VecX& upper) const override;
  optim::JacobianFormat jacobianFormat() const override { return optim::JacobianFormat::kSparse; }
  void evaluateSparse(const VecX& x, VecX& phi, optim::SparseJacobian* J) override;

  const Path& path() const;
  /// The Jacobian's pattern (values zero): rows = terms x slices x feature rows.
  const optim::SparseJacobian& pattern() const;
  /// Row range [begin, end) of term i at slice t (t within the term's slices).
  std::pair<int, int> rows(int term, int t) const;
  /// Per-term values at x (evaluates once; does not touch timing()).
  std::vector<TermValue> termValues(const VecX& x);

  /// Per slice of x, the counted collision pairs of its mode (those collision features sum
  /// over) whose signed distance is below their margin + `within` (metres, >= 0), the deepest
  /// into its margin first (distance - margin ascending). `margin` (metres) is the margin of the
  /// pairs the mode's rules leave at the feature's. Bounding spheres and world AABBs skip the
  /// pairs that are farther for certain, as in an evaluation; about one evaluation's collision
  /// work with a wider threshold. T empty vectors when the path has no collision term. Does not
  /// touch timing().
  std::vector<std::vector<NearPair>> nearPairs(const VecX& x, double margin, double within);

  const Timing& timing() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lgp::komo
