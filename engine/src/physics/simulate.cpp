// The physics verifier on Bullet 3.24, double precision (libBullet*-float64: the poses and
// contacts of a tower are computed in doubles, so a millimetre in the end configuration is not
// lost to float rounding at a table 1.3 m from the origin). The only file that includes Bullet.
#include "lgp/physics/simulate.hpp"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "lgp/core/timer.hpp"
#include "lgp/physics/equilibrium.hpp"

static_assert(sizeof(btScalar) == sizeof(double),
              "simulate.cpp must be compiled with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace lgp::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Bullet can add contact points in one step by perturbing a pair's orientation ("multi-point"
// iterations) where GJK gives one point per step. For the floor (a plane) it does, 3 iterations
// while a manifold has fewer than 3 points: a fallen piece comes to rest on a face. Between
// convex shapes it does not: for a small board turned over part of a cylinder's top (2 mm from
// another cylinder) the perturbed query reported a 14 mm penetration where the two only
// touched, and the cylinder was kicked out at 2.7 m/s in the first step (test
// BoardOverPartOfASecondPillarDoesNotKickIt; one of ten 100-object plans fell from it).
// Without it the calibration holds (the 12-level column 0.63 mm at most, the critical offset
// 49.75 mm), and 250 cylinders verify in 3.0 s instead of 5.6 s.
constexpr int kPlaneMultipointIterations = 3;
constexpr int kPlaneMultipointThreshold = 3;

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform bt(const Pose& p) {
  const Quat q = p.rot.normalized();
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(p.pos));
}

Pose pose(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  const btVector3& o = t.getOrigin();
  return Pose(Vec3(o.x(), o.y(), o.z()), Quat(q.w(), q.x(), q.y(), q.z()));
}

// Bullet's convex shapes keep a collision margin: a rounded shell of that radius. btBoxShape
// puts it inside the extents it is given (the outer surface is the real box, its edges rounded
// by the margin); a convex hull adds it outside its points. So a hull's points are first moved
// inward by the margin (btConvexHullComputer's shrink moves every face inward), and every shape
// ends with its true outer surface.
std::unique_ptr<btCollisionShape> hullShape(const std::vector<Vec3>& points, double margin) {
  btConvexHullComputer hull;
  const double shrunk = hull.compute(points.front().data(), static_cast<int>(sizeof(Vec3)),
                                     static_cast<int>(points.size()), margin, 0.5 * margin);
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
  shape->recalcLocalAabb();
  // A hull too thin to shrink by the whole margin was shrunk less: the margin follows.
  shape->setMargin(shrunk > 0 ? shrunk : margin);
  return shape;
}

// A cylinder is simulated as a prism of kCylinderSides sides whose faces touch the cylinder
// (its edges stick out by r (1 / cos(pi / 32) - 1) = 0.24 mm at r = 0.05). Measured against
// btCylinderShapeZ (same margin and solver): the critical offset of a board on one cylinder
// was 49.8 mm with a 64-sided prism and 48.63 mm with btCylinderShapeZ (static prediction 50
// mm), and the 12-level column drifted alike (0.9 vs 1.1 mm at most). 32 sides against 64:
// the critical offset 49.79 against 49.65 mm, the 12-level column 0.65 against 0.70 mm, and
// 250 cylinders on a table verify in 5.6 s against 8.5 s (GJK's support search is linear in
// the hull's points, and collisions were 80 % of that run).
constexpr int kCylinderSides = 32;

std::unique_ptr<btCollisionShape> cylinderShape(double radius, double height, double margin) {
  std::vector<Vec3> points;
  const double r = radius / std::cos(kPi / kCylinderSides);
  for (int i = 0; i < kCylinderSides; ++i) {
    const double a = 2 * kPi * (i + 0.5) / kCylinderSides;
    points.emplace_back(r * std::cos(a), r * std::sin(a), -0.5 * height);
    points.emplace_back(r * std::cos(a), r * std::sin(a), 0.5 * height);
  }
  return hullShape(points, margin);
}

std::unique_ptr<btCollisionShape> makeShape(const geom::Shape& s, double margin) {
  switch (s.type) {
    case geom::ShapeType::kBox: {
      auto box = std::make_unique<btBoxShape>(bt(0.5 * s.size));
      box->setMargin(margin);  // keeps the outer extents (btBoxShape::setMargin)
      return box;
    }
    case geom::ShapeType::kCylinder:
      return cylinderShape(s.size.x(), s.size.y(), margin);
    case geom::ShapeType::kSphere:
      return std::make_unique<btSphereShape>(s.size.x());  // the margin is the radius
    case geom::ShapeType::kCapsule:
      return std::make_unique<btCapsuleShapeZ>(s.size.x(), s.size.y());
    case geom::ShapeType::kMesh:
      return hullShape(s.mesh->vertices, margin);
  }
  return nullptr;
}

// The angle between the z axes of two orientations, degrees.
double tiltDegrees(const Quat& a, const Quat& b) {
  const Vec3 za = a * Vec3::UnitZ();
  const Vec3 zb = b * Vec3::UnitZ();
  return std::atan2(za.cross(zb).norm(), za.dot(zb)) * 180.0 / kPi;
}

// *m = max(*m, v), where a NaN (an exploded body) once seen stays.
void keepMax(double v, double* m) {
  if (std::isnan(*m)) return;
  if (!(v <= *m)) *m = v;
}

// Sequential impulses stop early when an iteration's squared velocity corrections sum to less
// than this ((m/s)^2). A resting single piece converges in a few iterations and a tall stack
// never does, so the towers keep every iteration and the pieces lying about stop early: on the
// ten 100-object plans the excursions were the same to 0.1 mm and the wall time -25 %.
constexpr double kResidualThreshold = 1e-8;

// A chain of resting contacts is as stiff as the solver makes each contact: with a fixed
// number of iterations per step, a deeper stack sags more per step, and a tall column on
// offset pieces starts to rock. So the step is divided by ceil(levels / kLevelsPerStep), at
// most kMaxStepDivision times. Measured on the 59-level column of boards 4 cm off their
// cylinders' axes (test OffsetColumnOf59LevelsStands; statics: it stands): at 1/480 s it fell
// (1 m at the top), with or without the convex multi-point contacts (below); with them, at
// 1/960 s the top swayed 24 mm, at 1/1440 s 9.5 mm; 100-object blocks-cup plans (margin 25.5
// mm) rocked their cups 24-50 mm at 1/480 s, 1.2-5.8 mm at 1/960 s.
constexpr int kLevelsPerStep = 20;
constexpr int kMaxStepDivision = 4;

// One Bullet world. Members are declared in construction order: the collision configuration
// must have its multipoint settings before the dispatcher reads its algorithms.
struct World {
  explicit World(const Options& o) : dispatcher(&configure(config)) {
    world = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, &solver, &config);
    world->setGravity(btVector3(0, 0, -o.gravity));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = o.solverIterations;
    info.m_restitution = o.restitution;
    // Two friction directions per contact, kept from step to step: with one, a board resting
    // on one cylinder crept sideways at 0.08 mm/s (0.25 mm in 3 s); with two it stays within
    // 0.01 mm, and the 12-level column's largest excursion fell from 9.2 to 3.4 mm (240 Hz).
    info.m_solverMode |=
        SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    // Level-1 end configurations put a body's bottom exactly on its supporter's top and may
    // overlap by a fraction of a millimetre. Penetrations shallower than Bullet's
    // m_splitImpulsePenetrationThreshold (-0.04 m, kept) are resolved by Baumgarte velocity
    // (erp 0.2), deeper ones by the split (position-only) impulse. Measured on the 12-level
    // column at 240 Hz: sending every penetration through the split impulse (threshold 0) left
    // the column 9.1 mm off at the end, Baumgarte 0.5 mm; a board placed 0.5 mm into its
    // cylinder is pushed out by 0.5 mm and stays (test OverlapIsPushedApartWithoutKick).
    info.m_splitImpulse = 1;
    info.m_leastSquaresResidualThreshold = kResidualThreshold;
  }
  ~World() {
    for (auto& b : bodies) world->removeRigidBody(b.get());
  }
  static btDefaultCollisionConfiguration& configure(btDefaultCollisionConfiguration& c) {
    c.setPlaneConvexMultipointIterations(kPlaneMultipointIterations, kPlaneMultipointThreshold);
    return c;
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // the input bodies, then the floor
};

// Principal moments of inertia about the centre, kg m^2. Bullet's are exact for boxes; for a
// convex hull it takes the bounding box's, so the cylinder's prism gets the cylinder's own
// (the box's would be 5 % too large about x and y, 33 % about z). The cup's hull keeps
// Bullet's bounding-box moments.
btVector3 inertia(const geom::Shape& s, const btCollisionShape& shape, double mass) {
  btVector3 i(0, 0, 0);
  if (mass <= 0) return i;
  if (s.type == geom::ShapeType::kCylinder) {
    const double r = s.size.x(), h = s.size.y();
    const double side = mass * (3 * r * r + h * h) / 12;
    return btVector3(side, side, 0.5 * mass * r * r);
  }
  shape.calculateLocalInertia(mass, i);
  return i;
}

btRigidBody* addBody(World& w, std::unique_ptr<btCollisionShape> shape, double mass,
                     const btVector3& inertia, const btTransform& start, const Options& o) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = start;
  // Bullet multiplies the two bodies' coefficients of a contact: each body gets the square
  // root, so every contact has exactly Options::friction and Options::restitution.
  info.m_friction = std::sqrt(o.friction);
  info.m_restitution = std::sqrt(o.restitution);
  info.m_rollingFriction = 0;  // upright towers rest on flat faces: nothing rolls until it fell
  auto body = std::make_unique<btRigidBody>(info);
  // Bullet puts a body to sleep after 2 s below 0.8 m/s and 1 rad/s. Nothing sleeps here, so
  // the verdict is the dynamics' and not the sleep heuristic's: a stack that creeps is seen
  // creeping. (On the calibration it made no difference: the critical offset measured 49.8
  // mm with sleeping, 49.8 mm without.)
  if (mass > 0) body->setActivationState(DISABLE_DEACTIVATION);
  btRigidBody* raw = body.get();
  w.world->addRigidBody(raw);
  w.shapes.push_back(std::move(shape));
  w.bodies.push_back(std::move(body));
  return raw;
}

std::string mm(double metres) {
  char b[48];
  if (metres < 1.0)
    std::snprintf(b, sizeof b, "%.1f mm", metres * 1e3);
  else
    std::snprintf(b, sizeof b, "%.2f m", metres);
  return b;
}

void finish(const std::vector<Body>& bodies, const Options& o, Report* r) {
  int moved = 0, free = 0;
  double worst = -1;
  for (size_t i = 0; i < r->bodies.size(); ++i) {
    BodyResult& b = r->bodies[i];
    if (b.isStatic) continue;
    ++free;
    b.moved = !(b.displacement <= o.maxDisplacement) || !(b.tiltDegrees <= o.maxTiltDegrees);
    moved += b.moved;
    const double score =
        std::max(b.displacement / o.maxDisplacement, b.tiltDegrees / o.maxTiltDegrees);
    if (!(score <= worst)) {  // NaN (an exploded body) is the worst of all
      worst = std::isnan(score) ? INFINITY : score;
      r->worstBody = static_cast<int>(i);
    }
  }
  r->verdict = moved == 0 ? Verdict::kStands : Verdict::kFalls;
  char b[256];
  if (r->worstBody < 0) {
    std::snprintf(b, sizeof b, "stands: no free body");
  } else {
    const BodyResult& w = r->bodies[static_cast<size_t>(r->worstBody)];
    std::snprintf(b, sizeof b, "%s: %d of %d free bodies moved; %s '%s' moved %s, tilted %.1f deg",
                  verdictName(r->verdict), moved, free, moved ? "worst" : "most",
                  bodies[static_cast<size_t>(r->worstBody)].name.c_str(),
                  mm(w.displacement).c_str(), w.tiltDegrees);
  }
  r->message = b;
}

}  // namespace

Report simulate(const std::vector<Body>& bodies, const Options& options) {
  Stopwatch clock;
  Report r;
  std::string why;
  if (!options.IsValid(&why)) {
    r.message = "invalid options: " + why;
    return r;
  }
  why = firstInvalidBody(bodies);
  if (!why.empty()) {
    r.message = "invalid body: " + why;
    return r;
  }

  r.stackLevels = stackLevels(bodies);
  const int division =
      std::clamp((r.stackLevels + kLevelsPerStep - 1) / kLevelsPerStep, 1, kMaxStepDivision);
  const double dt = options.timeStep / division;
  r.timeStep = dt;

  World w(options);
  std::vector<btRigidBody*> rigid;
  rigid.reserve(bodies.size());
  for (const Body& b : bodies) {
    std::unique_ptr<btCollisionShape> shape = makeShape(b.shape, options.margin);
    const btVector3 moments = inertia(b.shape, *shape, b.mass);
    rigid.push_back(addBody(w, std::move(shape), b.mass, moments, bt(b.pose), options));
  }
  if (options.floor) {
    auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    plane->setMargin(options.margin);
    addBody(w, std::move(plane), 0.0, btVector3(0, 0, 0), btTransform::getIdentity(), options);
  }

  const size_t n = bodies.size();
  std::vector<Pose> start(n);
  r.bodies.resize(n);
  for (size_t i = 0; i < n; ++i) {
    start[i] = pose(rigid[i]->getWorldTransform());
    r.bodies[i].name = bodies[i].name;
    r.bodies[i].isStatic = bodies[i].isStatic();
  }
  const int steps = std::max(1, static_cast<int>(std::lround(options.seconds / dt)));
  const int stride = options.recordHz > 0
                         ? std::max(1, static_cast<int>(std::lround(1.0 / (options.recordHz * dt))))
                         : steps;
  std::vector<Pose> now(n);
  auto record = [&](int step) {
    r.times.push_back(step * dt);
    r.trajectory.push_back(now);
  };
  now = start;
  record(0);
  for (int step = 1; step <= steps; ++step) {
    // maxSubSteps = 0: exactly one step of timeStep (no interpolation, no accumulated time).
    w.world->stepSimulation(dt, 0);
    for (size_t i = 0; i < n; ++i) {
      now[i] = pose(rigid[i]->getWorldTransform());
      BodyResult& b = r.bodies[i];
      b.displacement = (now[i].pos - start[i].pos).norm();
      b.tiltDegrees = tiltDegrees(start[i].rot, now[i].rot);
      keepMax(b.displacement, &b.maxDisplacement);
      keepMax(b.tiltDegrees, &b.maxTiltDegrees);
    }
    if (step % stride == 0 || step == steps) record(step);
  }
  r.steps = steps;
  r.simulatedSeconds = steps * dt;
  finish(bodies, options, &r);
  r.seconds = clock.seconds();
  return r;
}

}  // namespace lgp::physics
