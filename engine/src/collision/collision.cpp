// The FCL side of the collision module, and the only file that includes FCL headers (they cost
// ~4 s of compile time per file).
//
// Narrow phase: FCL 0.7's libccd signed distance (GJK when separated, EPA when penetrating:
// what fcl::distance runs with GST_LIBCCD and enable_signed_distance), called on stack-built
// libccd objects rather than through fcl::distance, for these reasons:
//  - Debian's libfcl is built without NDEBUG, and its compiled copy of that routine aborts on
//    an internal assert ("A is not in region 1", doSimplex2) when shapes touch exactly, e.g.
//    two spheres at distance 0. The routine is header code; compiled here with NDEBUG it is the
//    same algorithm without the abort (exact touching gives distance 0 and coincident witness
//    points, handled below).
//  - libccd's GJK distance loop stops too early in symmetric configurations (see gjkDistance);
//    we use it with the standard termination test instead, and its EPA with an expansion limit.
//  - GJK reports exactly touching shapes as intersecting, and EPA, which orients faces by the
//    origin's side of their planes, then expanded across the face through the origin to a far
//    face (a cylinder standing on a table: -0.465 m instead of 0); our EPA stops there (epa).
//  - Spheres and capsules enter as a point / segment core plus a radius. GJK and EPA are exact
//    on polytopes (boxes, mesh hulls, points, segments) but not on curved surfaces: on
//    cylinders EPA's normal is off by up to ~1e-3, and GJK's by ~1e-3 when the shapes nearly
//    touch. No allocation per query besides EPA's polytope.
//
// Touching pairs, and pairs with a cylinder that penetrate or are closer than its radius, are
// refined by translation: with n the current normal estimate, B is translated along n until it
// is about a cylinder radius away, where GJK is accurate (without this, a cylinder 1e-4 m away
// got a distance off by 1e-4), and the normal found there is the next estimate. Translating B
// along the true normal leaves the normal unchanged, so the true normal is a fixed point of
// this map, and the distance is the translated distance minus the translation. Near the fixed
// point the map contracts by (depth + gap) / (R + gap) (R: radius of curvature of the
// Minkowski difference at the contact; 0 for flat faces); Anderson acceleration makes that a
// few GJK calls. Last, where both contact points are smooth pieces of the surfaces (a
// cylinder's rim against a rim, a vertex or a point), Newton steps on the support functions
// bring the normal to machine precision (GJK's was off by up to ~1e-3 for a rim against a
// nearly parallel cap).

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

#include "workspace.hpp"

// FCL's headers, compiled with NDEBUG (see above). They are system headers: no warnings.
#pragma push_macro("NDEBUG")
#ifndef NDEBUG
#define NDEBUG
#endif
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd-inl.h>
#pragma pop_macro("NDEBUG")
#include <cassert>  // re-arm assert for this file according to the build's NDEBUG

namespace lgp::collision {

namespace {

namespace ccdx = fcl::detail::libccd_extension;

// GJK stops when its lower and upper bounds on the distance are this close (metres). Polytopes
// terminate exactly anyway; for cylinders, GJK converges linearly and the witness normal is
// only as good as ~sqrt(tolerance / size): 1e-14 gives ~7e-7 (1e-12: ~1e-5) for ~8% more time.
constexpr double kGjkTolerance = 1e-14;
// EPA's tolerance on the penetration depth (metres). Polytopes: tight (EPA ends on an exact
// face anyway, but a loose tolerance lets it stop on a face up to that far inside). With a
// cylinder: moderate, as the refinement below does the rest (looser than 1e-6 made EPA pick
// the wrong region of the Minkowski difference now and then).
constexpr double kEpaTolerancePolytope = 1e-12;
constexpr double kEpaToleranceCurved = 1e-6;
// EPA has no iteration limit of its own; on curved shapes with many equally deep directions
// (two coincident cylinders: a whole circle) it ran for 130 ms. Our copy stops after this many
// expansions, keeping the nearest face found so far (random configurations need < 128; two
// coincident cylinders now take 0.7 ms).
constexpr int kMaxEpaExpansions = 128;
constexpr unsigned long kMaxIterations = 500;
// Distances below this (metres) count as touching: the witness points nearly coincide and
// their difference no longer gives a direction.
constexpr double kTouching = 1e-9;
// Separation (metres) kept by the refinement's translated queries: polytopes need only a
// little; with a cylinder GJK needs a gap about its radius to converge to an accurate normal
// (at a gap of R/100 its normal is off by ~1e-3).
constexpr double kGapPolytope = 1e-3;
constexpr int kMaxRefineSteps = 16;
// Refinement stops when the normal changes by less than this in a step (GJK's noise on a
// cylinder's normal is ~5e-8), switches to Anderson acceleration below kAndersonStart, and is
// used only if it got below kAcceptRefinement.
constexpr double kNormalConverged = 2e-7;
constexpr double kAndersonStart = 0.05;
constexpr double kAcceptRefinement = 1e-4;
// How far (metres) B is moved to probe the normal of touching shapes.
constexpr double kProbe = 1e-4;

enum class CoreKind { kPoint, kSegment, kBox, kCylinder, kHull };

// A shape as a convex core plus a radius (spheres: point; capsules: segment; others: radius 0).
struct Core {
  CoreKind kind = CoreKind::kPoint;
  double radius = 0.0;
  Vec3 dims = Vec3::Zero();  // Box: half extents; Cylinder: (radius, half height); Segment:
                             // (half length)
  std::shared_ptr<const std::vector<fcl::Vector3d>> hull;  // Hull: vertices, shape frame
  double boundingRadius = 0.0;  // of the whole shape about its centre, metres
};

// A libccd hull object: vertices in the shape frame (the convex hull is implied by the support
// function, which is all GJK/EPA use).
struct ccd_hull_t : public fcl::detail::ccd_obj_t {
  const fcl::Vector3d* v;
  int n;
};

void supportPoint(const void* obj, const ccd_vec3_t*, ccd_vec3_t* v) {
  ccdVec3Copy(v, &static_cast<const fcl::detail::ccd_obj_t*>(obj)->pos);
}

// A segment along the local z axis from -height to +height (a capsule core).
void supportSegment(const void* obj, const ccd_vec3_t* dir_, ccd_vec3_t* v) {
  const auto* o = static_cast<const fcl::detail::ccd_cap_t*>(obj);
  ccd_vec3_t dir;
  ccdVec3Copy(&dir, dir_);
  ccdQuatRotVec(&dir, &o->rot_inv);
  ccdVec3Set(v, 0.0, 0.0, ccdVec3Z(&dir) >= 0 ? o->height : -o->height);
  ccdQuatRotVec(v, &o->rot);
  ccdVec3Add(v, &o->pos);
}

void supportHull(const void* obj, const ccd_vec3_t* dir_, ccd_vec3_t* v) {
  const auto* o = static_cast<const ccd_hull_t*>(obj);
  ccd_vec3_t dir;
  ccdVec3Copy(&dir, dir_);
  ccdQuatRotVec(&dir, &o->rot_inv);
  const fcl::Vector3d d(dir.v[0], dir.v[1], dir.v[2]);
  int best = 0;
  double bestDot = d.dot(o->v[0]);
  for (int i = 1; i < o->n; ++i) {
    const double s = d.dot(o->v[i]);
    if (s > bestDot) bestDot = s, best = i;
  }
  ccdVec3Set(v, o->v[best].x(), o->v[best].y(), o->v[best].z());
  ccdQuatRotVec(v, &o->rot);
  ccdVec3Add(v, &o->pos);
}

// A core posed in the world, ready for libccd: one of the libccd objects, by kind (separate
// members rather than a union, so that reading the common pose is defined behaviour).
struct CcdShape {
  CoreKind kind = CoreKind::kPoint;
  fcl::detail::ccd_obj_t point;
  fcl::detail::ccd_box_t box;
  fcl::detail::ccd_cyl_t cyl;
  fcl::detail::ccd_cap_t seg;
  ccd_hull_t hull;
  ccd_support_fn support = nullptr;

  const fcl::detail::ccd_obj_t* object() const {
    switch (kind) {
      case CoreKind::kPoint:
        return &point;
      case CoreKind::kSegment:
        return &seg;
      case CoreKind::kBox:
        return &box;
      case CoreKind::kCylinder:
        return &cyl;
      case CoreKind::kHull:
        return &hull;
    }
    return &point;
  }
  fcl::detail::ccd_obj_t* object() {
    return const_cast<fcl::detail::ccd_obj_t*>(std::as_const(*this).object());
  }
  Vec3 position() const {
    const ccd_vec3_t& p = object()->pos;
    return Vec3(p.v[0], p.v[1], p.v[2]);
  }
  void translate(const Vec3& t) {
    ccd_vec3_t tv;
    ccdVec3Set(&tv, t.x(), t.y(), t.z());
    ccdVec3Add(&object()->pos, &tv);
  }
};

CcdShape makeCcdShape(const Core& c, const Pose& pose) {
  CcdShape s;
  s.kind = c.kind;
  switch (c.kind) {
    case CoreKind::kPoint:
      s.support = supportPoint;
      break;
    case CoreKind::kSegment:
      s.seg.radius = 0.0;
      s.seg.height = c.dims[0];
      s.support = supportSegment;
      break;
    case CoreKind::kBox:
      for (int i = 0; i < 3; ++i) s.box.dim[i] = c.dims[i];
      s.support = fcl::detail::supportBox;
      break;
    case CoreKind::kCylinder:
      s.cyl.radius = c.dims[0];
      s.cyl.height = c.dims[1];
      s.support = fcl::detail::supportCyl;
      break;
    case CoreKind::kHull:
      s.hull.v = c.hull->data();
      s.hull.n = static_cast<int>(c.hull->size());
      s.support = supportHull;
      break;
  }
  fcl::detail::ccd_obj_t* o = s.object();
  ccdVec3Set(&o->pos, pose.pos.x(), pose.pos.y(), pose.pos.z());
  const Quat q = pose.rot.normalized();
  ccdQuatSet(&o->rot, q.x(), q.y(), q.z(), q.w());
  ccdQuatInvert2(&o->rot_inv, &o->rot);
  return s;
}

struct CoreDistance {
  bool ok = false;  // false: libccd failed (exception, EPA or GJK gave up)
  double d = 0.0;   // signed distance of the cores
  Vec3 pa, pb;      // witness points on the cores, world frame
};

// libccd's GJK distance loop (_ccdDist in FCL's gjk_libccd-inl.h) with the standard GJK
// termination test. libccd's own loop stops as soon as the new support point is as far from
// the origin as the current closest point, which happens in symmetric configurations: a sphere
// level with the middle of a box edge got the distance to the edge's end vertex (0.71 instead
// of 0.5). Here we stop when the support point cannot lower the distance: |v| - v.w/|v| < tol.
ccd_real_t gjkDistance(const void* obj1, const void* obj2, const ccd_t* ccd, ccd_simplex_t* simplex,
                       ccd_vec3_t* p1, ccd_vec3_t* p2) {
  ccd_real_t lastDist = CCD_REAL_MAX;
  for (unsigned long it = 0; it < ccd->max_iterations; ++it) {
    ccd_vec3_t closest;  // point of the simplex closest to the origin
    ccd_real_t dist;
    const int size = ccdSimplexSize(simplex);
    if (size == 1) {
      ccdVec3Copy(&closest, &ccdSimplexPoint(simplex, 0)->v);
      dist = CCD_SQRT(ccdVec3Len2(&closest));
    } else if (size == 2) {
      dist = CCD_SQRT(ccdVec3PointSegmentDist2(ccd_vec3_origin, &ccdSimplexPoint(simplex, 0)->v,
                                               &ccdSimplexPoint(simplex, 1)->v, &closest));
    } else if (size == 3) {
      dist = CCD_SQRT(ccdVec3PointTriDist2(ccd_vec3_origin, &ccdSimplexPoint(simplex, 0)->v,
                                           &ccdSimplexPoint(simplex, 1)->v,
                                           &ccdSimplexPoint(simplex, 2)->v, &closest));
    } else {
      dist = ccdx::simplexReduceToTriangle(simplex, lastDist, &closest);
    }
    // No progress of the simplex, or (nearly) touching: done.
    if (lastDist - dist < ccd->dist_tolerance || dist < 1e-15) {
      ccdx::extractClosestPoints(simplex, p1, p2, &closest);
      return dist;
    }
    ccd_vec3_t dir;
    ccdVec3Copy(&dir, &closest);
    ccdVec3Scale(&dir, -CCD_ONE);
    ccdVec3Normalize(&dir);
    ccd_support_t w;
    __ccdSupport(obj1, obj2, &dir, ccd, &w);
    lastDist = dist;
    // -dir . w is a lower bound of the distance, dist an upper bound.
    if (dist + ccdVec3Dot(&w.v, &dir) < ccd->dist_tolerance) {
      ccdx::extractClosestPoints(simplex, p1, p2, &closest);
      return dist;
    }
    ccdSimplexAdd(simplex, &w);
  }
  return -CCD_ONE;
}

// Whether the polytope is whole: its faces, edges and vertices name only live elements of it
// and each other (a face's edge has the face among its two, an edge's face has the edge among
// its three), and every edge has a face on both sides. FCL 0.7's expandPolytope breaks this in
// two ways, and EPA then stops and reports a failure (the caller falls back to its refinement
// by translated queries):
// - It walks from face to face across edges (ComputeVisiblePatchRecursive) and dereferences the
//   face on the other side, which is null once a degenerate support point has left an edge with
//   one face (fcl issue #428: an assert in debug builds, a segfault in Debian's release build;
//   met on penetrating boxes of a KOMO path's start).
// - When the silhouette of the patch visible from the new vertex passes a vertex twice
//   (rounding on near-coplanar faces), one new edge gets three new faces; ccdPtAddFace keeps
//   two of them in the edge, and the third names an edge that does not name it back. A later
//   expansion deletes the edge's two faces, frees the edge, and keeps the third face, which
//   still names it: a use-after-free (ThreadSanitizer found it in a level-3 path, the cup's
//   mesh resting on a board: FaceContact.CupMeshOnABoardWhereFclsEpaBreaksItsPolytope).
// consistentPolytope checks the whole polytope (pointers are only compared until they are known
// live); it runs once, on the initial polytope. After each expansion, expansionConsistent checks
// what the expansion made: by induction that keeps the whole polytope consistent, at the cost
// of the new vertex's faces instead of all of them (checking everything every expansion made
// the path benchmark's collision time 55 % longer).
bool consistentPolytope(ccd_pt_t* polytope) {
  std::vector<const void*> vertices, edges, faces;
  ccd_pt_vertex_t* v;
  ccdListForEachEntry(&polytope->vertices, v, ccd_pt_vertex_t, list) { vertices.push_back(v); }
  ccd_pt_edge_t* e;
  ccdListForEachEntry(&polytope->edges, e, ccd_pt_edge_t, list) { edges.push_back(e); }
  ccd_pt_face_t* f;
  ccdListForEachEntry(&polytope->faces, f, ccd_pt_face_t, list) { faces.push_back(f); }
  for (std::vector<const void*>* set : {&vertices, &edges, &faces})
    std::sort(set->begin(), set->end());
  auto live = [](const std::vector<const void*>& set, const void* p) {
    return p && std::binary_search(set.begin(), set.end(), p);
  };
  ccdListForEachEntry(&polytope->edges, e, ccd_pt_edge_t, list) {
    for (int i = 0; i < 2; ++i) {
      const ccd_pt_face_t* g = e->faces[i];
      if (!live(vertices, e->vertex[i]) || !live(faces, g)) return false;
      if (g->edge[0] != e && g->edge[1] != e && g->edge[2] != e) return false;
    }
  }
  ccdListForEachEntry(&polytope->faces, f, ccd_pt_face_t, list) {
    for (const ccd_pt_edge_t* x : f->edge)
      if (!live(edges, x) || (x->faces[0] != f && x->faces[1] != f)) return false;
  }
  return true;
}

// After expandPolytope on a consistent polytope: the faces it added (libccd appends them: the
// tail of the face list, each with the new vertex, which is the tail of the vertex list) are at
// least three, and each of their edges (new, or the kept border) has two faces, this one among
// them.
bool expansionConsistent(ccd_pt_t* polytope) {
  const ccd_pt_vertex_t* added = ccdListEntry(polytope->vertices.prev, ccd_pt_vertex_t, list);
  int faces = 0;
  for (ccd_list_t* item = polytope->faces.prev; item != &polytope->faces; item = item->prev) {
    const ccd_pt_face_t* f = ccdListEntry(item, ccd_pt_face_t, list);
    bool isNew = false;
    for (const ccd_pt_edge_t* x : f->edge) isNew |= x->vertex[0] == added || x->vertex[1] == added;
    if (!isNew) break;
    ++faces;
    for (const ccd_pt_edge_t* x : f->edge)
      if (!x->faces[0] || !x->faces[1] || (x->faces[0] != f && x->faces[1] != f)) return false;
  }
  return faces >= 3;
}

// Whether the origin, which lies on the polytope's boundary to rounding (its nearest feature
// el is within kTouching), also lies within kTouching of the boundary of the Minkowski
// difference M = A - B itself: the shapes touch. The depth is at most M's support value h(n) in
// any unit direction n, so a normal of a face at el (either orientation: the origin's side of a
// plane through it says nothing) with h(n) <= kTouching proves it. FCL's EPA orients the faces
// by the origin's side of their planes, and with the origin on a face it expanded across that
// face and converged on a far one: a table top touching a cylinder's cap face to face got
// -0.465 m with a horizontal normal instead of 0 with +z.
bool touchingAt(const void* obj1, const void* obj2, const ccd_t* ccd, const ccd_pt_el_t* el) {
  if (el->dist > kTouching * kTouching) return false;
  const ccd_pt_face_t* faces[2] = {nullptr, nullptr};
  if (el->type == CCD_PT_FACE) {
    faces[0] = reinterpret_cast<const ccd_pt_face_t*>(el);
  } else if (el->type == CCD_PT_EDGE) {
    const auto* e = reinterpret_cast<const ccd_pt_edge_t*>(el);
    faces[0] = e->faces[0];
    faces[1] = e->faces[1];
  } else {
    return true;  // a vertex of the polytope is a point of M's boundary
  }
  for (const ccd_pt_face_t* f : faces) {
    if (!f) continue;
    ccd_vec3_t *a, *b, *c, ab, ac, dir;
    ccdPtFaceVec3(f, &a, &b, &c);
    ccdVec3Sub2(&ab, b, a);
    ccdVec3Sub2(&ac, c, a);
    ccdVec3Cross(&dir, &ab, &ac);
    if (!(ccdVec3Len2(&dir) > 0)) continue;
    ccdVec3Normalize(&dir);
    for (int side = 0; side < 2; ++side) {
      ccd_support_t w;
      __ccdSupport(obj1, obj2, &dir, ccd, &w);
      if (ccdVec3Dot(&w.v, &dir) <= kTouching) return true;
      ccdVec3Scale(&dir, -CCD_ONE);
    }
  }
  return false;
}

// libccd_extension::__ccdEPA with an expansion limit (kMaxEpaExpansions), the check above, and
// touching contacts recognized (touchingAt) rather than expanded across.
int epa(const void* obj1, const void* obj2, const ccd_t* ccd, ccd_simplex_t* simplex,
        ccd_pt_t* polytope, ccd_pt_el_t** nearest) {
  *nearest = nullptr;
  int ret;
  const int size = ccdSimplexSize(simplex);
  if (size == 4)
    ret = ccdx::simplexToPolytope4(obj1, obj2, ccd, simplex, polytope, nearest);
  else if (size == 3)
    ret = ccdx::convert2SimplexToTetrahedron(obj1, obj2, ccd, simplex, polytope, nearest);
  else
    ret = ccdx::simplexToPolytope2(obj1, obj2, ccd, simplex, polytope, nearest);
  if (ret == -1) return 0;   // touching contact
  if (ret == -2) return -2;  // allocation failed
  if (!consistentPolytope(polytope)) return -2;
  for (int expansion = 0;; ++expansion) {
    *nearest = ccdPtNearest(polytope);
    if (polytope->nearest_type == CCD_PT_EDGE) {
      ccdx::validateNearestFeatureOfPolytopeBeingEdge(polytope);
      *nearest = ccdPtNearest(polytope);
    }
    if (expansion == kMaxEpaExpansions || touchingAt(obj1, obj2, ccd, *nearest)) break;
    ccd_support_t supp;
    if (ccdx::nextSupport(polytope, obj1, obj2, ccd, *nearest, &supp) != 0) break;
    if (ccdx::expandPolytope(polytope, *nearest, &supp) != 0) return -2;
    if (!expansionConsistent(polytope)) {  // broken by the expansion: no answer (failure)
      *nearest = nullptr;
      return -2;
    }
  }
  return 0;
}

// libccd_extension::ccdGJKSignedDist (GJK, then EPA if the shapes intersect) with the GJK
// distance loop and the EPA above.
ccd_real_t gjkEpaSignedDistance(const void* obj1, const void* obj2, const ccd_t* ccd,
                                ccd_vec3_t* p1, ccd_vec3_t* p2) {
  ccd_simplex_t simplex;
  if (ccdx::__ccdGJK(obj1, obj2, ccd, &simplex) != 0)
    return gjkDistance(obj1, obj2, ccd, &simplex, p1, p2);
  ccd_pt_t polytope;
  ccd_pt_el_t* nearest = nullptr;
  ccdPtInit(&polytope);
  ccd_real_t depth = -CCD_ONE;
  if (epa(obj1, obj2, ccd, &simplex, &polytope, &nearest) == 0 && nearest) {
    depth = -CCD_SQRT(nearest->dist);
    ccdx::penEPAPosClosest(nearest, p1, p2);
  }
  ccdPtDestroy(&polytope);
  return depth;
}

CoreDistance ccdSignedDistance(const CcdShape& a, const CcdShape& b, double epaTolerance) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = a.support;
  ccd.support2 = b.support;
  ccd.max_iterations = kMaxIterations;
  ccd.dist_tolerance = kGjkTolerance;
  ccd.epa_tolerance = epaTolerance;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ccd_vec3_t p1, p2;
  ccdVec3Set(&p1, nan, nan, nan);
  ccdVec3Set(&p2, nan, nan, nan);
  CoreDistance r;
  try {
    r.d = gjkEpaSignedDistance(a.object(), b.object(), &ccd, &p1, &p2);
  } catch (const std::exception&) {  // FCL's EPA throws on some degenerate polytopes
    return r;
  }
  r.pa = Vec3(p1.v[0], p1.v[1], p1.v[2]);
  r.pb = Vec3(p2.v[0], p2.v[1], p2.v[2]);
  // On failure the points stay untouched (NaN).
  r.ok = std::isfinite(r.d) && r.pa.allFinite() && r.pb.allFinite();
  return r;
}

// The refinement described at the top of the file, from normal n0 (unit, A to B) and a
// distance estimate dEst < gap, with B moved to about `gap` away. The normal is parametrized by
// theta in the plane orthogonal to n0 (n = normalize(n0 + E theta)); each translated query maps
// theta to the normal it finds there, theta* is that map's fixed point, and Anderson
// acceleration (two differences) finds it in a few queries where plain iteration would contract
// by only (depth + gap) / (R + gap) per query. Fills *out and *normal with the query closest to
// a fixed point; false if none came within kAcceptRefinement.
bool refineByTranslation(const CcdShape& a, const CcdShape& b, const Vec3& n0, double dEst,
                         double gap, CoreDistance* out, Vec3* normal) {
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = n0.unitOrthogonal();
  E.col(1) = n0.cross(E.col(0));
  double lambda = std::max(0.0, gap - dEst);  // B ends up about `gap` away from A
  Vec2 theta = Vec2::Zero();
  Vec2 gPrev[2] = {Vec2::Zero(), Vec2::Zero()};  // last two map values (Anderson history)
  Vec2 fPrev[2] = {Vec2::Zero(), Vec2::Zero()};  // and their residuals
  int history = 0;
  bool have = false;
  double bestResidual = std::numeric_limits<double>::infinity();
  for (int step = 0; step < kMaxRefineSteps; ++step) {
    const Vec3 n = (n0 + E * theta).normalized();
    CcdShape shifted = b;
    shifted.translate(lambda * n);
    const CoreDistance r = ccdSignedDistance(a, shifted, kEpaToleranceCurved);
    if (!r.ok) break;
    if (r.d <= kTouching) {  // not separated: the depth was underestimated
      lambda += gap + std::max(0.0, -r.d);
      history = 0;
      continue;
    }
    const Vec3 nu = (r.pb - r.pa).normalized();
    if (nu.dot(n0) < 0.5) break;  // turned far from the start: keep the best so far
    const Vec2 g(nu.dot(E.col(0)) / nu.dot(n0), nu.dot(E.col(1)) / nu.dot(n0));
    const Vec2 f = g - theta;
    const double residual = (nu - n).norm();
    if (residual < bestResidual) {
      bestResidual = residual;
      // B's witness moved back; then placed at exactly distance * normal from A's (it moves
      // by at most lambda * residual), so that pointB - pointA = distance * normal holds.
      out->pa = r.pa;
      out->d = nu.dot(r.pb - lambda * n - r.pa);
      out->pb = r.pa + out->d * nu;
      out->ok = have = true;
      *normal = nu;
    }
    if (residual < kNormalConverged) break;
    // Far from the fixed point the map is not linear: plain iteration until it is.
    if (residual > kAndersonStart) history = 0;
    // Anderson (type II): theta+ = g - dG gamma, gamma minimizing |f - dF gamma| over the
    // last two differences (one if they are nearly parallel).
    Vec2 next = g;
    if (history > 0) {
      const Vec2 dF0 = f - fPrev[0], dG0 = g - gPrev[0];
      Eigen::Matrix2d dF, dG;
      dF << dF0, fPrev[0] - fPrev[1];
      dG << dG0, gPrev[0] - gPrev[1];
      if (history == 2 && std::abs(dF.determinant()) > 1e-6 * dF.squaredNorm()) {
        next = g - dG * dF.inverse() * f;
      } else if (dF0.squaredNorm() > 0.0) {
        next = g - dG0 * (dF0.dot(f) / dF0.squaredNorm());
      }
    }
    gPrev[1] = gPrev[0];
    fPrev[1] = fPrev[0];
    gPrev[0] = g;
    fPrev[0] = f;
    history = std::min(history + 1, 2);
    theta = next;
  }
  return have && bestResidual < kAcceptRefinement;
}

// The support point s(u) of a core posed in the world (its farthest point along the unit
// direction u) and the Hessian H(u) of its support function h(u) = u . s(u) (the radii of
// curvature; zero for polytopes). False where h has a kink at u: a face, edge or side of the
// core is extreme there, not a single point.
bool smoothSupport(const Core& c, const Pose& pose, const Vec3& u, Vec3* s, Mat3* H) {
  constexpr double kKink = 1e-6;
  const Mat3 R = pose.rotationMatrix();
  H->setZero();
  switch (c.kind) {
    case CoreKind::kPoint:
      *s = pose.pos;
      return true;
    case CoreKind::kSegment: {
      const double t = R.col(2).dot(u);
      *s = pose.pos + (t >= 0 ? c.dims[0] : -c.dims[0]) * R.col(2);
      return std::abs(t) > kKink;
    }
    case CoreKind::kBox: {
      const Vec3 l = R.transpose() * u;
      const Vec3 sign(l.x() >= 0 ? 1 : -1, l.y() >= 0 ? 1 : -1, l.z() >= 0 ? 1 : -1);
      *s = pose.pos + R * sign.cwiseProduct(c.dims);
      return l.cwiseAbs().minCoeff() > kKink;
    }
    case CoreKind::kCylinder: {
      const Vec3 a = R.col(2);
      const double t = a.dot(u);
      const Vec3 pu = u - t * a;
      const double rho = pu.norm();
      if (rho <= kKink || std::abs(t) <= kKink) return false;
      const Vec3 p = pu / rho;
      *s = pose.pos + c.dims[0] * p + (t >= 0 ? c.dims[1] : -c.dims[1]) * a;
      *H = c.dims[0] / rho * (Mat3::Identity() - a * a.transpose() - p * p.transpose());
      return true;
    }
    case CoreKind::kHull: {
      const Vec3 l = R.transpose() * u;
      double best = -std::numeric_limits<double>::infinity(), second = best;
      int bestIndex = 0;
      for (int i = 0; i < static_cast<int>(c.hull->size()); ++i) {
        const double x = l.dot((*c.hull)[i]);
        if (x > best) {
          second = best, best = x, bestIndex = i;
        } else if (x > second) {
          second = x;
        }
      }
      *s = pose * Vec3((*c.hull)[bestIndex]);
      return best - second > kKink;
    }
  }
  return false;
}

// Newton's method on the unit sphere for the normal of a contact between two smooth pieces of
// the cores' surfaces (e.g. a cylinder rim against another rim or a vertex), where GJK's
// normal can be off by up to ~1e-3: the signed distance is the maximum over unit n of
// G(n) = -h_A(n) - h_B(-n), whose gradient is s_B(-n) - s_A(n) and Hessian -(H_A + H_B). Runs
// only where both support functions are smooth and G is locally concave; returns false
// otherwise, leaving the inputs alone.
bool polishSmoothContact(const Core& ca, const Pose& pa, const Core& cb, const Pose& pb,
                         CoreDistance* r, Vec3* normal) {
  Vec3 n = *normal;
  Vec3 sa, sb;
  Mat3 Ha, Hb;
  if (!smoothSupport(ca, pa, n, &sa, &Ha) || !smoothSupport(cb, pb, -n, &sb, &Hb)) return false;
  const double start = n.dot(sb - sa);  // G at the starting normal: a lower bound
  bool converged = false;
  for (int it = 0; it < 8 && !converged; ++it) {
    if (!smoothSupport(ca, pa, n, &sa, &Ha) || !smoothSupport(cb, pb, -n, &sb, &Hb)) return false;
    const Vec3 w = sb - sa;
    const double G = n.dot(w);
    Eigen::Matrix<double, 3, 2> E;
    E.col(0) = n.unitOrthogonal();
    E.col(1) = n.cross(E.col(0));
    const Vec2 g = E.transpose() * w;  // tangent gradient
    const Eigen::Matrix2d hess = -E.transpose() * (Ha + Hb) * E - G * Eigen::Matrix2d::Identity();
    if (!(hess(0, 0) < 0 && hess.determinant() > 0)) return false;  // not a smooth maximum
    const Vec2 step = -hess.inverse() * g;
    if (step.norm() > 1e-2) return false;  // only a local polish of a nearby normal
    converged = step.norm() < 1e-14;
    n = (n + E * step).normalized();
  }
  if (!converged) return false;
  if (!smoothSupport(ca, pa, n, &sa, &Ha) || !smoothSupport(cb, pb, -n, &sb, &Hb)) return false;
  if (n.dot(sb - sa) < start - 1e-15) return false;  // a maximization may not lower G
  r->pa = sa;
  r->d = n.dot(sb - sa);
  r->pb = sa + r->d * n;
  *normal = n;
  return true;
}

Vec3 fallbackDirection(const CcdShape& a, const CcdShape& b) {
  const Vec3 c = b.position() - a.position();
  return c.norm() > 1e-12 ? Vec3(c.normalized()) : Vec3(Vec3::UnitZ());
}

}  // namespace

// --- Model backend -----------------------------------------------------------------------------

struct Model::Backend {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  // one per shape
  std::vector<Core> core;
  std::vector<Vec3> aabbCenter, aabbHalf;  // local AABB of each shape, shape frame
};

namespace detail {

std::shared_ptr<const Model::Backend> makeBackend(const Model& model) {
  auto be = std::make_shared<Model::Backend>();
  const int n = model.numShapes();
  be->geometry.resize(n);
  be->core.resize(n);
  be->aabbCenter.assign(n, Vec3::Zero());
  be->aabbHalf.assign(n, Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    const geom::Shape& s = model.shape(i);
    Core& c = be->core[i];
    switch (s.type) {
      case geom::ShapeType::kBox:
        be->geometry[i] = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
        c.kind = CoreKind::kBox;
        c.dims = 0.5 * s.size;
        break;
      case geom::ShapeType::kCylinder:
        be->geometry[i] = std::make_shared<fcl::Cylinderd>(s.size[0], s.size[1]);
        c.kind = CoreKind::kCylinder;
        c.dims = Vec3(s.size[0], 0.5 * s.size[1], 0.0);
        break;
      case geom::ShapeType::kSphere:
        be->geometry[i] = std::make_shared<fcl::Sphered>(s.size[0]);
        c.kind = CoreKind::kPoint;
        c.radius = s.size[0];
        break;
      case geom::ShapeType::kCapsule:
        be->geometry[i] = std::make_shared<fcl::Capsuled>(s.size[0], s.size[1]);
        c.kind = s.size[1] > 0.0 ? CoreKind::kSegment : CoreKind::kPoint;
        c.radius = s.size[0];
        c.dims = Vec3(0.5 * s.size[1], 0.0, 0.0);
        break;
      case geom::ShapeType::kMesh: {
        // Distances to a mesh are distances to the convex hull of its vertices.
        auto verts = std::make_shared<std::vector<fcl::Vector3d>>(s.mesh->vertices.begin(),
                                                                  s.mesh->vertices.end());
        auto faces = std::make_shared<std::vector<int>>();
        faces->reserve(4 * s.mesh->triangles.size());
        for (const Eigen::Vector3i& t : s.mesh->triangles) {
          faces->push_back(3);
          for (int k = 0; k < 3; ++k) faces->push_back(t[k]);
        }
        be->geometry[i] = std::make_shared<fcl::Convexd>(
            verts, static_cast<int>(s.mesh->triangles.size()), faces);
        c.kind = CoreKind::kHull;
        c.hull = verts;
        break;
      }
    }
    be->geometry[i]->computeLocalAABB();
    const fcl::AABBd& box = be->geometry[i]->aabb_local;
    be->aabbCenter[i] = box.center();
    be->aabbHalf[i] = 0.5 * (box.max_ - box.min_);
    c.boundingRadius = (be->aabbCenter[i].cwiseAbs() + be->aabbHalf[i]).norm();
  }
  return be;
}

void convexSignedDistance(const Model& model, const Data::Workspace& ws, int ia, int ib,
                          DistanceResult* out) {
  const Core& ca = model.backend().core[ia];
  const Core& cb = model.backend().core[ib];
  const CcdShape a = makeCcdShape(ca, ws.pose[ia]);
  const CcdShape b = makeCcdShape(cb, ws.pose[ib]);
  const bool curved = ca.kind == CoreKind::kCylinder || cb.kind == CoreKind::kCylinder;
  // With a cylinder, GJK needs a separation of about its radius to be accurate.
  const double gap = std::max({kGapPolytope, ca.kind == CoreKind::kCylinder ? ca.dims[0] : 0.0,
                               cb.kind == CoreKind::kCylinder ? cb.dims[0] : 0.0});

  const double epaTolerance = curved ? kEpaToleranceCurved : kEpaTolerancePolytope;
  CoreDistance r = ccdSignedDistance(a, b, epaTolerance);
  Vec3 n;
  if (r.ok && r.d > (curved ? gap : kTouching)) {
    n = (r.pb - r.pa).normalized();  // GJK, separated
  } else if (r.ok && r.d < -kTouching && !curved) {
    n = (r.pa - r.pb).normalized();  // EPA on polytopes: exact
  } else {
    // Touching, penetrating or close with a cylinder, or libccd failed: refine by
    // translation, starting from the best direction we have.
    Vec3 n0;
    double dEst;
    if (r.ok && std::abs(r.d) > kTouching) {
      n0 = (r.d > 0 ? r.pb - r.pa : r.pa - r.pb).normalized();
      dEst = r.d;
    } else {
      // Touching: the witness points coincide. Probe with B moved a little along the centre
      // line; the probe's witnesses (GJK if that separates, EPA if it pushes deeper) point
      // along the contact normal to O(probe / radius of curvature).
      const Vec3 u = fallbackDirection(a, b);
      CcdShape probe = b;
      probe.translate(kProbe * u);
      const CoreDistance p = ccdSignedDistance(a, probe, epaTolerance);
      if (p.ok && std::abs(p.d) > 0.01 * kProbe)
        n0 = (p.d > 0 ? p.pb - p.pa : p.pa - p.pb).normalized();
      else
        n0 = u;
      dEst = r.ok ? std::min(r.d, 0.0) : -(ca.boundingRadius + cb.boundingRadius);
    }
    Vec3 refinedNormal;
    CoreDistance refined;
    if (refineByTranslation(a, b, n0, dEst, gap, &refined, &refinedNormal)) {
      r = refined;
      n = refinedNormal;
    } else {  // no converged refinement: keep libccd's answer with the starting direction
      if (!r.ok) {
        r.d = 0.0;
        r.pa = r.pb = 0.5 * (a.position() + b.position());
      }
      n = n0;
    }
  }
  // Smooth curved contacts (a cylinder rim): polish the normal to machine precision.
  if (curved && r.ok) polishSmoothContact(ca, ws.pose[ia], cb, ws.pose[ib], &r, &n);
  out->normal = n;
  out->pointA = r.pa + ca.radius * n;
  out->pointB = r.pb - cb.radius * n;
  out->distance = r.d - ca.radius - cb.radius;
}

// --- Broad phase -------------------------------------------------------------------------------

namespace {

// An FCL collision object whose AABB we set ourselves (tight for rotated boxes, and inflated
// by the margin), instead of FCL's rotated bounding sphere.
class BroadPhaseObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void setAABB(const Vec3& lo, const Vec3& hi) {
    aabb.min_ = lo;
    aabb.max_ = hi;
  }
};

// CollisionObject's constructor recomputes the (shared) geometry's local AABB: serialize it so
// that Data objects can be made on several threads at once.
std::mutex& objectConstructionMutex() {
  static std::mutex m;
  return m;
}

struct PairCollector {
  std::vector<std::pair<int, int>>* pairs;
};

bool collectPair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* c = static_cast<PairCollector*>(data);
  int a = static_cast<int>(reinterpret_cast<intptr_t>(o1->getUserData()));
  int b = static_cast<int>(reinterpret_cast<intptr_t>(o2->getUserData()));
  if (a > b) std::swap(a, b);
  c->pairs->emplace_back(a, b);
  return false;  // never stop early
}

}  // namespace

}  // namespace detail

struct detail::BroadPhase {
  std::vector<std::unique_ptr<BroadPhaseObject>> objects;  // one per shape; null if inactive
  fcl::DynamicAABBTreeCollisionManagerd manager;
};

void detail::BroadPhaseDeleter::operator()(BroadPhase* p) const { delete p; }

namespace detail {

std::unique_ptr<BroadPhase, BroadPhaseDeleter> makeBroadPhase(const Model& model) {
  std::unique_ptr<BroadPhase, BroadPhaseDeleter> bp(new BroadPhase);
  bp->objects.resize(model.numShapes());
  std::vector<fcl::CollisionObjectd*> registered;
  {
    std::lock_guard<std::mutex> lock(objectConstructionMutex());
    for (int i = 0; i < model.numShapes(); ++i) {
      if (!model.isActive(i)) continue;
      bp->objects[i] = std::make_unique<BroadPhaseObject>(model.backend().geometry[i]);
      bp->objects[i]->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
      registered.push_back(bp->objects[i].get());
    }
  }
  bp->manager.registerObjects(registered);
  return bp;
}

void broadPhasePairs(const Model& model, Data::Workspace& ws, double margin,
                     std::vector<std::pair<int, int>>& pairs) {
  BroadPhase& bp = *ws.broad;
  const Model::Backend& be = model.backend();
  const double inflate = 0.5 * std::max(margin, 0.0);
  for (int i = 0; i < model.numShapes(); ++i) {
    BroadPhaseObject* o = bp.objects[i].get();
    if (!o) continue;
    const Pose& P = ws.pose[i];
    const Mat3 R = P.rotationMatrix();
    const Vec3 c = P * be.aabbCenter[i];
    const Vec3 h = R.cwiseAbs() * be.aabbHalf[i] + Vec3::Constant(inflate);
    o->setTransform(R, P.pos);
    o->setAABB(c - h, c + h);
  }
  bp.manager.update();
  pairs.clear();
  PairCollector collector{&pairs};
  bp.manager.collide(&collector, collectPair);
}

}  // namespace detail
}  // namespace lgp::collision
