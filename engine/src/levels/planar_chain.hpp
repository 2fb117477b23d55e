#pragma once
// Internal to level 1: the end-space kinematics in closed form, and the NLP's rows with a fixed
// sparsity pattern.
//
// Every table and object stands upright (the scene validator enforces it) and a transXYPhi joint
// moves a body in the plane of its supporter's top face, so each body's world pose is a yaw and
// a position whose height the structure fixes. A chain of such joints composes in closed form:
//   theta_b = theta_p + phi_b,   p_b = p_p + R(theta_p) (x_b, y_b) + dz_b e_z,
// and the derivative of a world point w carried by body c's frame with respect to c's joint is
//   d w / d x_c = R(theta_p) e_x,  d w / d y_c = R(theta_p) e_y,  d w / d phi_c = e_z x (w - p_c).
// Every term of the end space compares bodies with each other, so it is evaluated in a body's
// own frame: the joints above the two bodies' lowest common ancestor move both rigidly and drop
// out exactly. That keeps each row local to the towers involved (a sparse Newton matrix) and
// costs O(chain length) per point instead of generic frame-tree Jacobians.

#include <vector>

#include "lgp/core/pose.hpp"

namespace lgp::levels::detail {

class PlanarChain {
 public:
  /// `parent[b]`: the body b's joint lives on (its first supporter), -1 for a fixed body;
  /// `dof[b]`: index of b's (x, y, phi) in the variables, -1 for a fixed body; `dz[b]`: height of
  /// b's centre above its parent's centre; `fixed[b]`: world pose of a fixed body (upright).
  /// `order`: every body after its parent.
  PlanarChain(std::vector<int> parent, std::vector<int> dof, std::vector<double> dz,
              const std::vector<Pose>& fixed, std::vector<int> order);

  int numBodies() const { return static_cast<int>(parent_.size()); }
  int parent(int b) const { return parent_[b]; }
  int dof(int b) const { return dof_[b]; }

  /// World poses of every body at the variables x.
  void forward(const double* x);

  const Vec2& position(int b) const { return p_[b]; }  // world xy of the centre, metres
  double z(int b) const { return z_[b]; }              // world z of the centre, metres
  double yaw(int b) const { return theta_[b]; }
  /// World xy of the point with offset `local` (xy, b's frame) from b's centre.
  Vec2 point(int b, const Vec2& local) const { return p_[b] + rotate(b, local); }
  Vec2 rotate(int b, const Vec2& v) const {
    return Vec2(c_[b] * v.x() - s_[b] * v.y(), s_[b] * v.x() + c_[b] * v.y());
  }
  Vec2 unrotate(int b, const Vec2& v) const {
    return Vec2(c_[b] * v.x() + s_[b] * v.y(), -s_[b] * v.x() + c_[b] * v.y());
  }
  Pose pose(int b) const;

  /// Lowest common ancestor of a and b (a body is its own ancestor): the first body both
  /// chains share; -1 when they end at different fixed bodies.
  int commonAncestor(int a, int b) const;

  /// Calls f(column, d) for the 3 columns of every joint on the chain from `body` up to (not
  /// including) `stop`, with d = a^T (d w / d q) for the world point w carried by the chain.
  template <class F>
  void chainGradient(int body, int stop, const Vec2& w, const Vec2& a, F&& f) const {
    for (int c = body; c != stop && dof_[c] >= 0; c = parent_[c]) {
      const int p = parent_[c];
      const Vec2 r = w - p_[c];
      f(dof_[c] + 0, a.x() * c_[p] + a.y() * s_[p]);
      f(dof_[c] + 1, -a.x() * s_[p] + a.y() * c_[p]);
      f(dof_[c] + 2, a.y() * r.x() - a.x() * r.y());
    }
  }

 private:
  std::vector<int> parent_, dof_, order_, depth_;
  std::vector<double> dz_;
  std::vector<Vec2> p_;
  std::vector<double> z_, theta_, c_, s_;
};

/// The rows of an NLP whose sparsity pattern is fixed: first recorded once (pattern mode: every
/// add() names a column), then evaluated any number of times writing values in place.
class RowSet {
 public:
  void startPattern(int numVariables);
  /// Sorts and merges each row's columns into the fixed CSR pattern; numeric mode from now on.
  void finishPattern();
  bool recording() const { return recording_; }

  /// Begins the next row (rows come in the same order in both modes); returns its index.
  int begin();
  void setValue(double v) { values_[current_] = v; }
  void add(int column, double d) {
    if (recording_)
      pending_.back().push_back(column);
    else
      jac_[rowStart_[current_] + slot_[column]] += d;
  }
  /// Back to the first row, for the next evaluation.
  void rewind() { next_ = 0; }

  int rows() const { return static_cast<int>(values_.size()); }
  int columnsCount() const { return static_cast<int>(slot_.size()); }  // the variables
  int used() const { return next_; }
  double value(int r) const { return values_[r]; }
  const std::vector<int>& rowStart() const { return rowStart_; }  // size rows + 1
  const std::vector<int>& columns() const { return columns_; }
  const std::vector<double>& jacobian() const { return jac_; }  // CSR values

 private:
  bool recording_ = false;
  int next_ = 0, current_ = -1;
  std::vector<std::vector<int>> pending_;
  std::vector<int> rowStart_, columns_, slot_;
  std::vector<double> values_, jac_;
};

}  // namespace lgp::levels::detail
