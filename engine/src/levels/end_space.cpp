#include "lgp/levels/end_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lgp/optim/solver.hpp"
#include "planar_chain.hpp"

namespace lgp::levels {

const char* termKindName(TermKind kind) {
  switch (kind) {
    case TermKind::kSupportArea: return "support_area";
    case TermKind::kEqualHeight: return "equal_height";
    case TermKind::kSpread: return "spread";
    case TermKind::kCentring: return "centring";
    case TermKind::kLoadCentring: return "load_centring";
    case TermKind::kNonPenetration: return "non_penetration";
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
  return true;
}

namespace {

// The footprint and vertical extent of a body, all in its own (upright) centre frame.
struct BodyGeometry {
  geom::Shape shape;
  bool round = false;
  double radius = 0;           // round bodies
  Vec2 half = Vec2::Zero();    // box bodies: half extents in x, y
  double top = 0, bottom = 0;  // heights of the top face above / the bottom below the centre
  double area = 0;             // footprint area, m^2
  double volume = 0;
  double circumradius() const { return round ? radius : half.norm(); }
  // The rectangle a point may occupy on the top face (round tops: the inscribed square).
  Vec2 supportHalf() const { return round ? Vec2::Constant(radius * M_SQRT1_2) : half; }
};

BodyGeometry geometryOf(const scene::Scene& scene, int body) {
  BodyGeometry g;
  const int nt = static_cast<int>(scene.tables.size());
  if (body < nt) {
    g.shape = geom::Shape::box(scene.tables[body].size.x(), scene.tables[body].size.y(),
                               scene.tables[body].size.z());
  } else {
    g.shape = scene.objects[body - nt].primitiveShape();
  }
  g.round = g.shape.type == geom::ShapeType::Cylinder;
  g.radius = g.round ? g.shape.size[0] : 0;
  g.half = g.round ? Vec2::Constant(g.radius) : Vec2(0.5 * g.shape.size[0], 0.5 * g.shape.size[1]);
  g.top = g.shape.topHeight();
  g.bottom = g.shape.bottomDepth();
  g.area = g.round ? M_PI * g.radius * g.radius : 4 * g.half.x() * g.half.y();
  g.volume = g.shape.volume();
  return g;
}

struct SupportTerm {
  int body, supporter;  // the object and one of its supporters
  int inner, outer;     // which footprint must lie within which
  bool innerRound;
};

struct PairTerm {
  int a, b;
};

}  // namespace

struct EndSpaceProblem::Impl {
  std::vector<BodyGeometry> geo;
  std::vector<SupportTerm> supports;
  std::vector<int> multiSupported;      // placed bodies with >= 2 supporters
  std::vector<int> centred;             // placed bodies resting on objects only
  std::vector<std::vector<int>> loads;  // per entry of `loaded`: the body and all above it
  std::vector<int> loaded;              // centred bodies with something above them
  std::vector<PairTerm> pairs;
  std::vector<optim::TermType> types;
  std::vector<int> variable;  // per body: index of its x, or -1

  std::unique_ptr<detail::PlanarChain> chain;
  detail::RowSet rows;
  int m = 0;
  std::vector<Vec2> l, w;  // scratch: supporter points in a frame, and in the world
};

EndSpaceProblem::EndSpaceProblem(const scene::Scene& scene, const Structure& structure,
                                 const EndSpaceOptions& options)
    : scene_(scene), structure_(structure), options_(options), impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("EndSpaceOptions: " + why);
  validateStructure(scene, structure);
  Impl& I = *impl_;
  const Structure& S = structure_;
  const int n = S.numBodies();
  I.geo.resize(n);
  for (int b = 0; b < n; ++b) I.geo[b] = geometryOf(scene, b);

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
      dz[b] = I.geo[parent[b]].top + I.geo[b].bottom;
    } else {
      fixed[b] = S.isTable(b) ? scene.tables[b].pose : scene.objects[S.objectIndex(b)].pose;
    }
  }
  I.variable = dof;
  I.chain = std::make_unique<detail::PlanarChain>(parent, dof, dz, fixed, order);
  const VecX zero = VecX::Zero(nq_);
  I.chain->forward(zero.data());

  using T = optim::TermType;
  auto addInfo = [&](TermKind k, T t, int body, int other, int count) {
    for (int i = 0; i < count; ++i) {
      info_.push_back({k, t, body, other});
      I.types.push_back(t);
    }
  };
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b]) continue;
    for (int s : S.supporters[b]) {
      SupportTerm st{b, s, b, s, true};
      if (I.geo[b].area > I.geo[s].area) std::swap(st.inner, st.outer);
      st.innerRound = I.geo[st.inner].round;
      I.supports.push_back(st);
      addInfo(TermKind::kSupportArea, T::kIneq, b, s, st.innerRound ? 4 : 16);
    }
  }
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b]) continue;
    const auto& sup = S.supporters[b];
    if (sup.size() >= 2) {
      I.multiSupported.push_back(b);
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
    I.centred.push_back(b);
    addInfo(TermKind::kCentring, T::kSos, b, -1, 3);
  }
  for (int b = 0; b < n; ++b) {
    if (S.isTable(b) || !S.placed[b] || !onObjects(b)) continue;
    std::vector<int> up = S.above(b);
    if (up.empty()) continue;
    up.insert(up.begin(), b);
    I.loaded.push_back(b);
    I.loads.push_back(std::move(up));
    addInfo(TermKind::kLoadCentring, T::kSos, b, -1, 2);
  }
  if (options_.nonPenetration) {
    // Heights are fixed by the structure (transXYPhi moves in the plane only): pairs whose
    // vertical extents overlap can collide, all others never.
    std::vector<double> lo(n), hi(n);
    for (int b = 0; b < n; ++b) {
      lo[b] = I.chain->z(b) - I.geo[b].bottom;
      hi[b] = I.chain->z(b) + I.geo[b].top;
    }
    auto rests = [&](int a, int b) {
      return std::find(S.supporters[a].begin(), S.supporters[a].end(), b) != S.supporters[a].end();
    };
    for (int a = S.numTables; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (!S.placed[a] && !S.placed[b]) continue;
        if (std::min(hi[a], hi[b]) - std::max(lo[a], lo[b]) <= 1e-6) continue;
        if (rests(a, b) || rests(b, a)) continue;
        I.pairs.push_back({a, b});
        addInfo(TermKind::kNonPenetration, T::kIneq, a, b, 1);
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
  return nq_ <= 60 ? optim::JacobianFormat::kDense : optim::JacobianFormat::kSparse;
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

namespace {

// Evaluates every term into the rows (the order of EndSpaceProblem's TermInfo list). Every
// derivative comes from PlanarChain::chainGradient through rel()/emit().
struct Evaluator {
  const detail::PlanarChain& K;
  const Structure& S;
  const EndSpaceOptions& opt;
  const scene::Objective& objective;
  EndSpaceProblem::Impl& I;
  detail::RowSet& R;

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
    const int stop = K.commonAncestor(B, H);
    const Vec2 aw = coef * K.rotate(H, a);
    auto add = [this](int col, double d) { R.add(col, d); };
    K.chainGradient(B, stop, w, aw, add);
    K.chainGradient(H, stop, w, -aw, add);
  }

  double top(int b) const { return K.z(b) + I.geo[b].top; }

  void supportArea(const SupportTerm& st) {
    const double scale = objective.supportPrecision;
    const Vec2 H = I.geo[st.outer].supportHalf();
    auto bound = [&](const Vec2& l, const Vec2& w, const Vec2& lim) {
      for (int axis = 0; axis < 2; ++axis)
        for (double sign : {1.0, -1.0}) {
          begin(scale * (sign * l[axis] - lim[axis]));
          emit(st.inner, st.outer, w, sign * Vec2::Unit(axis), scale);
        }
    };
    Vec2 w;
    if (st.innerRound) {
      const Vec2 l = rel(st.inner, Vec2::Zero(), st.outer, &w);
      bound(l, w, H - Vec2::Constant(I.geo[st.inner].radius));
    } else {
      const Vec2 h = I.geo[st.inner].half;
      for (double sx : {1.0, -1.0})
        for (double sy : {1.0, -1.0}) {
          const Vec2 l = rel(st.inner, Vec2(sx * h.x(), sy * h.y()), st.outer, &w);
          bound(l, w, H);
        }
    }
  }

  // The supporters' top-centre points (the contact plane) in the first supporter's frame
  // (I.l, world: I.w) and their mean (xy in that frame, z in the world).
  Vec3 supportCentre(int b) {
    const auto& sup = S.supporters[b];
    I.l.resize(sup.size());
    I.w.resize(sup.size());
    Vec3 c = Vec3::Zero();
    for (size_t j = 0; j < sup.size(); ++j) {
      I.l[j] = rel(sup[j], Vec2::Zero(), sup[0], &I.w[j]);
      c += Vec3(I.l[j].x(), I.l[j].y(), top(sup[j]));
    }
    return c / static_cast<double>(sup.size());
  }
  // row += coef * a^T d(mean supporter point)/dq
  void emitCentre(int b, const Vec2& a, double coef) {
    const auto& sup = S.supporters[b];
    const double k = static_cast<double>(sup.size());
    for (size_t j = 1; j < sup.size(); ++j) emit(sup[j], sup[0], I.w[j], a, coef / k);
  }

  void multiSupport(int b) {
    const auto& sup = S.supporters[b];
    const double k = static_cast<double>(sup.size());
    // equal heights of the further supporters' tops (constant: heights are structural)
    for (size_t j = 1; j < sup.size(); ++j)
      begin(objective.supportPrecision * (top(sup[j]) - top(sup[0])));
    // spread: w (1 - d_j), d_j = |p_j - c|, a distance, so any frame will do: the first
    // supporter's
    const Vec3 c = supportCentre(b);
    for (size_t j = 0; j < sup.size(); ++j) {
      const Vec3 v = Vec3(I.l[j].x(), I.l[j].y(), top(sup[j])) - c;
      const double d = v.norm();
      begin(objective.spreadWeight * (1.0 - d));
      const Vec2 u = d > 1e-12 ? Vec2(v.head<2>() / d) : Vec2::Zero();
      // d(d) = u^T (dp_j - mean_i dp_i); p_0 is constant in its own frame
      for (size_t i = 1; i < sup.size(); ++i)
        emit(sup[i], sup[0], I.w[i], u,
             -objective.spreadWeight * ((i == j ? 1.0 : 0.0) - 1.0 / k));
    }
  }

  double centringWeight(int b) const {
    return S.supporters[b].size() >= 2 ? objective.centringWeightSeveral
                                       : objective.centringWeightSingle;
  }

  // weight * (bottom centre - supporters' centre), xy in the first supporter's frame (the
  // squared norm, the cost, is that of the world-frame offset)
  void centring(int b) {
    const double weight = centringWeight(b);
    const int s0 = S.supporters[b][0];
    const Vec3 c = supportCentre(b);
    Vec2 w;
    const Vec2 l = rel(b, Vec2::Zero(), s0, &w);
    for (int axis = 0; axis < 2; ++axis) {
      begin(weight * (l[axis] - c[axis]));
      emit(b, s0, w, Vec2::Unit(axis), weight);
      emitCentre(b, Vec2::Unit(axis), -weight);
    }
    begin(weight * (K.z(b) - I.geo[b].bottom - c.z()));
  }

  void loadCentring(int b, const std::vector<int>& load) {
    const double weight = centringWeight(b);
    const int s0 = S.supporters[b][0];
    const Vec3 c = supportCentre(b);
    double mass = 0;
    for (int a : load) mass += I.geo[a].volume;
    Vec2 g = Vec2::Zero();
    Vec2 w;
    for (int a : load) g += I.geo[a].volume / mass * rel(a, Vec2::Zero(), s0, &w);
    for (int axis = 0; axis < 2; ++axis) {
      begin(weight * (g[axis] - c[axis]));
      for (int a : load) {
        rel(a, Vec2::Zero(), s0, &w);
        emit(a, s0, w, Vec2::Unit(axis), weight * I.geo[a].volume / mass);
      }
      emitCentre(b, Vec2::Unit(axis), -weight);
    }
  }

  // Signed distance of a point l (in a box body's frame, xy) to that box's footprint and its
  // gradient w.r.t. l: exact, also inside (minus the distance to the nearest edge).
  static double pointBoxDistance(const Vec2& l, const Vec2& h, Vec2* grad) {
    const Vec2 q = l.cwiseMax(-h).cwiseMin(h);
    const Vec2 v = l - q;
    const double out = v.norm();
    if (out > 0) {
      *grad = v / out;
      return out;
    }
    const Vec2 in = h - l.cwiseAbs();  // >= 0
    const int axis = in.x() < in.y() ? 0 : 1;
    *grad = Vec2::Zero();
    (*grad)[axis] = l[axis] >= 0 ? 1.0 : -1.0;
    return -in[axis];
  }

  // Footprint signed distance of two upright bodies at overlapping heights (then it is their
  // 3D distance): exact closed forms for circle-circle, circle-box and box-box (the latter:
  // the nearest corner-to-box distance when apart, the separating-axis overlap when
  // penetrating), written as -scale * d with the exact gradient. Pairs whose bounding circles
  // are farther apart than nearMargin use the circle gap, a lower bound.
  void nonPenetration(const PairTerm& pt) {
    const double scale = opt.penetrationScale;
    const BodyGeometry &ga = I.geo[pt.a], &gb = I.geo[pt.b];
    Vec2 w;
    const Vec2 l = rel(pt.b, Vec2::Zero(), pt.a, &w);  // b's centre in a's frame
    const double dist = l.norm();
    const Vec2 u = dist > 1e-12 ? Vec2(l / dist) : Vec2::UnitX();
    const bool circles = ga.round && gb.round;
    const double gap = dist - (circles ? ga.radius + gb.radius
                                       : ga.circumradius() + gb.circumradius());
    if (circles || gap > opt.nearMargin) {
      begin(-scale * gap);
      emit(pt.b, pt.a, w, u, -scale);
    } else if (ga.round != gb.round) {
      const int box = ga.round ? pt.b : pt.a, disc = ga.round ? pt.a : pt.b;
      const Vec2 ld = rel(disc, Vec2::Zero(), box, &w);
      Vec2 g;
      const double d = pointBoxDistance(ld, I.geo[box].half, &g) - I.geo[disc].radius;
      begin(-scale * d);
      emit(disc, box, w, g, -scale);
    } else {
      boxBox(pt, scale);
    }
  }

  void boxBox(const PairTerm& pt, double scale) {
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
      const Vec2 h = I.geo[host].half, hg = I.geo[guest].half;
      // per axis of the host: extreme corner coordinates of the guest
      double minC[2] = {1e300, 1e300}, maxC[2] = {-1e300, -1e300};
      int minK[2] = {0, 0}, maxK[2] = {0, 0};
      for (int k = 0; k < 4; ++k) {
        Corner& c = corners[side * 4 + k];
        c.host = host;
        c.guest = guest;
        const Vec2 l = rel(guest, Vec2((k & 1 ? 1 : -1) * hg.x(), (k & 2 ? 1 : -1) * hg.y()),
                           host, &c.w);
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
      begin(-scale * sat);
      emit(c.guest, c.host, c.w, Vec2::Unit(satAxis), -scale * satSign);
    } else {  // apart: the nearest corner is one end of the closest pair
      const Corner& c = corners[nearK];
      begin(-scale * nearest);
      emit(c.guest, c.host, c.w, nearGrad, -scale);
    }
  }
};

}  // namespace

void EndSpaceProblem::evaluateRows(const VecX& x) {
  Impl& I = *impl_;
  I.chain->forward(x.data());
  I.rows.rewind();
  Evaluator e{*I.chain, structure_, options_, scene_.objective, I, I.rows};
  for (const SupportTerm& st : I.supports) e.supportArea(st);
  for (int b : I.multiSupported) e.multiSupport(b);
  for (int b : I.centred) e.centring(b);
  for (size_t i = 0; i < I.loaded.size(); ++i) e.loadCentring(I.loaded[i], I.loads[i]);
  for (const PairTerm& p : I.pairs) e.nonPenetration(p);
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

Reward evaluateReward(const scene::Scene& scene, const Structure& s,
                      const std::vector<Pose>& poses) {
  Reward out;
  const std::vector<int> depth = constructionDepths(scene, s);
  const double base = scene.buildSite().topZ();
  double supportSum = 0;
  double cupHeight = -1;
  for (int b = s.numTables; b < s.numBodies(); ++b) {
    if (depth[b] <= 0) continue;
    const scene::Object& o = scene.objects[s.objectIndex(b)];
    const double n = static_cast<double>(s.supporters[b].size());
    supportSum += scene.objective.supportReward * n * n;
    out.depth = std::max(out.depth, depth[b]);
    const geom::Shape shape = o.primitiveShape();
    out.height = std::max(out.height, poses[b].pos.z() + shape.topHeight() - base);
    if (o.kind == scene::ObjectKind::Cup &&
        (scene.objective.cup.empty() || scene.objective.cup == o.name))
      cupHeight = poses[b].pos.z() - shape.bottomDepth() - base;
  }
  if (scene.objective.type == scene::ObjectiveType::Tower)
    out.reward = scene.objective.depthReward * out.depth + supportSum;
  else
    out.reward = cupHeight >= 0 ? scene.objective.heightReward * cupHeight : 0.0;
  return out;
}

optim::Options defaultEndSpaceSolverOptions() {
  optim::Options o;
  o.constraint_tolerance = 1e-4;
  o.gradient_tolerance = 1e-5;
  o.step_tolerance = 1e-3;
  o.max_evaluations = 500;
  // The end space is a large-residual least-squares problem (spread and centring never reach
  // zero), where Gauss-Newton creeps: three steps in a row below 0.1% of the merit end an inner
  // loop (the score moves by well under 0.1 on 100-object problems). A violation that stalls for
  // two outer iterations while mu rises 25x is infeasibility.
  o.cost_tolerance = 1e-3;
  o.infeasible_stall_iterations = 2;
  o.record_trace = true;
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
      case optim::TermType::kSos: out.cost += v * v; break;
      case optim::TermType::kF: out.cost += v; break;
      case optim::TermType::kEq: out.maxEqViolation = std::max(out.maxEqViolation, std::abs(v)); break;
      case optim::TermType::kIneq: out.maxIneqViolation = std::max(out.maxIneqViolation, v); break;
    }
  }
  out.poses = problem.bodyPoses(out.x);
  const Reward r = evaluateReward(scene, structure, out.poses);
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
