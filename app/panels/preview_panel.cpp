// Preview: the sampling MPC that shows a reward at once (on/off, rollouts, horizon,
// real-time factor), with what it achieves and its internals: the best, mean and nominal
// rollout cost of every plan, rollouts per second, diverged rollouts.
#include <imgui.h>

#include <cstdio>

#include "app/panels/panels.h"

namespace grove::panels {

void PreviewPanel(const studio::PreviewView& v, PreviewUi& ui, Commands* cmds) {
  if (Unavailable(v.unavailable)) return;
  bool on = v.on;
  if (ImGui::Checkbox("MPC preview", &on)) cmds->push(studio::SetPreview{on});
  char t[64];
  std::snprintf(t, sizeof t, "t %.2f s  %.2fx real time", v.sim_time, v.realtime_measured);
  SameLineIfFits(ImGui::CalcTextSize(t).x);
  ImGui::TextDisabled("%s", t);
  int rollouts = v.rollouts;
  float horizon = static_cast<float>(v.horizon_s);
  float realtime = static_cast<float>(v.realtime_target);
  const float field = ImGui::GetContentRegionAvail().x * 0.5f;
  ImGui::SetNextItemWidth(field);
  // Drag fields: a slider's grabber would sit on the digits at these widths.
  bool edit = ImGui::DragInt("rollouts", &rollouts, 0.25f, 1, 128, "%d", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SetNextItemWidth(field);
  edit |= ImGui::DragFloat("horizon (s)", &horizon, 0.01f, 0.1f, 2.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SetNextItemWidth(field);
  edit |= ImGui::DragFloat("real-time factor", &realtime, 0.01f, 0.1f, 2.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  if (edit) cmds->push(studio::PreviewSettings{rollouts, horizon, realtime});
  if (v.assist_on)
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "upright assist ON: mean %.1f%%, max %.1f%% of m g h",
                       100 * v.assist_share_mean, 100 * v.assist_share_max);
  if (v.fallen) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    ImGui::TextWrapped("posture gate: the character is down, the skill reward is gated off until it stands");
    ImGui::PopStyleColor();
  }
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());
  if (v.on || !v.best_cost.empty()) {
    ImGui::TextWrapped("planner: %.1f ms/plan, %.0f rollouts/s, best rollout #%d, %d diverged; rollout cost:",
                       v.planner_ms, v.rollouts_per_second, v.best_index, v.diverged_rollouts);
    TracePlot("cost", "sim s", &v.time,
              {{"best", &v.best_cost, "lowest rollout cost of each plan"},
               {"mean", &v.mean_cost, "mean cost over the rollouts that did not diverge"},
               {"nominal", &v.nominal_cost, "cost of the unperturbed nominal (rollout 0)"}},
              ui.cost_plot, 80.0f);
  }
}

}  // namespace grove::panels
