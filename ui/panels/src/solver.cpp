// Solver: the optimization curves of every level and the playing clip's per-slice numbers, in
// tabs. Level 1: the selected node's re-run (its trace), per Newton iteration, with a slider and
// a click on a plot to scrub the iterations. Levels 2 and 3: the selected candidate's keyframe
// and path solves (MotionRecord::solverCost / solverViolation, every attempt in order). Path: the
// clip the timeline plays, per slice: cost and constraint violation with the tolerance, a cursor
// at the current frame, and a click or drag that moves the timeline there.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lgp/kin/model.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/ui/panels.hpp"
#include "lgp/ui/plot.hpp"
#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {
namespace {

// Below these the log plots are flat: a converged cost or a satisfied constraint.
constexpr double kCostFloor = 1e-12;
constexpr double kViolationFloor = 1e-9;  // metres / radians: a nanometre
const std::uint32_t kCostColour = IM_COL32(96, 176, 224, 255);
const std::uint32_t kViolationColour = IM_COL32(240, 150, 70, 255);

// Two plots in the rest of the panel less `lines` lines of widgets below them: side by side
// when the panel is wide and short (the default layout gives the solver a quarter of the
// height), else one above the other. Returns the sample clicked in either, -1 none.
int plotPair(const char* idA, const PlotSpec& a, const char* idB, const PlotSpec& b, int lines) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float rest = avail.y - lines * ImGui::GetFrameHeightWithSpacing() - 8;
  const bool sideBySide = avail.x > 3.f * rest;
  int hit = -1, other = -1;
  if (sideBySide) {
    const float h = std::max(30.f, rest), w = 0.5f * (avail.x - spacing);
    hit = drawPlot(idA, a, h, w);
    ImGui::SameLine();
    other = drawPlot(idB, b, h, w);
  } else {
    const float h = std::max(30.f, 0.5f * rest - ImGui::GetStyle().ItemSpacing.y);
    hit = drawPlot(idA, a, h);
    other = drawPlot(idB, b, h);
  }
  return hit >= 0 ? hit : other;
}

std::vector<double> logOf(const std::vector<double>& v, double floor) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = log10Floor(v[i], floor);
  return out;
}

// "cost 0.206 (final, log y)": the value itself (3 significant digits, 2 for violations) and
// where it was taken; the curve's axis is log10 of it. Narrower plots drop the parenthesis's
// parts, then the name (drawPlot picks the first that fits).
struct Title {
  std::string full;
  std::vector<std::string> shorter;
};
Title titled(const char* what, double value, const char* at) {
  const bool violation = std::string(what).find("viol") != std::string::npos;
  char v[32];
  std::snprintf(v, sizeof v, violation ? "%.2g" : "%.3g", value);
  const std::string named = std::string(what) + " " + v;
  return {named + " (" + at + ", log y)", {named + " (" + at + ")", named, v}};
}

PlotSpec spec(Title title, std::vector<double> values, std::uint32_t colour) {
  PlotSpec p;
  p.title = std::move(title.full);
  p.shortTitles = std::move(title.shorter);
  p.values = std::move(values);
  p.colour = colour;
  return p;
}

void levelOneTab(UiState& ui) {
  if (!ui.inspection || !ui.inspection->error.empty() || ui.inspection->node != ui.selectedNode) {
    textDisabledWrapped(
        "Select a node and press \"Re-run level 1\" in the inspector: its solve's cost and "
        "violation per iteration appear here.");
    return;
  }
  const std::vector<optim::IterationRecord>& trace = ui.inspection->level1.result.report.trace;
  if (trace.empty()) {
    textDisabledWrapped("The solve took no iterations (nothing placed).");
    return;
  }
  const int n = static_cast<int>(trace.size());
  std::vector<double> cost(n), violation(n);
  for (int i = 0; i < n; ++i) {
    cost[i] = log10Floor(trace[i].cost, kCostFloor);
    violation[i] =
        log10Floor(std::max(trace[i].maxEqViolation, trace[i].maxIneqViolation), kCostFloor);
  }
  int& k = ui.solverIteration;
  if (k < 0 || k >= n) k = n - 1;
  const std::string at = "it " + std::to_string(k);  // the iteration
  PlotSpec c = spec(titled("cost", trace[k].cost, at.c_str()), cost, kCostColour);
  c.cursor = k;
  PlotSpec v =
      spec(titled("viol", std::max(trace[k].maxEqViolation, trace[k].maxIneqViolation), at.c_str()),
           violation, kViolationColour);
  v.cursor = k;
  v.reference = std::log10(levels::EndSpaceOptions().feasibilityTolerance);
  v.referenceLabel = "tolerance";
  // Below the plots: the slider, the iteration's line, the timing.
  const int hit = plotPair("##l1cost", c, "##l1viol", v, ui.showTimings ? 3 : 2);
  if (hit >= 0) {
    k = hit;
    ui.solverScrubbed = true;
  }
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::SliderInt("##iteration", &k, 0, n - 1, "iteration %d")) ui.solverScrubbed = true;
  ui.recordItem("solver.slider");
  const optim::IterationRecord& r = trace[k];
  char numbers[200];
  std::snprintf(numbers, sizeof numbers, "outer %d, mu %.3g, alpha %.3g, step %.2g, |grad| %.2g",
                r.outer, r.mu, r.alpha, r.step, r.gradient);
  textWrapped(numbers);
  if (ui.showTimings) ImGui::Text("%.3f ms into the solve", r.seconds * 1e3);
}

const planner::CandidateView* selectedCandidate(const planner::Snapshot& s, const UiState& ui) {
  const int k = ui.selectedCandidate;
  return k >= 0 && k < static_cast<int>(s.candidates.size()) ? &s.candidates[k] : nullptr;
}

// Levels 2 and 3: the solver's curve of the selected candidate's record.
void motionTab(const planner::Snapshot& s, const UiState& ui, int level) {
  const planner::CandidateView* v = selectedCandidate(s, ui);
  if (!v) {
    ImGui::TextDisabled("No candidate selected.");
    return;
  }
  const search::LevelResult& l = v->candidate.levels.at(level);
  const std::shared_ptr<const MotionRecord>& r = v->candidate.motions[level - 2];
  ImGui::Text("candidate #%d, level %d: %s", ui.selectedCandidate + 1, level,
              search::levelStatusName(l.status));
  if (l.solved() && !l.reason.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(hover)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", l.reason.c_str());
  }
  if (!r || r->solverCost.empty()) {
    textDisabledWrapped(l.solved() ? "The solve left no per-iteration curve."
                                   : "Not solved yet: the planner refines its best candidates.");
    return;
  }
  const PlotSpec c = spec(titled("cost", r->solverCost.back(), "final"),
                          logOf(r->solverCost, kCostFloor), kCostColour);
  const double tol = r->worst.empty() ? levels::MotionOptions().tolerance : r->worst[0].tolerance;
  PlotSpec m =
      spec(titled("viol", r->solverViolation.empty() ? 0.0 : r->solverViolation.back(), "final"),
           logOf(r->solverViolation, kViolationFloor), kViolationColour);
  m.reference = std::log10(tol);
  m.referenceLabel = "tolerance";
  plotPair("##mcost", c, "##mviol", m, 0);
}

// Path: the playing clip's record, per slice, synced to the timeline.
void pathTab(UiState& ui) {
  if (!ui.clip || ui.clip->empty()) {
    textDisabledWrapped("Nothing plays: select a candidate with a level 2 or 3 result.");
    return;
  }
  const Clip& clip = *ui.clip;
  const int f = frameAtTime(clip.times, ui.playback.time);
  char where[160];
  std::snprintf(where, sizeof where, "%s per slice, frame %d / %d, %.2f s",
                clipSourceName(clip.source), f, clip.numFrames() - 1, f >= 0 ? clip.times[f] : 0.0);
  textWrapped(where);
  const MotionRecord* r = clip.record.get();
  if (!r || r->sliceCost.empty()) {
    if (clip.source == ClipSource::kPhysics)
      textDisabledWrapped("The physics replay has no costs: " + clip.caption);
    else
      textDisabledWrapped("This clip has no per-slice record.");
    return;
  }
  // The plots run over the record's slices; the clip's frames map onto them (a start frame of
  // the initial configuration has none, a keyframe clip repeats its last).
  const int slice = sliceOfFrame(clip, f);
  const int cursor = slice < static_cast<int>(r->sliceCost.size()) ? slice : -1;
  PlotSpec c = spec(titled("cost", cursor >= 0 ? r->sliceCost[cursor] : 0.0, "here"),
                    logOf(r->sliceCost, kCostFloor), kCostColour);
  c.cursor = cursor;
  const double tol = r->worst.empty() ? levels::MotionOptions().tolerance : r->worst[0].tolerance;
  const bool onViolation = cursor >= 0 && cursor < static_cast<int>(r->sliceViolation.size());
  PlotSpec v = spec(titled("viol", onViolation ? r->sliceViolation[cursor] : 0.0, "here"),
                    logOf(r->sliceViolation, kViolationFloor), kViolationColour);
  v.cursor = onViolation ? cursor : -1;
  v.reference = std::log10(tol);
  v.referenceLabel = "tolerance";
  const int hit = plotPair("##scost", c, "##sviol", v, 0);
  ui.recordItem("solver.path.violation");
  const int frame = frameOfSlice(clip, hit);
  if (frame >= 0) {
    ui.playback.time = clip.times[frame];
    ui.playback.playing = false;
  }
}

// A robot coordinate's name: its link, and which of the joint's coordinates ("base.z",
// "shoulder.qx", "elbow"); a URDF robot's one-coordinate joints by the joint's name
// ("panda_joint4"), as the URDF and the scene's joint_limits and start call them.
std::string coordinateName(const planner::RobotModel& robot, int k) {
  const kin::Model& m = *robot.kinematics;
  const kin::Frame& f = m.frame(m.frameOfCoordinate(k));
  for (std::size_t l = 0; l < robot.links.size() && l < robot.joints.size(); ++l)
    if (robot.links[l] == f.name && !robot.joints[l].empty() && kin::jointDim(f.joint.type) == 1)
      return robot.joints[l];
  const int i = k - f.joint.qIndex;
  static const char* const kTrans[] = {"x", "y", "z"};
  static const char* const kQuat[] = {"qw", "qx", "qy", "qz"};
  static const char* const kPlanar[] = {"x", "y", "phi"};
  switch (f.joint.type) {
    case kin::JointType::kTrans3:
      return f.name + "." + kTrans[i];
    case kin::JointType::kTransXYPhi:
      return f.name + "." + kPlanar[i];
    case kin::JointType::kBall:
      return f.name + "." + kQuat[i];
    case kin::JointType::kFree:
      return f.name + "." + (i < 3 ? kTrans[i] : kQuat[i - 3]);
    default:
      return f.name;
  }
}

// Joints: one robot coordinate's velocity and acceleration along the playing path, against the
// joint's limits where it has them (kin::Joint::maxVelocity, maxAcceleration), synced to the
// timeline.
void jointsTab(const planner::Snapshot& s, UiState& ui) {
  const kin::Model* km = s.model->robot.kinematics.get();
  if (!km || km->nq() == 0) {
    textDisabledWrapped("The scene has no robot.");
    return;
  }
  if (!ui.clip || ui.clip->empty() || ui.clip->robot.empty()) {
    textDisabledWrapped("Nothing plays: select a candidate with a level-3 path.");
    return;
  }
  const Clip& clip = *ui.clip;
  if (clip.stepped) {
    textDisabledWrapped("Keyframes have no time between them: play the path (level 3).");
    return;
  }
  const int nq = km->nq();
  ui.jointCoordinate = std::clamp(ui.jointCoordinate, 0, nq - 1);
  ImGui::SetNextItemWidth(std::min(180.f, ImGui::GetContentRegionAvail().x));
  const planner::RobotModel& robot = s.model->robot;
  if (ImGui::BeginCombo("##coordinate", coordinateName(robot, ui.jointCoordinate).c_str())) {
    for (int k = 0; k < nq; ++k)
      if (ImGui::Selectable(coordinateName(robot, k).c_str(), k == ui.jointCoordinate))
        ui.jointCoordinate = k;
    ImGui::EndCombo();
  }
  ui.recordItem("solver.joints.coordinate");
  const int k = ui.jointCoordinate;
  const CoordinateRates rates = coordinateRates(clip, k);
  const int f = frameAtTime(clip.times, ui.playback.time);
  const VecX vmax = km->velocityLimits(), amax = km->accelerationLimits();
  auto absolute = [](const std::vector<double>& v) {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = std::abs(v[i]);
    return out;
  };
  auto peak = [](const std::vector<double>& v) {
    double p = 0;
    for (double x : v)
      if (std::isfinite(x)) p = std::max(p, std::abs(x));
    return p;
  };
  auto make = [&](const char* what, const std::vector<double>& values, double limit,
                  std::uint32_t colour) {
    char title[128], shorter[64];
    const double here = f >= 0 && f < static_cast<int>(values.size()) ? values[f] : 0.0;
    if (std::isfinite(limit))
      std::snprintf(title, sizeof title, "|%s| %.3g (here), peak %.3g, limit %.3g", what,
                    std::abs(here), peak(values), limit);
    else
      std::snprintf(title, sizeof title, "|%s| %.3g (here), peak %.3g, no limit", what,
                    std::abs(here), peak(values));
    std::snprintf(shorter, sizeof shorter, "|%s| %.3g", what, std::abs(here));
    PlotSpec p;
    p.title = title;
    p.shortTitles = {shorter};
    p.values = absolute(values);
    p.colour = colour;
    p.cursor = f;
    if (std::isfinite(limit)) {
      p.reference = limit;
      p.referenceLabel = "limit";
    }
    return p;
  };
  const PlotSpec v = make("v", rates.velocity, vmax[k], kCostColour);
  const PlotSpec a = make("a", rates.acceleration, amax[k], kViolationColour);
  const int hit = plotPair("##jvel", v, "##jacc", a, 1);
  ui.recordItem("solver.joints.acceleration");
  if (hit >= 0 && hit < clip.numFrames()) {
    ui.playback.time = clip.times[hit];
    ui.playback.playing = false;
  }
}

}  // namespace

void solverPanel(const PanelContext& c, UiState& ui) {
  if (!ImGui::Begin("Solver", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTabBar("levels")) {
    const SolverTab request = ui.solverTabRequest;
    ui.solverTabRequest = SolverTab::kNone;
    auto tab = [&](const char* name, SolverTab t) {
      return ImGui::BeginTabItem(name, nullptr, request == t ? ImGuiTabItemFlags_SetSelected : 0);
    };
    if (tab("Level 1", SolverTab::kLevel1)) {
      levelOneTab(ui);
      ImGui::EndTabItem();
    }
    if (tab("Level 2", SolverTab::kLevel2)) {
      motionTab(c.snapshot, ui, 2);
      ImGui::EndTabItem();
    }
    if (tab("Level 3", SolverTab::kLevel3)) {
      motionTab(c.snapshot, ui, 3);
      ImGui::EndTabItem();
    }
    if (tab("Path", SolverTab::kPath)) {
      pathTab(ui);
      ImGui::EndTabItem();
    }
    if (tab("Joints", SolverTab::kJoints)) {
      jointsTab(c.snapshot, ui);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace lgp::ui
