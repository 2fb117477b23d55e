// Queries: shape poses from forward kinematics, signed distance (closed forms between spheres
// and capsules, FCL's GJK/EPA otherwise), its Jacobian, and the broad-phase proximity query.

#include <algorithm>
#include <cassert>
#include <cmath>

#include "workspace.hpp"

namespace lgp::collision {

namespace {

bool isRound(geom::ShapeType t) {
  return t == geom::ShapeType::kSphere || t == geom::ShapeType::kCapsule;
}

// The core of a sphere (a point) or capsule (a segment along the local z axis), world frame.
struct Segment {
  Vec3 p, q;
  double radius;
};

Segment roundCore(const geom::Shape& s, const Pose& pose) {
  const double half = s.type == geom::ShapeType::kCapsule ? 0.5 * s.size[1] : 0.0;
  const Vec3 axis = pose.rot * Vec3::UnitZ();
  return Segment{pose.pos - half * axis, pose.pos + half * axis, s.size[0]};
}

// Closest points c1 on [p1, q1] and c2 on [p2, q2] (Ericson, Real-Time Collision Detection,
// 5.1.9); either segment may be a point.
void closestPoints(const Segment& s1, const Segment& s2, Vec3* c1, Vec3* c2) {
  const Vec3 d1 = s1.q - s1.p, d2 = s2.q - s2.p, r = s1.p - s2.p;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-24;  // squared length of a point (metres^2)
  double s = 0.0, t = 0.0;
  if (a > kTiny || e > kTiny) {
    if (a <= kTiny) {
      t = std::clamp(f / e, 0.0, 1.0);
    } else {
      const double c = d1.dot(r);
      if (e <= kTiny) {
        s = std::clamp(-c / a, 0.0, 1.0);
      } else {
        const double b = d1.dot(d2);
        const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
        s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
        t = (b * s + f) / e;
        if (t < 0.0) {
          t = 0.0;
          s = std::clamp(-c / a, 0.0, 1.0);
        } else if (t > 1.0) {
          t = 1.0;
          s = std::clamp((b - c) / a, 0.0, 1.0);
        }
      }
    }
  }
  *c1 = s1.p + s * d1;
  *c2 = s2.p + t * d2;
}

// Any unit vector perpendicular to u (|u| > 0).
Vec3 perpendicular(const Vec3& u) {
  const Vec3 other = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return u.cross(other).normalized();
}

// Spheres and capsules: exact closed form. Where the cores meet (their signed distance is 0:
// a point or a segment has no volume) the normal is not unique; we pick the normal of the
// plane of two crossing segments, else a direction perpendicular to the segment, else +z,
// turned towards B's centre.
void roundSignedDistance(const Segment& A, const Segment& B, const Vec3& centreA,
                         const Vec3& centreB, DistanceResult* out) {
  Vec3 ca, cb;
  closestPoints(A, B, &ca, &cb);
  const Vec3 diff = cb - ca;
  const double core = diff.norm();
  Vec3 n;
  if (core > 1e-12) {
    n = diff / core;
  } else {
    const Vec3 ua = A.q - A.p, ub = B.q - B.p;
    const Vec3 cross = ua.cross(ub);
    if (cross.norm() > 1e-9 * ua.norm() * ub.norm() && cross.norm() > 0.0)
      n = cross.normalized();
    else if (ua.norm() > 1e-12)
      n = perpendicular(ua);
    else if (ub.norm() > 1e-12)
      n = perpendicular(ub);
    else
      n = Vec3::UnitZ();
    if (n.dot(centreB - centreA) < 0) n = -n;
  }
  out->normal = n;
  out->pointA = ca + A.radius * n;
  out->pointB = cb - B.radius * n;
  out->distance = core - A.radius - B.radius;
}

}  // namespace

void update(const Model& model, Data& data, const kin::Model& kinModel, const kin::Data& kinData) {
  Data::Workspace& ws = data.workspace();
  assert(ws.model == &model && "collision::Data was made from another Model");
  assert(ws.revision == model.revision() && "the active shapes changed: make a new Data");
  assert(static_cast<int>(kinData.pose.size()) == kinModel.numFrames());
  (void)kinModel;
  for (int i = 0; i < model.numShapes(); ++i)
    ws.pose[i] = kinData.pose[model.frameOf(i)] * model.localPose(i);
}

double signedDistance(const Model& model, Data& data, int a, int b, DistanceResult* result) {
  assert(result);
  assert(a >= 0 && a < model.numShapes() && b >= 0 && b < model.numShapes() && a != b);
  const Data::Workspace& ws = data.workspace();
  const geom::Shape& sa = model.shape(a);
  const geom::Shape& sb = model.shape(b);
  if (isRound(sa.type) && isRound(sb.type)) {
    roundSignedDistance(roundCore(sa, ws.pose[a]), roundCore(sb, ws.pose[b]), ws.pose[a].pos,
                        ws.pose[b].pos, result);
  } else {
    detail::convexSignedDistance(model, ws, a, b, result);
  }
  return result->distance;
}

void distanceJacobian(const Model& model, Data& data, const kin::Model& kinModel,
                      const kin::Data& kinData, int a, int b, const DistanceResult& r,
                      kin::Jacobian* J) {
  assert(J);
  Data::Workspace& ws = data.workspace();
  kin::pointJacobianWorld(kinModel, kinData, model.frameOf(a), r.pointA, &ws.jacA);
  kin::pointJacobianWorld(kinModel, kinData, model.frameOf(b), r.pointB, &ws.jacB);
  // Union of the two ascending column lists.
  const std::vector<int>& ca = ws.jacA.cols;
  const std::vector<int>& cb = ws.jacB.cols;
  J->cols.clear();
  ws.posA.resize(ca.size());
  ws.posB.resize(cb.size());
  size_t i = 0, j = 0;
  while (i < ca.size() || j < cb.size()) {
    const int k = static_cast<int>(J->cols.size());
    if (j == cb.size() || (i < ca.size() && ca[i] < cb[j])) {
      ws.posA[i] = k;
      J->cols.push_back(ca[i++]);
    } else if (i == ca.size() || cb[j] < ca[i]) {
      ws.posB[j] = k;
      J->cols.push_back(cb[j++]);
    } else {
      ws.posA[i] = ws.posB[j] = k;
      J->cols.push_back(ca[i]);
      ++i, ++j;
    }
  }
  J->J.setZero(1, static_cast<Eigen::Index>(J->cols.size()));
  for (size_t c = 0; c < cb.size(); ++c)
    J->J(0, ws.posB[c]) += r.normal.dot(ws.jacB.J.col(static_cast<Eigen::Index>(c)));
  for (size_t c = 0; c < ca.size(); ++c)
    J->J(0, ws.posA[c]) -= r.normal.dot(ws.jacA.J.col(static_cast<Eigen::Index>(c)));
}

QueryStats proximities(const Model& model, Data& data, const kin::Model& kinModel,
                       const kin::Data& kinData, const ProximityOptions& options,
                       std::vector<Proximity>& out) {
  assert(options.IsValid(nullptr));
  Data::Workspace& ws = data.workspace();
  assert(ws.model == &model && ws.revision == model.revision());
  std::vector<std::pair<int, int>>& pairs = ws.candidates;
  if (options.bruteForce) {
    pairs.clear();
    for (int a = 0; a < model.numShapes(); ++a)
      for (int b = a + 1; b < model.numShapes(); ++b)
        if (model.isPairAllowed(a, b)) pairs.emplace_back(a, b);
  } else {
    detail::broadPhasePairs(model, ws, options.margin, pairs);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const std::pair<int, int>& p) {
                                 return !model.isPairAllowed(p.first, p.second);
                               }),
                pairs.end());
    std::sort(pairs.begin(), pairs.end());
  }

  QueryStats stats;
  stats.candidatePairs = static_cast<int>(pairs.size());
  size_t count = 0;
  DistanceResult r;
  for (const auto& [a, b] : pairs) {
    signedDistance(model, data, a, b, &r);
    ++stats.narrowPhaseCalls;
    if (!(r.distance < options.margin)) continue;
    if (out.size() <= count) out.emplace_back();
    Proximity& p = out[count++];
    p.shapeA = a;
    p.shapeB = b;
    p.result = r;
    if (options.jacobians) {
      distanceJacobian(model, data, kinModel, kinData, a, b, r, &p.jacobian);
    } else {
      p.jacobian.cols.clear();
      p.jacobian.J.resize(1, 0);
    }
  }
  out.resize(count);
  stats.reported = static_cast<int>(count);
  return stats;
}

}  // namespace lgp::collision
