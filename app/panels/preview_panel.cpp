// Preview: the sampling MPC that shows a reward at once (on/off, rollouts, horizon,
// real-time factor), with what it achieves.
#include <imgui.h>

#include "app/panels/panels.h"

namespace grove::panels {

void PreviewPanel(const studio::PreviewView& v, Commands* cmds) {
  if (Unavailable(v.unavailable)) return;
  bool on = v.on;
  if (ImGui::Checkbox("MPC preview", &on)) cmds->push(studio::SetPreview{on});
  ImGui::SameLine();
  ImGui::TextDisabled("t = %.2f s  %.2fx real time  plan %.1f ms", v.sim_time, v.realtime_measured,
                      v.planner_ms);
  int rollouts = v.rollouts;
  float horizon = static_cast<float>(v.horizon_s);
  float realtime = static_cast<float>(v.realtime_target);
  ImGui::SetNextItemWidth(150);
  bool edit = ImGui::SliderInt("rollouts", &rollouts, 1, 128);
  ImGui::SetNextItemWidth(150);
  edit |= ImGui::SliderFloat("horizon (s)", &horizon, 0.1f, 2.0f, "%.2f");
  ImGui::SetNextItemWidth(150);
  edit |= ImGui::SliderFloat("real-time factor", &realtime, 0.1f, 2.0f, "%.2f");
  if (edit) cmds->push(studio::PreviewSettings{rollouts, horizon, realtime});
  if (v.assist_on)
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "upright assist ON: mean %.1f%%, max %.1f%% of m g h",
                       100 * v.assist_share_mean, 100 * v.assist_share_max);
  if (v.fallen)
    ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.35f, 1.0f),
                       "the character is down: the skill reward is gated off until it stands");
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());
}

}  // namespace grove::panels
