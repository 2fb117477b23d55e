#include "lgp/ui/explain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lgp/optim/report.hpp"

namespace lgp::ui {
namespace {

// Terms whose rows are distances (metres after the precision or scale is divided out); the
// others mix metres and radians (poses, quaternions, configuration velocities).
bool isLengthTerm(const std::string& term) {
  static const char* const kLength[] = {"collision", "position", "support", "penetration",
                                        "stability", "reach",    "height",  "clearance",
                                        "region",    "distance"};
  for (const char* k : kLength)
    if (term.find(k) != std::string::npos) return true;
  return false;
}

bool endsWith(const std::string& s, const char* tail) {
  const std::size_t n = std::char_traits<char>::length(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " / ") + n;
  return out;
}

ExplainRow rowOf(int level, const Violation& v) {
  ExplainRow r;
  r.level = level;
  r.type = v.type;
  r.term = v.term;
  r.names = joined(v.names);
  r.bodies = v.bodies;
  r.nameList = v.names;
  r.slice = level == 1 ? -1 : v.slice;
  r.value = v.value;
  r.tolerance = v.tolerance;
  const ViolationUnit unit = violationUnit(v);
  r.valueText = formatViolation(unit, v.value);
  r.toleranceText = formatViolation(unit, v.tolerance);
  r.label = v.label.empty() ? v.term : v.label;
  return r;
}

bool notFeasible(search::LevelStatus s) {
  return s == search::LevelStatus::kInfeasible || s == search::LevelStatus::kFailed;
}

void add(Explanation& e, int level, search::LevelStatus status, std::string reason,
         const std::vector<Violation>& worst, int maxRows) {
  ExplainLevel l;
  l.level = level;
  l.status = status;
  l.reason = std::move(reason);
  l.first = static_cast<int>(e.rows.size());
  for (const Violation& v : worst) {
    if (l.count >= maxRows) break;
    e.rows.push_back(rowOf(level, v));
    ++l.count;
  }
  e.levels.push_back(std::move(l));
}

}  // namespace

ViolationUnit violationUnit(const Violation& v) {
  // The engine's labels end with the row's own measure (levels/motion_explain.cpp).
  const std::string& l = v.label;
  if (endsWith(l, "rad off")) return ViolationUnit::kAngle;
  if (endsWith(l, "mm off") || l.find(" mm inside ") != std::string::npos ||
      l.find(" mm deep") != std::string::npos)
    return ViolationUnit::kLength;
  return isLengthTerm(v.term) ? ViolationUnit::kLength : ViolationUnit::kConfiguration;
}

std::string formatViolation(ViolationUnit unit, double value) {
  char b[48];
  if (!std::isfinite(value)) return "non-finite";
  const double a = std::abs(value);
  switch (unit) {
    case ViolationUnit::kConfiguration:
      std::snprintf(b, sizeof b, "%.3g m|rad", value);
      break;
    case ViolationUnit::kAngle:
      if (a < 0.1)
        std::snprintf(b, sizeof b, "%.3g mrad", value * 1e3);
      else
        std::snprintf(b, sizeof b, "%.3g rad", value);
      break;
    case ViolationUnit::kLength:
      if (a == 0)
        std::snprintf(b, sizeof b, "0 mm");
      else if (a < 1e-4)
        std::snprintf(b, sizeof b, "%.3g um", value * 1e6);
      else if (a < 0.1)
        std::snprintf(b, sizeof b, "%.3g mm", value * 1e3);
      else if (a < 1)
        std::snprintf(b, sizeof b, "%.3g cm", value * 1e2);
      else
        std::snprintf(b, sizeof b, "%.3g m", value);
      break;
  }
  return b;
}

Explanation explain(const planner::CandidateView* candidate, const NodeInspection* inspection,
                    int maxRows) {
  Explanation e;
  // Level 1: the re-run explains with its terms; the candidate's result alone only says that.
  const bool rerun = inspection && inspection->error.empty() && !inspection->level1.result.feasible;
  if (rerun) {
    const levels::EndSpaceResult& r = inspection->level1.result;
    char reason[200];
    std::snprintf(reason, sizeof reason,
                  "re-run of node %d: max eq violation %.2g, ineq %.2g (scaled; %s, %d iterations)",
                  inspection->node, r.maxEqViolation, r.maxIneqViolation,
                  std::string(optim::terminationName(r.report.termination)).c_str(),
                  r.report.iterations);
    add(e, 1, search::LevelStatus::kInfeasible, reason, inspection->violations, maxRows);
  } else if (candidate && notFeasible(candidate->candidate.levels.level1.status)) {
    const search::LevelResult& l1 = candidate->candidate.levels.level1;
    add(e, 1, l1.status,
        (l1.reason.empty() ? std::string("infeasible") : l1.reason) +
            " (re-run level 1 for its terms)",
        {}, maxRows);
  }
  if (!candidate) return e;
  const search::Candidate& c = candidate->candidate;
  for (int level = 2; level <= 3; ++level) {
    const search::LevelResult& l = c.levels.at(level);
    if (!notFeasible(l.status)) continue;
    const std::shared_ptr<const MotionRecord>& record = c.motions[level - 2];
    static const std::vector<Violation> kNone;
    add(e, level, l.status, l.reason.empty() ? search::levelStatusName(l.status) : l.reason,
        record ? record->worst : kNone, maxRows);
  }
  return e;
}

std::vector<ExplainRow> explainRows(const planner::CandidateView* candidate,
                                    const NodeInspection* inspection) {
  return explain(candidate, inspection).rows;
}

double explainRowTime(const Clip& clip, const ExplainRow& row) {
  if (clip.empty() || clip.source == ClipSource::kPhysics || clip.source == ClipSource::kNone)
    return -1;
  const int n = clip.numFrames();
  if (row.level == 1) return clip.times.back();  // level 1 solved the end configuration
  if (row.slice < 0) return -1;
  int frame = -1;
  if (row.level == 3) {
    if (clip.source == ClipSource::kPath) frame = frameOfSlice(clip, row.slice);
  } else if (clip.source == ClipSource::kKeyframes) {
    frame = frameOfSlice(clip, row.slice);  // level 2: slice j is keyframe j
  } else if (row.slice < static_cast<int>(clip.keyframes.size())) {
    frame = clip.keyframes[row.slice];  // the path's frame of keyframe j
  }
  return frame >= 0 && frame < n ? clip.times[frame] : -1;
}

void selectExplainRow(UiState& ui, const std::vector<ExplainRow>& rows, int index) {
  Playback& p = ui.playback;
  if (index < 0 || index >= static_cast<int>(rows.size())) {
    p.violation = -1;
    p.highlightBodies.clear();
    p.highlightLinks.clear();
    return;
  }
  const ExplainRow& row = rows[index];
  p.violation = index;
  p.highlightBodies = row.bodies;
  p.highlightLinks = row.nameList;  // the viewport tints the robot links among them
  const double t = ui.pathClip ? explainRowTime(*ui.pathClip, row) : -1;
  if (t >= 0) {
    // Leave the physics replay at once (ui.clip too, as the Workbench would choose it next
    // frame), so this frame's playback step keeps the time inside the path, not the replay.
    p.showPhysics = false;
    ui.clip = ui.pathClip;
    p.time = t;
    p.playing = false;
  }
  // The solver panel follows: the path's per-slice plots for levels 2 and 3, the re-run's curve
  // for level 1.
  ui.solverTabRequest = row.level == 1 ? SolverTab::kLevel1 : SolverTab::kPath;
}

}  // namespace lgp::ui
