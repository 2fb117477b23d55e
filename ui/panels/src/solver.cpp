// Solver: the per-iteration cost and constraint-violation curves of the selected node's level-1
// optimization (its re-run, which records the trace), with a slider to scrub the iterations.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lgp/ui/panels.hpp"

namespace lgp::ui {

void solverPanel(const PanelContext&, UiState& ui) {
  if (!ImGui::Begin("Solver", nullptr,
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                        ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoBackground)) {
    ImGui::End();
    return;
  }
  if (!ui.inspection || !ui.inspection->error.empty() || ui.inspection->node != ui.selectedNode) {
    ImGui::TextDisabled("Select a node and press \"Re-run level 1\" in the inspector:");
    ImGui::TextDisabled("its solve's cost and violation per iteration appear here.");
    ImGui::End();
    return;
  }
  const std::vector<optim::IterationRecord>& trace = ui.inspection->level1.result.report.trace;
  if (trace.empty()) {
    ImGui::TextDisabled("The solve took no iterations (nothing placed).");
    ImGui::End();
    return;
  }
  const int n = static_cast<int>(trace.size());
  // log10 so the curves show the orders of magnitude the solver goes through.
  std::vector<float> cost(n), violation(n);
  for (int i = 0; i < n; ++i) {
    cost[i] = static_cast<float>(std::log10(std::max(1e-12, trace[i].cost)));
    violation[i] = static_cast<float>(std::log10(
        std::max(1e-12, std::max(trace[i].max_eq_violation, trace[i].max_ineq_violation))));
  }
  int& k = ui.solverIteration;
  if (k < 0 || k >= n) k = n - 1;
  const float h = std::max(
      30.f, 0.5f * (ImGui::GetContentRegionAvail().y - 3 * ImGui::GetFrameHeightWithSpacing()));
  const float w = ImGui::GetContentRegionAvail().x;
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "log10 cost: %.3g at %d", trace[k].cost, k);
  ImGui::PlotLines("##cost", cost.data(), n, 0, overlay, FLT_MAX, FLT_MAX, ImVec2(w, h));
  std::snprintf(overlay, sizeof overlay, "log10 max violation: %.2g at %d",
                std::max(trace[k].max_eq_violation, trace[k].max_ineq_violation), k);
  ImGui::PlotLines("##viol", violation.data(), n, 0, overlay, FLT_MAX, FLT_MAX, ImVec2(w, h));
  ImGui::SetNextItemWidth(w);
  ImGui::SliderInt("##iteration", &k, 0, n - 1, "iteration %d");
  ui.recordItem("solver.slider");
  const optim::IterationRecord& r = trace[k];
  ImGui::TextWrapped("outer %d, mu %.3g, alpha %.3g, step %.2g, |grad| %.2g", r.outer, r.mu,
                     r.alpha, r.step, r.gradient);
  if (ui.showTimings) ImGui::Text("%.3f ms into the solve", r.seconds * 1e3);
  ImGui::End();
}

}  // namespace lgp::ui
