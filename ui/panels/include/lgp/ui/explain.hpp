#pragma once
// "Why infeasible": the worst constraint terms of every level that failed for the selected
// candidate, in one list. Level 1 comes from the inspected node's re-run
// (NodeInspection::violations, levels::level1Violations), levels 2 and 3 from the candidate's
// motion records (MotionRecord::worst). Pure functions of plain values, so panels_test checks
// the rows and what selecting one does without an ImGui context.

#include <string>
#include <vector>

#include "lgp/core/motion_record.hpp"
#include "lgp/planner/snapshot.hpp"
#include "lgp/ui/ui_state.hpp"

namespace lgp::ui {

/// One violated term, as the inspector lists it.
struct ExplainRow {
  int level = 1;            // 1, 2 or 3
  std::string type;         // "eq" or "ineq"
  std::string term;         // the feature: "collision", "support area", ...
  std::string names;        // what it concerns: "arm2 / board1" (bodies and links)
  std::vector<int> bodies;  // model body indices, highlighted in the viewport when selected
  std::vector<std::string> nameList;  // the names one by one: robot links among them are
                                      // highlighted too ("cyl22 / hand": the hand)
  int slice = -1;                     // level 2: the keyframe, level 3: the path slice; -1: level 1
  double value = 0;                   // how far it is violated, unscaled (metres, radians)
  double tolerance = 0;               // the level's tolerance, the same unit
  std::string valueText;              // value with its unit, 3 significant digits ("35.1 mm")
  std::string toleranceText;
  std::string label;  // the term's one-line label
};

/// One level that is not feasible, with its reason (the LevelResult's, or the re-run's summary)
/// and its rows: rows[first, first + count) of the Explanation.
struct ExplainLevel {
  int level = 1;
  search::LevelStatus status = search::LevelStatus::kInfeasible;
  std::string reason;
  int first = 0, count = 0;
};

struct Explanation {
  std::vector<ExplainLevel> levels;  // level order; only levels that are infeasible or failed
  std::vector<ExplainRow> rows;      // grouped by level, worst first within a level
};

/// What is infeasible about `candidate` (may be null) and the level-1 re-run `inspection`
/// (may be null; used when it solved without error and ended infeasible). Level 1: the re-run's
/// violations when it is infeasible, else the candidate's level-1 reason alone (no terms: the
/// re-run lists them). Levels 2 and 3: each infeasible or failed level with the record's worst
/// terms (motions[0] / motions[1]). At most `maxRows` rows per level.
Explanation explain(const planner::CandidateView* candidate, const NodeInspection* inspection,
                    int maxRows = 20);

/// The rows of explain() alone.
std::vector<ExplainRow> explainRows(const planner::CandidateView* candidate,
                                    const NodeInspection* inspection);

/// The unit a violation is measured in (its value and tolerance).
enum class ViolationUnit {
  kLength,         // metres: collisions, positions, support areas, heights, reach
  kAngle,          // radians: the rotation rows of a pose
  kConfiguration,  // metres or radians (a row over several coordinates, a quaternion norm)
};
/// The unit of `v`: where its label states one ("mm off", "mm inside", "rad off": the rows of a
/// pose say which of their rows they are), that one, else by the term: collision, position,
/// support, penetration, stability, reach, height are lengths, the rest configuration units.
ViolationUnit violationUnit(const Violation& v);
/// A value with its unit, 3 significant digits: lengths in um, mm, cm or m ("35.1 mm"), angles
/// in mrad or rad, configuration units as "0.0123 m|rad".
std::string formatViolation(ViolationUnit unit, double value);

/// Selecting row `index` of `rows`: sets playback.violation and playback.highlightBodies and
/// jumps the timeline to the row's moment in the selected candidate's clip (ui.pathClip):
/// level 3 rows to the slice's frame of a path clip, level 2 rows to the keyframe's time (its
/// frame in a keyframe clip, Clip::keyframes[slice] in a path clip), level 1 rows to the end
/// (the end configuration level 1 solved). Leaves the physics replay (showPhysics = false,
/// ui.clip = ui.pathClip) and pauses. index -1 clears the selection and the highlight.
void selectExplainRow(UiState& ui, const std::vector<ExplainRow>& rows, int index);

/// The time in `clip` of a row's moment (see selectExplainRow), or a negative value when the
/// clip does not show that moment (no clip, another level's record, a slice beyond its frames).
double explainRowTime(const Clip& clip, const ExplainRow& row);

}  // namespace lgp::ui
