#pragma once
// Internal to level 1: the terms of the end-space NLP. A TermPlan says which terms a structure
// gets (built once per problem, structural); a TermWriter evaluates them at the current
// configuration of a PlanarChain into a RowSet, one row per term in the plan's order, with exact
// derivatives. Every term compares bodies with each other and is written in one body's frame, so
// the joints above the bodies' common ancestor drop out (docs/end-space.md).
//
// Files: psi_terms.cpp (the paper's psi: support area, equal heights, spread, centring, load
// centring), stability.cpp (static stability), non_penetration.cpp.

#include <algorithm>
#include <vector>

#include "footprint.hpp"
#include "lgp/levels/end_space.hpp"
#include "planar_chain.hpp"

namespace lgp::levels::detail {

struct SupportTerm {
  int body, supporter;  // the object and one of its supporters
  int inner, outer;     // which footprint must lie within which
  bool innerRound;
};

struct PairTerm {
  int a, b;
};

/// A weight carried by the body whose stability a StabilityTerm states: `weight` kg acting at
/// the point `local` (xy in `body`'s frame).
struct LoadPoint {
  int body;
  Vec2 local;
  double weight;
};

/// One contact patch of a body on a supporter: the footprint of `owner` (the body or the
/// supporter, patchOwner()), shrunk by the stability margin.
struct Patch {
  int owner;
  bool round;
  double radius;  // round: the shrunk radius
  Vec2 half;      // box: the shrunk half extents
};

/// Static stability of one placed body: the centre of mass of its load (itself, what it carries
/// entirely, shares of what it carries with others) lies in the convex hull of its contact
/// patches, shrunk by the margin. Rows: one for a single round patch (in the patch owner's
/// frame), four for a single box patch (ditto), one for two round patches of one radius (a
/// capsule) and kHullDirections for other sets of patches (in the body's frame).
struct StabilityTerm {
  int body;
  std::vector<LoadPoint> load;
  double totalWeight;
  std::vector<Patch> patches;
  /// Two round patches of one radius: one row, the distance to the segment between them.
  bool capsule() const;
  int rows() const;
};

/// Directions of the support function that bound the hull of several patches: the hull is
/// approximated by the polygon of its supporting lines at 16 equally spaced normals, which
/// contains it and exceeds it by at most sec(pi/16) - 1 = 2% of the local radius of curvature
/// at a rounded end (1 mm on a 5 cm cylinder); the margin absorbs it.
constexpr int kHullDirections = 16;

/// The stability terms of a structure (placed bodies only; bodies whose rows would be constant,
/// such as an unloaded object resting on its own footprint, get none). `margin` in metres;
/// a patch is shrunk by at most half its smallest radius or half extent.
std::vector<StabilityTerm> planStability(const Structure& s, const std::vector<BodyGeometry>& geo,
                                         double margin);

struct TermPlan {
  std::vector<BodyGeometry> geo;
  std::vector<SupportTerm> supports;
  std::vector<int> multiSupported;      // placed bodies with >= 2 supporters
  std::vector<int> centred;             // placed bodies resting on objects only
  std::vector<std::vector<int>> loads;  // per entry of `loaded`: the body and all above it
  std::vector<int> loaded;              // centred bodies with something above them
  std::vector<StabilityTerm> stability;
  std::vector<PairTerm> pairs;
  Reach reach;               // of the scene's robot
  std::vector<int> reached;  // placed bodies with a reach row (when reach.bounded)
};

/// Scratch of a TermWriter (supporter points, a load centre's Jacobian), kept across
/// evaluations to avoid allocation.
struct TermScratch {
  std::vector<Vec2> l, w;
  std::vector<Vec2> dg;      // per column: d(load centre)/dq (dense, zero between uses)
  std::vector<char> dgMark;  // per column: listed in dgCols
  std::vector<int> dgCols;   // the columns written into dg
};

class TermWriter {
 public:
  TermWriter(const PlanarChain& chain, const Structure& s, const scene::Objective& params,
             const EndSpaceOptions& options, double clearance, const TermPlan& plan, RowSet& rows,
             TermScratch& scratch)
      : K(chain),
        S(s),
        P(params),
        opt(options),
        clearance_(clearance),
        plan_(plan),
        R(rows),
        scratch_(scratch) {}

  // psi_terms.cpp
  void supportArea(const SupportTerm& st);
  void multiSupport(int b);
  void centring(int b);
  void loadCentring(int b, const std::vector<int>& load);
  // stability.cpp
  void stability(const StabilityTerm& t);
  // non_penetration.cpp
  void nonPenetration(const PairTerm& pt);
  // reach_term.cpp
  void reach(int b, const Reach& r);

 private:
  void begin(double value) {
    R.begin();
    R.setValue(value);
  }
  // The point with offset `local` (xy, B's frame) from B's centre, in H's frame; *w: in the
  // world.
  Vec2 rel(int B, const Vec2& local, int H, Vec2* w) const {
    *w = K.point(B, local);
    return K.unrotate(H, *w - K.position(H));
  }
  // row += coef * a^T d(rel(B, ., H)) / dq for the point at world w: B's chain moves the point,
  // H's chain moves the frame (the opposite sign); joints above both cancel.
  void emit(int B, int H, const Vec2& w, const Vec2& a, double coef) {
    emitTo(B, H, w, a, coef, [this](int col, double d) { R.add(col, d); });
  }
  template <class F>
  void emitTo(int B, int H, const Vec2& w, const Vec2& a, double coef, F&& add) const {
    const int stop = K.commonAncestor(B, H);
    const Vec2 aw = coef * K.rotate(H, a);
    K.chainGradient(B, stop, w, aw, add);
    K.chainGradient(H, stop, w, -aw, add);
  }
  double top(int b) const { return K.z(b) + geo(b).top; }
  const BodyGeometry& geo(int b) const { return plan_.geo[b]; }

  Vec3 supportCentre(int b);
  void emitCentre(int b, const Vec2& a, double coef);
  double centringWeight(int b) const;
  Vec2 loadCentre(const StabilityTerm& t, int frame);
  void emitLoad(const StabilityTerm& t, int frame, const Vec2& a, double coef);
  void loadJacobian(const StabilityTerm& t, int frame);
  void emitLoadJacobian(const Vec2& a, double coef);
  void clearLoadJacobian();
  void boxBox(const PairTerm& pt, double scale);
  // The clearance of a pair: the scene's, or EndSpaceOptions::pairClearance where larger.
  double clearanceOf(const PairTerm& pt) const {
    double c = clearance_;
    for (const EndSpaceOptions::PairClearance& p : opt.pairClearance)
      if ((p.a == pt.a && p.b == pt.b) || (p.a == pt.b && p.b == pt.a))
        c = std::max(c, p.clearance);
    return c;
  }

  const PlanarChain& K;
  const Structure& S;
  const scene::Objective& P;
  const EndSpaceOptions& opt;
  double clearance_;
  const TermPlan& plan_;
  RowSet& R;
  TermScratch& scratch_;
};

}  // namespace lgp::levels::detail
