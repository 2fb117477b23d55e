// The reach bound (docs/end-space.md, "Reach"): a placed object's top face within the robot's
// reach (levels/reach.hpp).
#include <algorithm>
#include <cmath>

#include "term_writer.hpp"

namespace lgp::levels::detail {

// The end effector holds an object at a point of its top face, so the face's centre may lie up to
// the face's circumradius beyond the end effector's bound: with d the offset of the top centre
// from the bound's box, its horizontal part shortened by the bound's horizontal radius h
// (d_xy (|d_xy| - h)_+ / |d_xy|, C1 as well), and r = radius + circumradius,
//   scale * (|d|^2 - r^2) / (2 r) <= 0,
// smooth (the squared distance to a box is C1) and, near the boundary, a distance in metres times
// the scale of the other inequalities. Heights are fixed by the structure, so d_z is a constant
// and a face too high for the bound gives a constant, violated row.
void TermWriter::reach(int b, const Reach& r) {
  const double scale = opt.penetrationScale;
  const double rad = r.radius + geo(b).circumradius();
  const Vec2 p = K.position(b);
  const double z = top(b);
  Vec2 d(p.x() - std::clamp(p.x(), r.lower.x(), r.upper.x()),
         p.y() - std::clamp(p.y(), r.lower.y(), r.upper.y()));
  const double n = d.norm();
  d = n > r.horizontal ? Vec2(d * ((n - r.horizontal) / n)) : Vec2::Zero();
  const double dz = z - std::clamp(z, r.lower.z(), r.upper.z());
  begin(scale * (d.squaredNorm() + dz * dz - rad * rad) / (2 * rad));
  K.chainGradient(b, -1, p, d * (scale / rad), [this](int col, double v) { R.add(col, v); });
}

}  // namespace lgp::levels::detail
