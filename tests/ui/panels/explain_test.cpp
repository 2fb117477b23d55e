#include "lgp/ui/explain.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace lgp::ui {
namespace {

Violation violation(std::string term, std::string type, std::vector<std::string> names,
                    std::vector<int> bodies, int slice, double value) {
  Violation v;
  v.term = std::move(term);
  v.type = std::move(type);
  v.names = std::move(names);
  v.bodies = std::move(bodies);
  v.slice = slice;
  v.value = value;
  v.tolerance = 1e-3;
  v.label = v.term + " at slice " + std::to_string(slice);
  return v;
}

// A candidate whose level 3 failed on two terms (a collision, a grasp pose), levels 1 and 2
// feasible; and a level-1 re-run of its node that ended infeasible on a support area.
struct Fixture {
  planner::CandidateView candidate;
  NodeInspection inspection;
  Fixture() {
    search::Candidate& c = candidate.candidate;
    c.node = 5;
    c.levels.level1.status = search::LevelStatus::kFeasible;
    c.levels.level2.status = search::LevelStatus::kFeasible;
    c.levels.level3.status = search::LevelStatus::kInfeasible;
    c.levels.level3.reason = "collision at slice 39: board1 / arm2 at -0.0351 m (margin 0.0010 m)";
    auto record = std::make_shared<MotionRecord>();
    record->level = 3;
    record->worst = {violation("collision", "ineq", {"board1", "arm2"}, {1}, 39, 0.0351),
                     violation("pose", "eq", {"cyl2", "@manipulation"}, {2}, 12, 0.004)};
    c.motions[1] = record;
    inspection.node = 5;
    inspection.level1.result.feasible = false;
    inspection.level1.result.maxIneqViolation = 0.12;
    inspection.violations = {
        violation("support area", "ineq", {"cyl1", "table"}, {1, 0}, -1, 0.012)};
  }
};

TEST(Explain, RowsOfEveryInfeasibleLevelWithUnits) {
  const Fixture f;
  const Explanation e = explain(&f.candidate, &f.inspection);
  ASSERT_EQ(e.levels.size(), 2u);  // level 1 (the re-run) and level 3; level 2 is feasible
  EXPECT_EQ(e.levels[0].level, 1);
  EXPECT_NE(e.levels[0].reason.find("re-run of node 5"), std::string::npos) << e.levels[0].reason;
  EXPECT_EQ(e.levels[1].level, 3);
  EXPECT_EQ(e.levels[1].reason, f.candidate.candidate.levels.level3.reason);
  EXPECT_EQ(e.levels[1].first, 1);
  EXPECT_EQ(e.levels[1].count, 2);
  ASSERT_EQ(e.rows.size(), 3u);
  const ExplainRow& l1 = e.rows[0];
  EXPECT_EQ(l1.level, 1);
  EXPECT_EQ(l1.slice, -1);
  EXPECT_EQ(l1.names, "cyl1 / table");
  EXPECT_EQ(l1.bodies, (std::vector<int>{1, 0}));
  EXPECT_EQ(l1.valueText, "12 mm");
  EXPECT_EQ(l1.toleranceText, "1 mm");
  const ExplainRow& col = e.rows[1];
  EXPECT_EQ(col.level, 3);
  EXPECT_EQ(col.term, "collision");
  EXPECT_EQ(col.type, "ineq");
  EXPECT_EQ(col.slice, 39);
  EXPECT_EQ(col.names, "board1 / arm2");
  EXPECT_EQ(col.valueText, "35.1 mm");
  // A pose row mixes metres and radians: configuration units.
  EXPECT_EQ(e.rows[2].valueText, "0.004 m|rad");
  EXPECT_EQ(explainRows(&f.candidate, &f.inspection).size(), 3u);

  // Without the re-run level 1 is feasible for the candidate: only level 3 is explained.
  EXPECT_EQ(explain(&f.candidate, nullptr).levels.size(), 1u);
  // Nothing to explain for a feasible candidate.
  planner::CandidateView ok;
  ok.candidate.levels.level1.status = search::LevelStatus::kFeasible;
  EXPECT_TRUE(explain(&ok, nullptr).levels.empty());
  EXPECT_TRUE(explain(nullptr, nullptr).rows.empty());
  // A failed level without a record still says why, with no rows.
  planner::CandidateView failed;
  failed.candidate.levels.level2.status = search::LevelStatus::kFailed;
  failed.candidate.levels.level2.reason = "the solver produced non-finite values";
  const Explanation fe = explain(&failed, nullptr);
  ASSERT_EQ(fe.levels.size(), 1u);
  EXPECT_EQ(fe.levels[0].status, search::LevelStatus::kFailed);
  EXPECT_EQ(fe.levels[0].count, 0);
}

TEST(Explain, ViolationUnits) {
  using U = ViolationUnit;
  EXPECT_EQ(formatViolation(U::kLength, 0.0351), "35.1 mm");
  EXPECT_EQ(formatViolation(U::kLength, 2.5e-5), "25 um");
  EXPECT_EQ(formatViolation(U::kLength, 0.25), "25 cm");
  EXPECT_EQ(formatViolation(U::kLength, 1.5), "1.5 m");
  EXPECT_EQ(formatViolation(U::kLength, 0), "0 mm");
  EXPECT_EQ(formatViolation(U::kAngle, 0.00246), "2.46 mrad");
  EXPECT_EQ(formatViolation(U::kAngle, 0.5), "0.5 rad");
  EXPECT_EQ(formatViolation(U::kConfiguration, 0.0123), "0.0123 m|rad");
  // The unit a row's label states wins over the term's: a pose's rotation rows are angles, its
  // position rows lengths.
  Violation v;
  v.term = "pose";
  v.label = "pose: cyl2 at slice 12, 0.004 rad off";
  EXPECT_EQ(violationUnit(v), U::kAngle);
  v.label = "pose: cyl2 at slice 12, 4.0 mm off";
  EXPECT_EQ(violationUnit(v), U::kLength);
  v.label = "pose: cyl2 at slice 12, violated by 0.004 (tolerance 0.001)";
  EXPECT_EQ(violationUnit(v), U::kConfiguration);
  v.term = "collision";
  v.label = "collision: hand / cyl3 at slice 57, 2.6 mm inside the 10 mm margin";
  EXPECT_EQ(violationUnit(v), U::kLength);
  v.label = "";
  EXPECT_EQ(violationUnit(v), U::kLength);  // by the term
}

// A level-3 path of 50 frames (0.1 s apart), keyframes every 10 frames from frame 9.
std::shared_ptr<Clip> pathClip() {
  auto clip = std::make_shared<Clip>();
  clip->source = ClipSource::kPath;
  for (int f = 0; f < 50; ++f) clip->times.push_back(0.1 * f);
  clip->keyframes = {9, 19, 29, 39, 49};
  return clip;
}

TEST(Explain, SelectingARowHighlightsItsBodiesAndJumpsToItsSlice) {
  const Fixture f;
  const std::vector<ExplainRow> rows = explainRows(&f.candidate, &f.inspection);
  UiState ui;
  ui.pathClip = pathClip();
  ui.playback.playing = true;
  ui.playback.showPhysics = true;
  selectExplainRow(ui, rows, 1);  // the collision at slice 39
  EXPECT_EQ(ui.playback.violation, 1);
  EXPECT_EQ(ui.playback.highlightBodies, (std::vector<int>{1}));
  EXPECT_DOUBLE_EQ(ui.playback.time, ui.pathClip->times[39]);
  EXPECT_FALSE(ui.playback.playing);
  EXPECT_FALSE(ui.playback.showPhysics);
  EXPECT_EQ(ui.clip, ui.pathClip);  // what the timeline plays from this frame on
  EXPECT_EQ(ui.solverTabRequest, SolverTab::kPath);
  // Level 1 solved the end configuration: the end of the path.
  selectExplainRow(ui, rows, 0);
  EXPECT_EQ(ui.playback.highlightBodies, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(ui.playback.time, ui.pathClip->times.back());
  EXPECT_EQ(ui.solverTabRequest, SolverTab::kLevel1);
  // -1 clears.
  selectExplainRow(ui, rows, -1);
  EXPECT_EQ(ui.playback.violation, -1);
  EXPECT_TRUE(ui.playback.highlightBodies.empty());
  // Without a clip the time stays.
  UiState bare;
  bare.playback.time = 0.7;
  selectExplainRow(bare, rows, 1);
  EXPECT_DOUBLE_EQ(bare.playback.time, 0.7);
  EXPECT_EQ(bare.playback.highlightBodies, (std::vector<int>{1}));
}

TEST(Explain, RowTimesFollowTheClipsSliceMap) {
  // A clip that starts with a frame of the initial configuration: frame f + 1 shows slice f.
  Clip c;
  c.source = ClipSource::kPath;
  c.slice.push_back(-1);
  c.times.push_back(0);
  for (int f = 0; f < 50; ++f) {
    c.slice.push_back(f);
    c.times.push_back(0.1 * (f + 1));
  }
  c.keyframes = {10, 20, 30, 40, 50};
  ExplainRow row;
  row.level = 3;
  row.slice = 39;
  EXPECT_DOUBLE_EQ(explainRowTime(c, row), c.times[40]);
  EXPECT_EQ(frameOfSlice(c, 39), 40);
  EXPECT_EQ(sliceOfFrame(c, 40), 39);
  EXPECT_EQ(sliceOfFrame(c, 0), -1);  // the start frame shows no slice
  EXPECT_EQ(frameOfSlice(c, 50), -1);
  row.level = 2;
  row.slice = 3;
  EXPECT_DOUBLE_EQ(explainRowTime(c, row), c.times[40]);
}

TEST(Explain, RowTimesPerClipKind) {
  const std::shared_ptr<Clip> path = pathClip();
  ExplainRow keyframe;
  keyframe.level = 2;
  keyframe.slice = 3;  // the fourth keyframe: frame 39 of the path
  EXPECT_DOUBLE_EQ(explainRowTime(*path, keyframe), path->times[39]);
  Clip keys;
  keys.source = ClipSource::kKeyframes;
  keys.times = {0, 1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(explainRowTime(keys, keyframe), 3);
  ExplainRow slice;
  slice.level = 3;
  slice.slice = 12;
  EXPECT_LT(explainRowTime(keys, slice), 0);  // a level-3 slice is not in a keyframe clip
  slice.slice = 80;
  EXPECT_LT(explainRowTime(*path, slice), 0);  // beyond the path
  Clip physics = *path;
  physics.source = ClipSource::kPhysics;
  keyframe.slice = 0;
  EXPECT_LT(explainRowTime(physics, keyframe), 0);
  EXPECT_LT(explainRowTime(Clip{}, keyframe), 0);
}

}  // namespace
}  // namespace lgp::ui
