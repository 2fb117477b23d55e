// Non-penetration of bodies at overlapping heights (docs/end-space.md, term 7): their 3D distance
// is the distance of their footprints, in closed form.
#include <limits>

#include "term_writer.hpp"

namespace lgp::levels::detail {

// -scale * (d - clearance) <= 0 with d the footprint signed distance of two upright bodies at
// overlapping heights: exact closed forms for circle-circle, circle-box and box-box (the latter:
// the nearest corner-to-box distance when apart, the separating-axis overlap when penetrating),
// with the exact gradient. Pairs whose bounding circles are farther apart than nearMargin use the
// circle gap, a lower bound.
void TermWriter::nonPenetration(const PairTerm& pt) {
  const double scale = opt.penetrationScale;
  const double clearance = clearanceOf(pt);
  const BodyGeometry &ga = geo(pt.a), &gb = geo(pt.b);
  Vec2 w;
  const Vec2 l = rel(pt.b, Vec2::Zero(), pt.a, &w);  // b's centre in a's frame
  const double dist = l.norm();
  const Vec2 u = dist > 1e-12 ? Vec2(l / dist) : Vec2::UnitX();
  const bool circles = ga.round && gb.round;
  const double gap =
      dist - (circles ? ga.radius + gb.radius : ga.circumradius() + gb.circumradius());
  if (circles || gap > opt.nearMargin) {
    begin(-scale * (gap - clearance));
    emit(pt.b, pt.a, w, u, -scale);
  } else if (ga.round != gb.round) {
    const int box = ga.round ? pt.b : pt.a, disc = ga.round ? pt.a : pt.b;
    const Vec2 ld = rel(disc, Vec2::Zero(), box, &w);
    Vec2 g;
    const double d = pointBoxDistance(ld, geo(box).half, &g) - geo(disc).radius;
    begin(-scale * (d - clearance));
    emit(disc, box, w, g, -scale);
  } else {
    boxBox(pt, scale);
  }
}

void TermWriter::boxBox(const PairTerm& pt, double scale) {
  const double clearance = clearanceOf(pt);
  struct Corner {
    int host, guest;
    Vec2 w;
  };
  Corner corners[8];
  double sat = -std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();
  int satK = 0, satAxis = 0, nearK = 0;
  double satSign = 0;
  Vec2 nearGrad = Vec2::Zero();
  for (int side = 0; side < 2; ++side) {
    const int host = side == 0 ? pt.a : pt.b, guest = side == 0 ? pt.b : pt.a;
    const Vec2 h = geo(host).half, hg = geo(guest).half;
    // per axis of the host: extreme corner coordinates of the guest
    constexpr double kInf = std::numeric_limits<double>::infinity();  // "none yet"
    double minC[2] = {kInf, kInf}, maxC[2] = {-kInf, -kInf};
    int minK[2] = {0, 0}, maxK[2] = {0, 0};
    for (int k = 0; k < 4; ++k) {
      Corner& c = corners[side * 4 + k];
      c.host = host;
      c.guest = guest;
      const Vec2 l =
          rel(guest, Vec2((k & 1 ? 1 : -1) * hg.x(), (k & 2 ? 1 : -1) * hg.y()), host, &c.w);
      Vec2 g;
      const double d = pointBoxDistance(l, h, &g);
      if (d < nearest) nearest = d, nearK = side * 4 + k, nearGrad = g;
      for (int ax = 0; ax < 2; ++ax) {
        if (l[ax] < minC[ax]) minC[ax] = l[ax], minK[ax] = side * 4 + k;
        if (l[ax] > maxC[ax]) maxC[ax] = l[ax], maxK[ax] = side * 4 + k;
      }
    }
    for (int ax = 0; ax < 2; ++ax) {
      const double above = minC[ax] - h[ax];   // guest beyond the host's + face
      const double below = -h[ax] - maxC[ax];  // guest beyond the host's - face
      if (above > sat) sat = above, satK = minK[ax], satAxis = ax, satSign = 1;
      if (below > sat) sat = below, satK = maxK[ax], satAxis = ax, satSign = -1;
    }
  }
  if (sat < 0) {  // penetrating: minus the smallest overlap over the four axes
    const Corner& c = corners[satK];
    begin(-scale * (sat - clearance));
    emit(c.guest, c.host, c.w, Vec2::Unit(satAxis), -scale * satSign);
  } else {  // apart: the nearest corner is one end of the closest pair
    const Corner& c = corners[nearK];
    begin(-scale * (nearest - clearance));
    emit(c.guest, c.host, c.w, nearGrad, -scale);
  }
}

}  // namespace lgp::levels::detail
