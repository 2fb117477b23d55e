#include "planar_chain.hpp"

#include <algorithm>
#include <cmath>

namespace lgp::levels::detail {

PlanarChain::PlanarChain(std::vector<int> parent, std::vector<int> dof, std::vector<double> dz,
                         const std::vector<Pose>& fixed, std::vector<int> order)
    : parent_(std::move(parent)),
      dof_(std::move(dof)),
      order_(std::move(order)),
      dz_(std::move(dz)) {
  const int n = numBodies();
  p_.assign(n, Vec2::Zero());
  z_.assign(n, 0.0);
  theta_.assign(n, 0.0);
  c_.assign(n, 1.0);
  s_.assign(n, 0.0);
  depth_.assign(n, 0);
  for (int b : order_) {
    if (dof_[b] >= 0) {
      depth_[b] = depth_[parent_[b]] + 1;
      continue;
    }
    // Upright: the rotation is a yaw about z.
    const Quat& q = fixed[b].rot;
    theta_[b] = 2.0 * std::atan2(q.z(), q.w());
    c_[b] = std::cos(theta_[b]);
    s_[b] = std::sin(theta_[b]);
    p_[b] = fixed[b].pos.head<2>();
    z_[b] = fixed[b].pos.z();
  }
}

void PlanarChain::forward(const double* x) {
  for (int b : order_) {
    if (dof_[b] < 0) continue;
    const int p = parent_[b];
    const double* q = x + dof_[b];
    p_[b] = p_[p] + rotate(p, Vec2(q[0], q[1]));
    z_[b] = z_[p] + dz_[b];
    theta_[b] = theta_[p] + q[2];
    c_[b] = std::cos(theta_[b]);
    s_[b] = std::sin(theta_[b]);
  }
}

Pose PlanarChain::pose(int b) const {
  return Pose::fromXYZYaw(Vec3(p_[b].x(), p_[b].y(), z_[b]), theta_[b]);
}

int PlanarChain::commonAncestor(int a, int b) const {
  while (depth_[a] > depth_[b]) a = parent_[a];
  while (depth_[b] > depth_[a]) b = parent_[b];
  while (a != b) {
    if (dof_[a] < 0) return -1;  // both at depth 0: distinct fixed roots
    a = parent_[a];
    b = parent_[b];
  }
  return a;
}

void RowSet::startPattern(int numVariables) {
  recording_ = true;
  next_ = 0;
  current_ = -1;
  pending_.clear();
  values_.clear();
  slot_.assign(numVariables, -1);
}

int RowSet::begin() {
  current_ = next_++;
  if (recording_) {
    pending_.emplace_back();
    values_.push_back(0.0);
    return current_;
  }
  values_[current_] = 0.0;
  const int b = rowStart_[current_], e = rowStart_[current_ + 1];
  for (int k = b; k < e; ++k) {
    slot_[columns_[k]] = k - b;
    jac_[k] = 0.0;
  }
  return current_;
}

void RowSet::finishPattern() {
  rowStart_.assign(1, 0);
  columns_.clear();
  for (std::vector<int>& cols : pending_) {
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    columns_.insert(columns_.end(), cols.begin(), cols.end());
    rowStart_.push_back(static_cast<int>(columns_.size()));
  }
  pending_.clear();
  pending_.shrink_to_fit();
  jac_.assign(columns_.size(), 0.0);
  recording_ = false;
  next_ = 0;
}

}  // namespace lgp::levels::detail
