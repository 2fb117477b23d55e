// Clips (clip.hpp): sampling between frames, stepped holds, phases, quaternions kept unit, the
// clamp at both ends; clips made from hand-made level-2 and level-3 records and a trajectory;
// navigation by frame and keyframe; the robot, trails and closest pairs in the draw list.
#include "lgp/ui/clip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "lgp/scene/scene.hpp"
#include "lgp/ui/scene_draw.hpp"

namespace lgp::ui {
namespace {

constexpr double kPi = std::numbers::pi;

Quat yaw(double a) { return Quat(Eigen::AngleAxisd(a, Vec3::UnitZ())); }

// Three frames 1 s apart: one body moving along x and turning about z, a robot of one prismatic
// coordinate and one ball joint (coordinates 1..4) turning a quarter turn.
Clip threeFrames() {
  Clip c;
  c.source = ClipSource::kPath;
  c.times = {0.0, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    c.bodies.push_back({Pose(Vec3(i, 0, 0), yaw(i * kPi / 2))});
    VecX q(5);
    const Quat r = yaw(i * kPi / 2);
    q << 0.1 * i, r.w(), r.x(), r.y(), r.z();
    c.robot.push_back(q);
    c.hand.push_back(Pose(Vec3(0, i, 1), Quat::Identity()));
  }
  c.quaternionBlocks = {1};
  c.phases = {{"(pick a)", 0, 1, -1}, {"(place a)", 2, 2, 0}};
  c.keyframes = {1, 2};
  return c;
}

// The Joints tab's rates (issue 24): backward differences over the frame times, as level 3's
// rate limits read a path; none for a stepped clip.
TEST(Clip, CoordinateRatesAreTheBackwardDifferences) {
  Clip c = threeFrames();
  c.times = {0.0, 0.5, 1.5};
  c.robot[2][0] = 0.4;  // 0, 0.1, 0.4: rates 0.2 /s and 0.3 /s
  const CoordinateRates r = coordinateRates(c, 0);
  ASSERT_EQ(r.velocity.size(), 3u);
  EXPECT_DOUBLE_EQ(r.velocity[0], 0.0);
  EXPECT_NEAR(r.velocity[1], 0.2, 1e-12);
  EXPECT_NEAR(r.velocity[2], 0.3, 1e-12);
  EXPECT_NEAR(r.acceleration[1], 0.4, 1e-12);                  // (0.2 - 0) / 0.5
  EXPECT_NEAR(r.acceleration[2], 0.1, 1e-12);                  // (0.3 - 0.2) / 1
  EXPECT_TRUE(std::isnan(coordinateRates(c, 7).velocity[1]));  // no such coordinate
  c.stepped = true;
  EXPECT_TRUE(coordinateRates(c, 0).velocity.empty());
}

TEST(Clip, SampleInterpolatesBetweenFrames) {
  const Clip c = threeFrames();
  const ClipSample s = sampleClip(c, 0.25);
  EXPECT_EQ(s.frame, 0);
  EXPECT_DOUBLE_EQ(s.fraction, 0.25);
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_NEAR(s.bodies[0].pos.x(), 0.25, 1e-12);
  // slerp: a quarter of the way through a quarter turn.
  EXPECT_NEAR(s.bodies[0].rot.angularDistance(yaw(kPi / 8)), 0, 1e-9);
  EXPECT_NEAR(s.robot[0], 0.025, 1e-12);
  EXPECT_NEAR(s.hand.pos.y(), 0.25, 1e-12);
  EXPECT_EQ(s.phase, 0);
}

TEST(Clip, QuaternionCoordinatesStayUnit) {
  const Clip c = threeFrames();
  const ClipSample s = sampleClip(c, 1.5);  // half way through the second quarter turn
  const Vec4 q = s.robot.segment<4>(1);
  // A plain linear blend of the two quaternions has norm cos(pi / 8) = 0.924; renormalized,
  // it is the rotation half way: yaw 3 pi / 4.
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  const Quat r(q[0], q[1], q[2], q[3]);
  EXPECT_NEAR(r.angularDistance(yaw(3 * kPi / 4)), 0, 1e-9);
  // The opposite sign of the same rotation does not send the blend through zero.
  Clip flipped = c;
  flipped.robot[2].segment<4>(1) *= -1;
  const Vec4 f = sampleClip(flipped, 1.5).robot.segment<4>(1);
  EXPECT_NEAR(f.norm(), 1.0, 1e-12);
  EXPECT_NEAR(Quat(f[0], f[1], f[2], f[3]).angularDistance(yaw(3 * kPi / 4)), 0, 1e-9);
  // Without the block listed, the coordinates are blended as they are (norm below 1).
  Clip plain = c;
  plain.quaternionBlocks.clear();
  EXPECT_NEAR(sampleClip(plain, 1.5).robot.segment<4>(1).norm(), std::cos(kPi / 8), 1e-12);
}

TEST(Clip, SteppedClipsHoldEachFrame) {
  Clip c = threeFrames();
  c.stepped = true;
  const ClipSample s = sampleClip(c, 1.99);
  EXPECT_EQ(s.frame, 1);
  EXPECT_EQ(s.fraction, 0.0);
  EXPECT_EQ(s.bodies[0].pos, Vec3(1, 0, 0));
  EXPECT_EQ(s.robot, c.robot[1]);
  EXPECT_EQ(sampleClip(c, 2.0).frame, 2);
}

TEST(Clip, PhasesAndTheClampAtBothEnds) {
  const Clip c = threeFrames();
  EXPECT_EQ(sampleClip(c, 1.5).phase, 0);  // frame 1 belongs to the pick
  EXPECT_EQ(sampleClip(c, 2.0).phase, 1);
  const ClipSample before = sampleClip(c, -3.0);
  EXPECT_EQ(before.frame, 0);
  EXPECT_EQ(before.bodies[0].pos, Vec3(0, 0, 0));
  const ClipSample after = sampleClip(c, 99.0);
  EXPECT_EQ(after.frame, 2);
  EXPECT_EQ(after.fraction, 0.0);
  EXPECT_EQ(after.bodies[0].pos, Vec3(2, 0, 0));
  EXPECT_EQ(sampleClip(c, std::nan("")).frame, 0);
  Clip gap = c;
  gap.phases = {{"(pick a)", 1, 1, -1}};
  EXPECT_EQ(sampleClip(gap, 0.5).phase, -1);
  // An empty clip samples to nothing.
  const ClipSample none = sampleClip(Clip(), 1.0);
  EXPECT_TRUE(none.bodies.empty());
  EXPECT_EQ(none.robot.size(), 0);
}

TEST(Clip, NavigationByFrameAndKeyframe) {
  const Clip c = threeFrames();
  EXPECT_DOUBLE_EQ(stepFrame(c, 0.0, 1), 1.0);
  EXPECT_DOUBLE_EQ(stepFrame(c, 0.4, 1), 1.0);
  EXPECT_DOUBLE_EQ(stepFrame(c, 1.4, -1), 1.0);  // between frames: back to the one before
  EXPECT_DOUBLE_EQ(stepFrame(c, 1.0, -1), 0.0);
  EXPECT_DOUBLE_EQ(stepFrame(c, 2.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(stepFrame(c, 0.0, -1), 0.0);
  EXPECT_DOUBLE_EQ(jumpKeyframe(c, 0.0, 1), 1.0);
  EXPECT_DOUBLE_EQ(jumpKeyframe(c, 1.0, 1), 2.0);
  EXPECT_DOUBLE_EQ(jumpKeyframe(c, 2.0, 1), 2.0);  // none after: stays
  EXPECT_DOUBLE_EQ(jumpKeyframe(c, 1.5, -1), 1.0);
  EXPECT_DOUBLE_EQ(jumpKeyframe(c, 0.5, -1), 0.5);  // none before
  EXPECT_EQ(stepFrame(Clip(), 1.0, 1), 0.0);
}

// tower6's model (two tables, six objects, the paper's robot: trans3 + three ball joints).
std::shared_ptr<const planner::SceneModel> tower6() {
  return planner::sceneModel(
      scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml"));
}

// A path of 4 slices, dt 0.1 s: the carriage moves along x, the first object rises with the
// hand from slice 1 on. Phases: reach (slices 0-1), carry (2-3).
Trajectory fourSlices(const planner::SceneModel& m) {
  Trajectory t;
  t.dt = 0.1;
  for (int i = 0; i < 4; ++i) {
    TrajectorySlice s;
    s.time = 0.1 * (i + 1);
    s.robot = m.robot.home;
    s.robot[0] += 0.05 * (i + 1);
    s.bodies = m.initialPoses;
    if (i >= 2) s.bodies[m.numTables].pos.z() += 0.1 * (i - 1);
    s.manipulationFrame = Pose(Vec3(0.1 * i, 0, 1), Quat::Identity());
    t.slices.push_back(std::move(s));
  }
  t.phases = {{"(pick cyl1 table)", 0, 1, -1}, {"(place cyl1 table build_table)", 2, 3, 2}};
  return t;
}

TEST(PathClip, FromALevel3RecordWithTheStartFrame) {
  const auto m = tower6();
  ASSERT_EQ(m->robot.coordinates(), 15);
  planner::CandidateView v;
  v.candidate.stateHash = 42;
  auto rec = std::make_shared<MotionRecord>();
  rec->level = 3;
  rec->feasible = true;
  rec->trajectory = fourSlices(*m);
  rec->keyframes = {1, 3};
  rec->closest.resize(4);
  v.candidate.motions[1] = rec;
  const Clip c = pathClip(v, 2, m.get());
  EXPECT_EQ(c.source, ClipSource::kPath);
  EXPECT_FALSE(c.stepped);
  EXPECT_EQ(c.candidate, 2);
  EXPECT_EQ(c.record, rec);
  ASSERT_EQ(c.numFrames(), 5);  // the start, then the four slices
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(c.times[i], 0.1 * i, 1e-12);
  EXPECT_EQ(c.robot[0], m->robot.home);
  EXPECT_EQ(c.bodies[0][2].pos, m->initialPoses[2].pos);
  EXPECT_EQ(c.slice, (std::vector<int>{-1, 0, 1, 2, 3}));
  EXPECT_EQ(c.keyframes, (std::vector<int>{2, 4}));
  ASSERT_EQ(c.phases.size(), 2u);
  EXPECT_EQ(c.phases[0].first, 0);  // the reach starts with the clip
  EXPECT_EQ(c.phases[0].last, 2);
  EXPECT_EQ(c.phases[1].first, 3);
  EXPECT_EQ(c.phases[1].last, 4);
  EXPECT_EQ(c.phases[1].held, 2);
  EXPECT_EQ(c.phases[1].label, "(place cyl1 table build_table)");
  EXPECT_EQ(c.quaternionBlocks, (std::vector<int>{3, 7, 11}));
  EXPECT_EQ(c.movedBodies, (std::vector<int>{2}));
  EXPECT_EQ(c.hand.size(), 5u);
  // Half way between the start and the first slice: the carriage half way.
  EXPECT_NEAR(sampleClip(c, 0.05).robot[0], m->robot.home[0] + 0.025, 1e-12);
  EXPECT_EQ(endRobot(v), rec->trajectory.slices[3].robot);
  // Without the model: no start frame, the first slice is frame 0.
  const Clip bare = pathClip(v, 2);
  EXPECT_EQ(bare.numFrames(), 4);
  EXPECT_DOUBLE_EQ(bare.times.front(), 0.1);
  EXPECT_EQ(bare.keyframes, (std::vector<int>{1, 3}));
  EXPECT_TRUE(bare.quaternionBlocks.empty());
}

TEST(PathClip, Level2KeyframesAreHeldAndLevel3Wins) {
  const auto m = tower6();
  planner::CandidateView v;
  auto keys = std::make_shared<MotionRecord>();
  keys->level = 2;
  Trajectory t = fourSlices(*m);
  t.slices.resize(2);  // one slice per keyframe: the pick and the place
  t.phases = {{"(pick cyl1 table)", 0, 0, -1}, {"(place cyl1 table build_table)", 1, 1, 2}};
  keys->trajectory = t;
  keys->keyframes = {0, 1};
  v.candidate.motions[0] = keys;
  const Clip c = pathClip(v, 0, m.get());
  EXPECT_EQ(c.source, ClipSource::kKeyframes);
  EXPECT_TRUE(c.stepped);
  // Start, pick, place, and the place again at the end so that it is held as long.
  const double h = kKeyframeHoldSeconds;
  EXPECT_EQ(c.times, (std::vector<double>{0, h, 2 * h, 3 * h}));
  EXPECT_EQ(c.slice, (std::vector<int>{-1, 0, 1, 1}));
  EXPECT_EQ(c.keyframes, (std::vector<int>{1, 2}));
  EXPECT_EQ(c.phases.back().last, 3);
  EXPECT_EQ(sampleClip(c, 1.4 * h).robot, t.slices[0].robot);  // the pick, held
  EXPECT_EQ(sampleClip(c, 2.5 * h).frame, 2);
  EXPECT_EQ(endRobot(v), t.slices[1].robot);

  // A level-3 record takes over; a feasible trajectory alone makes a path clip too.
  auto path = std::make_shared<MotionRecord>();
  path->level = 3;
  path->trajectory = fourSlices(*m);
  v.candidate.motions[1] = path;
  EXPECT_EQ(pathClip(v, 0, m.get()).source, ClipSource::kPath);
  planner::CandidateView only;
  only.candidate.trajectory = std::make_shared<Trajectory>(fourSlices(*m));
  const Clip fromTrajectory = pathClip(only, 0, m.get());
  EXPECT_EQ(fromTrajectory.source, ClipSource::kPath);
  EXPECT_EQ(fromTrajectory.record, nullptr);
  EXPECT_EQ(fromTrajectory.keyframes, (std::vector<int>{2, 4}));  // the phases' last slices
  EXPECT_EQ(endRobot(only), only.candidate.trajectory->slices[3].robot);
  // Nothing to play: an empty clip, the robot at home.
  const Clip none = pathClip(planner::CandidateView(), 0, m.get());
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.source, ClipSource::kNone);
  EXPECT_EQ(endRobot(planner::CandidateView()).size(), 0);
  EXPECT_STREQ(clipSourceName(ClipSource::kKeyframes), "keyframes (level 2)");
}

TEST(SceneDrawRobot, TheRobotAtASliceOfTheClip) {
  const auto m = tower6();
  planner::CandidateView v;
  auto rec = std::make_shared<MotionRecord>();
  rec->trajectory = fourSlices(*m);
  v.candidate.motions[1] = rec;
  const Clip c = pathClip(v, 0, m.get());
  const ClipSample s = sampleClip(c, c.times[3]);  // slice 2
  const std::vector<Pose> shapes = planner::robotShapePoses(*m, s.robot);
  ASSERT_EQ(shapes.size(), m->robot.shapes.size());
  SceneDrawOptions o;
  o.robot = &shapes;
  const render::DrawList l = sceneDrawList(*m, s.bodies, o, {});
  ASSERT_EQ(l.items.size(), m->bodies.size() + m->robot.shapes.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const render::DrawItem& it = l.items[m->bodies.size() + k];
    EXPECT_EQ(it.id, robotItemId(*m, static_cast<int>(k)));
    EXPECT_EQ(robotShapeOfItem(*m, it.id), static_cast<int>(k));
    EXPECT_TRUE(it.position.isApprox(shapes[k].pos.cast<float>(), 1e-6f));
    EXPECT_EQ(it.colour, robotColour(m->robot.shapes[k].link));
  }
  // The carriage (the first shape, a box) sits where slice 2 puts it: home + 0.15 m along x.
  const std::vector<Pose> home = planner::robotShapePoses(*m);
  EXPECT_NEAR(shapes[0].pos.x() - home[0].pos.x(), 0.15, 1e-12);
  EXPECT_EQ(l.items[m->bodies.size()].primitive, render::Primitive::kBox);
  EXPECT_EQ(l.items[m->bodies.size() + 1].primitive, render::Primitive::kCapsule);
  // The lifted object is drawn where the sample says.
  EXPECT_NEAR(l.items[2].position.z(), m->initialPoses[2].pos.z() + 0.1, 1e-6);
  // Body ids are no robot's; no robot without poses of the right size.
  EXPECT_EQ(robotShapeOfItem(*m, 0), -1);
  const std::vector<Pose> wrong(2);
  o.robot = &wrong;
  EXPECT_EQ(sceneDrawList(*m, s.bodies, o, {}).items.size(), m->bodies.size());
  // The robot's grey stays apart from every body kind.
  for (const char* kind : {"table", "block", "cylinder", "board", "cup", "other"})
    for (int link : {0, 1})
      EXPECT_GT((kindColour(kind) - robotColour(link)).head<3>().norm(), 0.1f) << kind;
}

// A path of a thousand points on a half circle keeps a few dozen, the ends among them, and every
// point of it lies within the tolerance of the simplified polyline.
TEST(SceneDrawPlayback, TrailsAreSimplifiedWithinTheirTolerance) {
  std::vector<Vec3> path;
  for (int i = 0; i < 1000; ++i) {
    const double a = M_PI * i / 999.0;
    path.push_back(Vec3(0.3 * std::cos(a), 0.3 * std::sin(a), 0.1 + 0.0001 * i));
  }
  const std::vector<int> kept = simplifyPolyline(path, 0.0015);
  ASSERT_GE(kept.size(), 3u);
  EXPECT_LT(kept.size(), 60u);
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), 999);
  for (size_t k = 0; k + 1 < kept.size(); ++k)
    for (int i = kept[k]; i <= kept[k + 1]; ++i) {
      const Vec3 a = path[kept[k]], d = path[kept[k + 1]] - a;
      const double t = std::clamp((path[i] - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      EXPECT_LE((path[i] - a - t * d).norm(), 0.0015 + 1e-12) << i;
    }
  EXPECT_TRUE(simplifyPolyline({}, 0.001).empty());
  EXPECT_EQ(simplifyPolyline({Vec3::Zero()}, 0.001), std::vector<int>{0});
}

TEST(SceneDrawPlayback, TrailsAndClosestPairs) {
  const auto m = tower6();
  planner::CandidateView v;
  v.candidate.trajectory = std::make_shared<Trajectory>(fourSlices(*m));
  const Clip c = pathClip(v, 0, m.get());
  render::DrawList l;
  addTrails(l, *m, c, sampleClip(c, 0.25));
  // The hand and the one moved body: each a faint whole path and a bright travelled part,
  // simplified (simplifyPolyline): these moves are straight, so their ends remain, and the
  // travelled part ends where the sample is.
  ASSERT_EQ(l.lines.size(), 4u);
  EXPECT_EQ(l.lines[0].points.size(), 2u);
  EXPECT_LT(l.lines[0].colour.w(), 1.f);
  EXPECT_EQ(l.lines[1].points.size(), 2u);  // frame 0 and the point at t = 0.25
  EXPECT_EQ(l.lines[1].colour.w(), 1.f);
  EXPECT_EQ(l.lines[2].points.size(), 2u);  // the body
  EXPECT_EQ(l.lines[3].points.size(), 2u);  // frame 0 and where it is at t = 0.25 (at rest)
  EXPECT_TRUE(l.lines[1].points.back().isApprox(sampleClip(c, 0.25).hand.pos.cast<float>()));

  EXPECT_EQ(contactColour(-0.002, 0.01), contactColour(0.005, 0.01));  // red
  EXPECT_NE(contactColour(0.015, 0.01), contactColour(0.005, 0.01));   // orange
  EXPECT_NE(contactColour(0.025, 0.01), contactColour(0.015, 0.01));   // green
  EXPECT_GT(contactColour(0.005, 0.01).x(), 0.9f);
  EXPECT_GT(contactColour(0.025, 0.01).y(), contactColour(0.025, 0.01).x());
  ClosestPair p;
  p.pointA = Vec3(0, 0, 1);
  p.pointB = Vec3(0, 0, 1.02);
  p.distance = 0.02;
  p.margin = 0.01;
  render::DrawList markers;
  addContactMarkers(markers, {p});
  ASSERT_EQ(markers.lines.size(), 1u);
  EXPECT_TRUE(markers.lines[0].onTop);
  EXPECT_FALSE(markers.lines[0].strip);
  EXPECT_EQ(markers.lines[0].points.size(), 2u + 2 * 6);  // the segment and two crosses
  EXPECT_EQ(markers.lines[0].colour, contactColour(0.02, 0.01));
}

}  // namespace
}  // namespace lgp::ui
