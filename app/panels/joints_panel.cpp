// Joints: every actuated joint grouped by limb — its angle read back from the body states,
// the PD target the preview executed, and its limits, as a bar (limits at the ends, the
// angle as a bar, the target as a tick) — and the action traces of one limb over time.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/panels/panels.h"

namespace grove::panels {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979;

// One joint's range bar: the limits span the width; the angle fills from 0, the target is a tick.
void RangeBar(const studio::JointRow& r, float width) {
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const double lo = r.limited ? r.lo : -3.14159265, hi = r.limited ? r.hi : 3.14159265;
  auto x = [&](double v) { return p.x + float((std::clamp(v, lo, hi) - lo) / std::max(1e-9, hi - lo)) * width; };
  dl->AddRectFilled(p, ImVec2(p.x + width, p.y + h), IM_COL32(35, 37, 42, 255));
  // Within 5 degrees of a limit (the naturalness figure's rule): the bar turns orange.
  const bool near = r.limited && (r.angle - lo < 5 / kDeg || hi - r.angle < 5 / kDeg);
  const float x0 = x(0.0), xa = x(r.angle);
  dl->AddRectFilled(ImVec2(std::min(x0, xa), p.y + 3), ImVec2(std::max(x0, xa) + 1, p.y + h - 3),
                    near ? IM_COL32(240, 150, 40, 255) : IM_COL32(86, 180, 233, 255));
  if (r.has_target) {
    const float xt = x(r.target);
    dl->AddLine(ImVec2(xt, p.y), ImVec2(xt, p.y + h), IM_COL32(250, 250, 250, 255), 2.0f);
  }
  dl->AddRect(p, ImVec2(p.x + width, p.y + h), IM_COL32(90, 90, 100, 255));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nangle %.1f deg, target %s\nlimits %.0f .. %.0f deg", r.name.c_str(), r.angle * kDeg,
                      r.has_target ? (std::to_string(static_cast<int>(std::lround(r.target * kDeg))) + " deg").c_str()
                                   : "none",
                      lo * kDeg, hi * kDeg);
}

}  // namespace

void JointsPanel(const studio::InspectView& v, JointsUi& ui) {
  if (v.joints.empty()) {
    ImGui::TextDisabled("Turn the MPC preview on to see joint angles and PD targets.");
    return;
  }
  std::vector<std::string> groups;
  for (const auto& r : v.joints)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
  if (ui.group.empty() || std::find(groups.begin(), groups.end(), ui.group) == groups.end()) ui.group = groups[0];
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("angle / PD target in degrees; bar: angle from 0, white tick: target, ends: limits, "
                     "orange: within 5 deg of a limit");
  ImGui::PopStyleColor();
  // One name and number width for every limb's table, so the bars line up from group to group.
  float name_w = 0;
  for (const auto& r : v.joints) name_w = std::max(name_w, ImGui::CalcTextSize(r.name.c_str()).x);
  const float num_w = ImGui::CalcTextSize("-000 / -000").x;
  for (const auto& g : groups) {
    ImGui::PushID(g.c_str());
    const bool open = ImGui::TreeNodeEx(g.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
    SameLineIfFits(ImGui::CalcTextSize("[plotted]").x + 2 * ImGui::GetStyle().FramePadding.x);
    if (ImGui::SmallButton(ui.group == g ? "[plotted]" : "plot")) ui.group = g;
    if (open) {
      // Name and numbers size to their text (never clipped); the bar takes the rest.
      if (ImGui::BeginTable("##joints", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("joint", ImGuiTableColumnFlags_WidthFixed, name_w);
        ImGui::TableSetupColumn("deg", ImGuiTableColumnFlags_WidthFixed, num_w);
        ImGui::TableSetupColumn("range", ImGuiTableColumnFlags_WidthStretch);
        for (const auto& r : v.joints) {
          if (r.group != g) continue;
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(r.name.c_str());
          ImGui::TableNextColumn();
          if (r.has_target) ImGui::Text("%4.0f / %4.0f", r.angle * kDeg, r.target * kDeg);
          else ImGui::Text("%4.0f", r.angle * kDeg);
          ImGui::TableNextColumn();
          RangeBar(r, std::max(30.0f, ImGui::GetContentRegionAvail().x));
        }
        ImGui::EndTable();
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  std::vector<Trace> traces;
  for (const auto& r : v.joints)
    if (r.group == ui.group) traces.push_back({r.name, &r.targets, r.name + ": executed PD target (rad)"});
  ImGui::Separator();
  ImGui::Text("action traces: %s (PD targets, rad)", ui.group.c_str());
  TracePlot("actions", "step", nullptr, traces, ui.action_plot, 90.0f);
}

}  // namespace grove::panels
