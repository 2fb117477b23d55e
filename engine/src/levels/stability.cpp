// Static stability (docs/end-space.md, term 6). A placed body Y is in equilibrium when the
// resultant of its weight and of the forces from what it carries lies in the convex hull of its
// contact patches with its supporters (rigid bodies, compressive contact forces). The resultant:
//   - everything Y carries entirely (U(Y): bodies all of whose supporters are Y or in U(Y)) acts
//     with its weight at its centre: by the equilibrium of that subsystem, exact;
//   - a body c that rests on Y's subsystem and on something outside it (a board bridging towers)
//     passes down a share of its load, L_c / k_c for each of its k_c supporters, at the centre of
//     that contact patch. Shares of a statically indeterminate support are an assumption: equal
//     shares at the patch centres keep the rows structural. In the tower domain a bridge rests
//     on two pillars of equal depth, usually on one board, and then it is entirely carried.
// The patches: where Y rests on X, the smaller footprint of the two (the support-area terms keep
// it within the other's top face). Each patch is shrunk by the margin before the hull is taken.
#include <algorithm>
#include <cmath>
#include <limits>

#include "term_writer.hpp"

namespace lgp::levels::detail {

bool StabilityTerm::capsule() const {
  return patches.size() == 2 && patches[0].round && patches[1].round &&
         std::abs(patches[0].radius - patches[1].radius) < 1e-12;
}

int StabilityTerm::rows() const {
  if (capsule()) return 1;
  if (patches.size() >= 2) return kHullDirections;
  return patches[0].round ? 1 : 4;
}

std::vector<StabilityTerm> planStability(const Structure& s, const std::vector<BodyGeometry>& geo,
                                         double margin) {
  const int n = s.numBodies();
  const std::vector<int> order = supportOrder(s);
  // Structural load each body passes down, kg: its mass plus the shares of what rests on it.
  std::vector<double> load(n, 0.0);
  for (auto it = order.rbegin(); it != order.rend(); ++it) load[*it] += geo[*it].mass;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int c = *it;
    const auto& sup = s.supporters[c];
    for (int x : sup) load[x] += load[c] / static_cast<double>(sup.size());
  }
  // The loop above adds c's share to x after c is complete: x comes before c in `order`, so
  // visiting in reverse order finishes every body before its supporters.

  std::vector<StabilityTerm> out;
  std::vector<char> in(n);
  for (int y = s.numTables; y < n; ++y) {
    if (!s.placed[y] || s.supporters[y].empty()) continue;
    StabilityTerm t;
    t.body = y;
    std::fill(in.begin(), in.end(), 0);
    in[y] = 1;
    t.load.push_back({y, Vec2::Zero(), geo[y].mass});
    for (int b : order) {
      const auto& sup = s.supporters[b];
      if (in[b] || sup.empty()) continue;
      if (std::all_of(sup.begin(), sup.end(), [&](int x) { return in[x] != 0; })) {
        in[b] = 1;
        t.load.push_back({b, Vec2::Zero(), geo[b].mass});
      }
    }
    for (int c = s.numTables; c < n; ++c) {
      if (in[c]) continue;
      const auto& sup = s.supporters[c];
      for (int x : sup)
        if (in[x])
          t.load.push_back({patchOwner(geo[c], c, geo[x], x), Vec2::Zero(),
                            load[c] / static_cast<double>(sup.size())});
    }
    t.totalWeight = 0;
    for (const LoadPoint& p : t.load) t.totalWeight += p.weight;
    bool constant = true;
    for (const LoadPoint& p : t.load) constant = constant && p.body == y;
    for (int x : s.supporters[y]) {
      const int owner = patchOwner(geo[y], y, geo[x], x);
      const BodyGeometry& g = geo[owner];
      Patch p;
      p.owner = owner;
      p.round = g.round;
      const double m = std::min(margin, 0.5 * (g.round ? g.radius : g.half.minCoeff()));
      p.radius = g.radius - m;
      p.half = g.half - Vec2::Constant(m);
      t.patches.push_back(p);
      constant = constant && owner == y;
    }
    if (constant || !(t.totalWeight > 0)) continue;  // a load at Y's centre on Y's own footprint
    out.push_back(std::move(t));
  }
  return out;
}

// The load's centre of mass in `frame`'s coordinates; the world points of the load go to
// scratch w (for the derivatives).
Vec2 TermWriter::loadCentre(const StabilityTerm& t, int frame) {
  scratch_.w.resize(t.load.size());
  Vec2 g = Vec2::Zero();
  for (size_t i = 0; i < t.load.size(); ++i)
    g += t.load[i].weight / t.totalWeight *
         rel(t.load[i].body, t.load[i].local, frame, &scratch_.w[i]);
  return g;
}

// row += coef * a^T d(load centre in frame)/dq (after loadCentre).
void TermWriter::emitLoad(const StabilityTerm& t, int frame, const Vec2& a, double coef) {
  for (size_t i = 0; i < t.load.size(); ++i)
    emit(t.load[i].body, frame, scratch_.w[i], a, coef * t.load[i].weight / t.totalWeight);
}

// The load centre's Jacobian (both rows) into scratch dg, for terms with several rows over it:
// each row then costs one pass over the columns instead of one over the load's chains.
void TermWriter::loadJacobian(const StabilityTerm& t, int frame) {
  auto& dg = scratch_.dg;
  auto& mark = scratch_.dgMark;
  if (dg.size() < static_cast<size_t>(R.columnsCount())) {
    dg.assign(R.columnsCount(), Vec2::Zero());
    mark.assign(R.columnsCount(), 0);
  }
  for (size_t i = 0; i < t.load.size(); ++i) {
    const double f = t.load[i].weight / t.totalWeight;
    for (int axis = 0; axis < 2; ++axis)
      emitTo(t.load[i].body, frame, scratch_.w[i], Vec2::Unit(axis), f, [&](int col, double d) {
        if (!mark[col]) {
          mark[col] = 1;
          scratch_.dgCols.push_back(col);
        }
        dg[col][axis] += d;
      });
  }
}

// row += coef * a^T dg (after loadJacobian).
void TermWriter::emitLoadJacobian(const Vec2& a, double coef) {
  for (int col : scratch_.dgCols) R.add(col, coef * a.dot(scratch_.dg[col]));
}

void TermWriter::clearLoadJacobian() {
  for (int col : scratch_.dgCols) {
    scratch_.dg[col].setZero();
    scratch_.dgMark[col] = 0;
  }
  scratch_.dgCols.clear();
}

void TermWriter::stability(const StabilityTerm& t) {
  const double scale = P.supportPrecision;
  if (t.patches.size() == 1) {
    // One patch: in its owner's frame, centred on it.
    const Patch& p = t.patches[0];
    const Vec2 g = loadCentre(t, p.owner);
    if (p.round) {
      // |g| - r: kinked only at the patch centre, deep inside the feasible side (the row is
      // inactive there), and as well scaled as the support-area rows wherever the load is
      const double d = g.norm();
      begin(scale * (d - p.radius));
      emitLoad(t, p.owner, d > 1e-12 ? Vec2(g / d) : Vec2::Zero(), scale);
    } else {
      loadJacobian(t, p.owner);
      for (int axis = 0; axis < 2; ++axis)
        for (double sign : {1.0, -1.0}) {
          begin(scale * (sign * g[axis] - p.half[axis]));
          emitLoadJacobian(sign * Vec2::Unit(axis), scale);
        }
      clearLoadJacobian();
    }
    return;
  }
  if (t.capsule()) {
    // Two equal discs (a board on two cylinders): their hull is a capsule, the points within
    // rho of the segment between the centres a, b. Row: |g - p| - rho, p the nearest point of
    // the segment; its derivative: u . (dg - (1 - s) da - s db), u = (g - p) / |g - p| (the
    // term in ds vanishes: u is normal to the segment where s is inside (0, 1)).
    const int frame = t.body;
    const Vec2 g = loadCentre(t, frame);
    const Patch &pa = t.patches[0], &pb = t.patches[1];
    Vec2 wa, wb;
    const Vec2 a = rel(pa.owner, Vec2::Zero(), frame, &wa);
    const Vec2 b = rel(pb.owner, Vec2::Zero(), frame, &wb);
    const Vec2 e = b - a;
    const double len2 = e.squaredNorm();
    const double along = len2 > 1e-18 ? std::clamp((g - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    const Vec2 v = g - (a + along * e);
    const double d = v.norm();
    const Vec2 u = d > 1e-12 ? Vec2(v / d) : Vec2::Zero();
    begin(scale * (d - pa.radius));
    emitLoad(t, frame, u, scale);
    // Both centres' columns in the pattern, whatever the weights at the first evaluation.
    emit(pa.owner, frame, wa, R.recording() ? Vec2::Ones() : u, -scale * (1 - along));
    emit(pb.owner, frame, wb, R.recording() ? Vec2::Ones() : u, -scale * along);
    return;
  }
  // Several patches: in Y's frame, the hull's support function at kHullDirections normals,
  //   n . g <= max over the patches' points q of (n . q + rho_q),
  // the points being round patches' centres (rho their radius) and box patches' corners (0).
  const int frame = t.body;
  const Vec2 g = loadCentre(t, frame);
  struct HullPoint {
    int owner;
    Vec2 l, w;
    double rho;
  };
  // The hull of the supports' corners (4 per box, one disc per round one) is built from at most
  // the first kHullSupporters supporters, in a fixed array: no allocation per evaluation. With
  // more, the hull of a subset is smaller, so the constraint is conservative, never wrong.
  constexpr int kHullSupporters = 8;
  HullPoint pts[4 * kHullSupporters];
  int np = 0;
  for (const Patch& p : t.patches) {
    if (p.round) {
      HullPoint& h = pts[np++];
      h.owner = p.owner;
      h.rho = p.radius;
      h.l = rel(p.owner, Vec2::Zero(), frame, &h.w);
    } else {
      for (int k = 0; k < 4; ++k) {
        HullPoint& h = pts[np++];
        h.owner = p.owner;
        h.rho = 0;
        h.l = rel(p.owner, Vec2((k & 1 ? 1 : -1) * p.half.x(), (k & 2 ? 1 : -1) * p.half.y()),
                  frame, &h.w);
      }
    }
    // no room for another box's 4 corners: the first supporters bound the hull (a subset)
    if (np > 4 * (kHullSupporters - 1)) break;
  }
  loadJacobian(t, frame);
  for (int j = 0; j < kHullDirections; ++j) {
    const double angle = 2 * M_PI * j / kHullDirections;
    const Vec2 nrm(std::cos(angle), std::sin(angle));
    int best = 0;
    double support = -std::numeric_limits<double>::infinity();  // none yet
    for (int i = 0; i < np; ++i) {
      const double v = nrm.dot(pts[i].l) + pts[i].rho;
      if (v > support) support = v, best = i;
    }
    begin(scale * (nrm.dot(g) - support));
    emitLoadJacobian(nrm, scale);
    // The pattern is recorded once: it must hold the columns of every point that can be the
    // maximum.
    if (R.recording())
      for (int i = 0; i < np; ++i) emit(pts[i].owner, frame, pts[i].w, nrm, 0.0);
    emit(pts[best].owner, frame, pts[best].w, nrm, -scale);
  }
  clearLoadJacobian();
}

}  // namespace lgp::levels::detail
