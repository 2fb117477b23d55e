#include "lgp/levels/end_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <limits>
#include "lgp/optim/solver.hpp"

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

// One term row: value and sparse gradient entries (col, value), sorted and merged on finish.
struct Row {
  double value = 0;
  std::vector<std::pair<int, double>> entries;
  void clear() {
    value = 0;
    entries.clear();
  }
  // entries += coef * (row r of J)
  void add(const kin::Jacobian& J, int r, double coef) {
    for (size_t c = 0; c < J.cols.size(); ++c)
      entries.emplace_back(J.cols[c], coef * J.J(r, static_cast<Eigen::Index>(c)));
  }
  // entries += coef * u^T (rows 0..2 of J)
  void addDot(const kin::Jacobian& J, const Vec3& u, double coef) {
    for (size_t c = 0; c < J.cols.size(); ++c)
      entries.emplace_back(J.cols[c], coef * u.dot(J.J.col(static_cast<Eigen::Index>(c)).head<3>()));
  }
  void finish() {
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    size_t w = 0;
    for (size_t i = 0; i < entries.size(); ++i) {
      if (w > 0 && entries[w - 1].first == entries[i].first)
        entries[w - 1].second += entries[i].second;
      else
        entries[w++] = entries[i];
    }
    entries.resize(w);
  }
};

struct SupportTerm {
  int body, supporter;  // the object and one of its supporters
  int inner, outer;     // which footprint must lie within which
  bool innerRound;
};

struct PairTerm {
  int a, b;
  bool bothRound;
};

}  // namespace

struct EndSpaceProblem::Impl {
  std::vector<BodyGeometry> geo;
  std::vector<SupportTerm> supports;
  std::vector<int> multiSupported;   // placed bodies with >= 2 supporters
  std::vector<int> centred;          // placed bodies (>= 1 supporter)
  std::vector<std::vector<int>> loads;  // per entry of `loaded`: the body and all above it
  std::vector<int> loaded;           // placed bodies with something above them
  std::vector<PairTerm> pairs;
  std::vector<optim::TermType> types;

  kin::Data data;
  std::vector<Row> rows;
  int m = 0;

  // sparse pattern of the last evaluation
  bool havePattern = false;
  std::vector<std::vector<int>> patternCols;

  kin::Jacobian J1, J2, J3;
  std::vector<kin::Jacobian> Js;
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

  // The end-state kinematics, in support order.
  bodyFrame_.assign(n, -1);
  for (int b : supportOrder(S)) {
    kin::Frame f;
    f.name = bodyName(scene, b);
    const bool free = !S.isTable(b) && S.placed[b];
    if (free) {
      const int sup = S.supporters[b][0];
      f.parent = bodyFrame_[sup];
      f.origin = Pose::translation(Vec3(0, 0, I.geo[sup].top + I.geo[b].bottom));
      f.joint.type = kin::JointType::TransXYPhi;
    } else {
      f.origin = S.isTable(b) ? scene.tables[b].pose : scene.objects[S.objectIndex(b)].pose;
    }
    f.shapes.push_back({I.geo[b].shape, Pose()});
    bodyFrame_[b] = model_.addFrame(std::move(f));
  }
  I.data = kin::Data(model_);
  kin::forward(model_, I.data, model_.neutralConfiguration());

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
      const double z = I.data.pose[bodyFrame_[b]].pos.z();
      lo[b] = z - I.geo[b].bottom;
      hi[b] = z + I.geo[b].top;
    }
    auto rests = [&](int a, int b) {
      return std::find(S.supporters[a].begin(), S.supporters[a].end(), b) != S.supporters[a].end();
    };
    for (int a = S.numTables; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (!S.placed[a] && !S.placed[b]) continue;
        if (std::min(hi[a], hi[b]) - std::max(lo[a], lo[b]) <= 1e-6) continue;
        if (rests(a, b) || rests(b, a)) continue;
        I.pairs.push_back({a, b, I.geo[a].round && I.geo[b].round});
        addInfo(TermKind::kNonPenetration, T::kIneq, a, b, 1);
      }
  }
  I.m = static_cast<int>(I.types.size());
  I.rows.resize(I.m);
}

EndSpaceProblem::~EndSpaceProblem() = default;

std::vector<optim::TermType> EndSpaceProblem::termTypes() const { return impl_->types; }

optim::JacobianFormat EndSpaceProblem::jacobianFormat() const {
  return model_.nq() <= 60 ? optim::JacobianFormat::kDense : optim::JacobianFormat::kSparse;
}

VecX EndSpaceProblem::initialGuess(Rng& rng) const {
  VecX x(model_.nq());
  for (int i = 0; i < x.size(); ++i) x[i] = rng.normal(0.0, options_.noise);
  return x;
}

std::vector<Pose> EndSpaceProblem::bodyPoses(const VecX& x) {
  kin::forward(model_, impl_->data, x);
  std::vector<Pose> out(structure_.numBodies());
  for (int b = 0; b < structure_.numBodies(); ++b) out[b] = impl_->data.pose[bodyFrame_[b]];
  return out;
}

namespace {

// Evaluates every term into rows (the order of EndSpaceProblem's TermInfo list).
struct Evaluator {
  const kin::Model& model;
  const Structure& S;
  const EndSpaceOptions& opt;
  const scene::Objective& objective;
  const std::vector<int>& frame;
  EndSpaceProblem::Impl& I;
  int r = 0;

  Row& next() {
    Row& row = I.rows[r++];
    row.clear();
    return row;
  }

  // World point at height `dz` above body b's centre, with its Jacobian.
  Vec3 point(int b, double dz, kin::Jacobian& J) {
    return kin::position(model, I.data, frame[b], Vec3(0, 0, dz), &J);
  }

  void supportArea(const SupportTerm& st) {
    const double scale = objective.supportPrecision;
    const Vec2 H = I.geo[st.outer].supportHalf();
    auto bound = [&](const Vec3& p, const kin::Jacobian& J, const Vec2& lim) {
      for (int axis = 0; axis < 2; ++axis)
        for (double sign : {1.0, -1.0}) {
          Row& row = next();
          row.value = scale * (sign * p[axis] - lim[axis]);
          row.add(J, axis, scale * sign);
        }
    };
    if (st.innerRound) {
      const Vec3 p = kin::relativePosition(model, I.data, frame[st.outer], frame[st.inner],
                                           Vec3::Zero(), &I.J1);
      bound(p, I.J1, H - Vec2::Constant(I.geo[st.inner].radius));
    } else {
      const Vec2 h = I.geo[st.inner].half;
      for (double sx : {1.0, -1.0})
        for (double sy : {1.0, -1.0}) {
          const Vec3 p = kin::relativePosition(model, I.data, frame[st.outer], frame[st.inner],
                                               Vec3(sx * h.x(), sy * h.y(), 0), &I.J1);
          bound(p, I.J1, H);
        }
    }
  }

  // Mean of the supporters' top-centre points (the contact plane) and their Jacobians in I.Js.
  Vec3 supportCentre(int b) {
    const auto& sup = S.supporters[b];
    I.Js.resize(sup.size());
    Vec3 c = Vec3::Zero();
    for (size_t j = 0; j < sup.size(); ++j) c += point(sup[j], I.geo[sup[j]].top, I.Js[j]);
    return c / static_cast<double>(sup.size());
  }

  void multiSupport(int b, const scene::Objective& w) {
    const auto& sup = S.supporters[b];
    const double k = static_cast<double>(sup.size());
    // equal heights of the further supporters' tops
    const Vec3 p0 = point(sup[0], I.geo[sup[0]].top, I.J1);
    for (size_t j = 1; j < sup.size(); ++j) {
      const Vec3 pj = point(sup[j], I.geo[sup[j]].top, I.J2);
      Row& row = next();
      row.value = w.supportPrecision * (pj.z() - p0.z());
      row.add(I.J2, 2, w.supportPrecision);
      row.add(I.J1, 2, -w.supportPrecision);
      row.finish();
    }
    // spread: w (1 - d_j), d_j = |p_j - c|
    const Vec3 c = supportCentre(b);
    std::vector<Vec3> p(sup.size());
    for (size_t j = 0; j < sup.size(); ++j) p[j] = I.data.pose[frame[sup[j]]] * Vec3(0, 0, I.geo[sup[j]].top);
    for (size_t j = 0; j < sup.size(); ++j) {
      const Vec3 v = p[j] - c;
      const double d = v.norm();
      Row& row = next();
      row.value = w.spreadWeight * (1.0 - d);
      const Vec3 u = d > 1e-12 ? Vec3(v / d) : Vec3::Zero();
      // d(d) = u^T (J_j - mean_i J_i)
      for (size_t i = 0; i < sup.size(); ++i)
        row.addDot(I.Js[i], u, -w.spreadWeight * ((i == j ? 1.0 : 0.0) - 1.0 / k));
      row.finish();
    }
  }

  void centring(int b, const scene::Objective& w) {
    const double weight = S.supporters[b].size() >= 2 ? w.centringWeightSeveral : w.centringWeightSingle;
    const Vec3 c = supportCentre(b);
    const Vec3 p = point(b, -I.geo[b].bottom, I.J1);
    const double k = static_cast<double>(S.supporters[b].size());
    for (int axis = 0; axis < 3; ++axis) {
      Row& row = next();
      row.value = weight * (p[axis] - c[axis]);
      row.add(I.J1, axis, weight);
      for (const kin::Jacobian& Js : I.Js) row.add(Js, axis, -weight / k);
      row.finish();
    }
  }

  void loadCentring(int b, const std::vector<int>& load, const scene::Objective& w) {
    const double weight = S.supporters[b].size() >= 2 ? w.centringWeightSeveral : w.centringWeightSingle;
    const Vec3 c = supportCentre(b);
    const double k = static_cast<double>(S.supporters[b].size());
    double mass = 0;
    for (int a : load) mass += I.geo[a].volume;
    Vec3 g = Vec3::Zero();
    Row& rx = next();
    Row& ry = next();
    for (int a : load) {
      const double wa = I.geo[a].volume / mass;
      g += wa * point(a, 0.0, I.J2);
      rx.add(I.J2, 0, weight * wa);
      ry.add(I.J2, 1, weight * wa);
    }
    for (const kin::Jacobian& Js : I.Js) {
      rx.add(Js, 0, -weight / k);
      ry.add(Js, 1, -weight / k);
    }
    rx.value = weight * (g.x() - c.x());
    ry.value = weight * (g.y() - c.y());
    rx.finish();
    ry.finish();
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

  bool farApart(const PairTerm& pt, Row& row, double scale) {
    const Vec3 pa = point(pt.a, 0.0, I.J1), pb = point(pt.b, 0.0, I.J2);
    Vec3 v = pb - pa;
    v.z() = 0;
    const double dist = v.norm();
    const double gap = dist - I.geo[pt.a].circumradius() - I.geo[pt.b].circumradius();
    if (gap <= opt.nearMargin) return false;
    const Vec3 u = v / dist;
    row.value = -scale * gap;
    row.addDot(I.J2, u, -scale);
    row.addDot(I.J1, u, scale);
    return true;
  }

  // Footprint signed distance of two upright bodies at overlapping heights (then it is their
  // 3D distance): exact closed forms for circle-circle, circle-box and box-box (the latter:
  // the nearest corner-to-box distance when apart, the separating-axis overlap when
  // penetrating), written into `row` as -scale * d with the exact gradient.
  void nonPenetration(const PairTerm& pt) {
    const double scale = opt.penetrationScale;
    const BodyGeometry &ga = I.geo[pt.a], &gb = I.geo[pt.b];
    Row& row = next();
    if (ga.round && gb.round) {
      const Vec3 pa = point(pt.a, 0.0, I.J1), pb = point(pt.b, 0.0, I.J2);
      Vec3 v = pb - pa;
      v.z() = 0;
      const double dist = v.norm();
      const Vec3 u = dist > 1e-12 ? Vec3(v / dist) : Vec3::UnitX();
      row.value = -scale * (dist - ga.radius - gb.radius);
      row.addDot(I.J2, u, -scale);
      row.addDot(I.J1, u, scale);
    } else if (farApart(pt, row, scale)) {
      // bounding circles farther apart than nearMargin: their gap, a lower bound, is enough
    } else if (ga.round != gb.round) {
      const int box = ga.round ? pt.b : pt.a, disc = ga.round ? pt.a : pt.b;
      const Vec3 l = kin::relativePosition(model, I.data, frame[box], frame[disc], Vec3::Zero(), &I.J1);
      Vec2 g;
      const double d = pointBoxDistance(l.head<2>(), I.geo[box].half, &g) - I.geo[disc].radius;
      row.value = -scale * d;
      row.add(I.J1, 0, -scale * g.x());
      row.add(I.J1, 1, -scale * g.y());
    } else {
      // corners of each box in the other's frame
      double sat = -std::numeric_limits<double>::infinity();
      double nearest = std::numeric_limits<double>::infinity();
      kin::Jacobian* satJ = nullptr;
      int satAxis = 0;
      double satSign = 0;
      kin::Jacobian* nearJ = nullptr;
      Vec2 nearGrad = Vec2::Zero();
      I.Js.resize(8);
      for (int side = 0; side < 2; ++side) {
        const int host = side == 0 ? pt.a : pt.b, guest = side == 0 ? pt.b : pt.a;
        const Vec2 h = I.geo[host].half, hg = I.geo[guest].half;
        // per axis of the host: extreme corner coordinates of the guest
        double minC[2] = {1e300, 1e300}, maxC[2] = {-1e300, -1e300};
        int minK[2] = {0, 0}, maxK[2] = {0, 0};
        for (int k = 0; k < 4; ++k) {
          const Vec3 corner((k & 1 ? 1 : -1) * hg.x(), (k & 2 ? 1 : -1) * hg.y(), 0);
          kin::Jacobian& J = I.Js[side * 4 + k];
          const Vec3 l = kin::relativePosition(model, I.data, frame[host], frame[guest], corner, &J);
          Vec2 g;
          const double d = pointBoxDistance(l.head<2>(), h, &g);
          if (d < nearest) {
            nearest = d;
            nearJ = &J;
            nearGrad = g;
          }
          for (int ax = 0; ax < 2; ++ax) {
            if (l[ax] < minC[ax]) minC[ax] = l[ax], minK[ax] = side * 4 + k;
            if (l[ax] > maxC[ax]) maxC[ax] = l[ax], maxK[ax] = side * 4 + k;
          }
        }
        for (int ax = 0; ax < 2; ++ax) {
          const double above = minC[ax] - h[ax];   // guest beyond the host's + face
          const double below = -h[ax] - maxC[ax];  // guest beyond the host's - face
          if (above > sat) sat = above, satJ = &I.Js[minK[ax]], satAxis = ax, satSign = 1;
          if (below > sat) sat = below, satJ = &I.Js[maxK[ax]], satAxis = ax, satSign = -1;
        }
      }
      if (sat < 0) {  // penetrating: minus the smallest overlap over the four axes
        row.value = -scale * sat;
        row.add(*satJ, satAxis, -scale * satSign);
      } else {        // apart: the nearest corner is one end of the closest pair
        row.value = -scale * nearest;
        row.add(*nearJ, 0, -scale * nearGrad.x());
        row.add(*nearJ, 1, -scale * nearGrad.y());
      }
      // the same columns whichever branch: both frames' coordinates
      for (int k = 0; k < 8; ++k) row.add(I.Js[k], 0, 0.0);
    }
    row.finish();
  }
};

}  // namespace

void EndSpaceProblem::evaluateRows(const VecX& x) {
  Impl& I = *impl_;
  kin::forward(model_, I.data, x);
  Evaluator e{model_, structure_, options_, scene_.objective, bodyFrame_, I};
  for (const SupportTerm& st : I.supports) e.supportArea(st);
  for (int b : I.multiSupported) e.multiSupport(b, scene_.objective);
  for (int b : I.centred) e.centring(b, scene_.objective);
  for (size_t i = 0; i < I.loaded.size(); ++i) e.loadCentring(I.loaded[i], I.loads[i], scene_.objective);
  for (const PairTerm& p : I.pairs) e.nonPenetration(p);
  if (e.r != I.m) throw std::logic_error("EndSpaceProblem: term count mismatch");
}

void EndSpaceProblem::evaluate(const VecX& x, VecX& phi, MatX* J) {
  evaluateRows(x);
  const Impl& I = *impl_;
  phi.resize(I.m);
  for (int i = 0; i < I.m; ++i) phi[i] = I.rows[i].value;
  if (!J) return;
  J->setZero(I.m, model_.nq());
  for (int i = 0; i < I.m; ++i)
    for (const auto& [c, v] : I.rows[i].entries) (*J)(i, c) += v;
}

void EndSpaceProblem::evaluateSparse(const VecX& x, VecX& phi, optim::SparseJacobian* J) {
  evaluateRows(x);
  Impl& I = *impl_;
  phi.resize(I.m);
  for (int i = 0; i < I.m; ++i) phi[i] = I.rows[i].value;
  if (!J) return;
  // The pattern is structural (each row's columns are those of the frames involved), so it is
  // built once; the values are then written in place.
  bool same = I.havePattern && J->rows() == I.m && J->cols() == model_.nq() &&
              J->nonZeros() > 0;
  if (same) {
    for (int i = 0; i < I.m && same; ++i) {
      const auto& e = I.rows[i].entries;
      const int begin = J->outerIndexPtr()[i], end = J->outerIndexPtr()[i + 1];
      if (end - begin != static_cast<int>(e.size())) same = false;
      for (int k = begin; same && k < end; ++k) same = J->innerIndexPtr()[k] == e[k - begin].first;
    }
  }
  if (!same) {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < I.m; ++i)
      for (const auto& [c, v] : I.rows[i].entries) t.emplace_back(i, c, v);
    J->resize(I.m, model_.nq());
    J->setFromTriplets(t.begin(), t.end());
    J->makeCompressed();
    I.havePattern = true;
    return;
  }
  double* values = J->valuePtr();
  for (int i = 0; i < I.m; ++i) {
    const int begin = J->outerIndexPtr()[i];
    const auto& e = I.rows[i].entries;
    for (size_t k = 0; k < e.size(); ++k) values[begin + k] = e[k].second;
  }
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
