// Reward: the program in an editor (errors at their line), one weight slider and one live
// plot per component, and the total. Edits apply without restarting: "Apply" compiles,
// validates and swaps the program in the preview and the trainer.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "app/panels/panels.h"
#include "app/studio/core/plot_axis.h"

namespace grove::panels {

void RewardPanel(const studio::RewardView& v, RewardUi& ui, Commands* cmds) {
  if (Unavailable(v.unavailable)) ImGui::Separator();
  if (ui.editor_version != v.source_version && !ui.edited) {
    ui.editor = v.source;
    ui.editor_version = v.source_version;
  }
  if (!v.provenance.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", v.provenance.c_str());
    ImGui::PopStyleColor();
  }

  // ---- live plots: every component that has values, and the weighted total ----
  std::vector<Trace> traces;
  for (const auto& c : v.components)
    if (!c.values.empty()) traces.push_back({studio::short_component_name(c.name), &c.values, c.name});
  if (!traces.empty() || !v.total.empty()) {
    ImGui::TextUnformatted("components (executed state)");
    // Taller plots in taller windows (the bottom edge still drags each one).
    const float wh = ImGui::GetWindowHeight();
    TracePlot("components", "sim s", &v.time, traces, ui.components_plot, std::max(120.0f, wh * 0.25f));
    ImGui::TextUnformatted("total reward");
    TracePlot("total", "sim s", &v.time, {{"total", &v.total, "weighted total of the executed state"}},
              ui.total_plot, std::max(70.0f, wh * 0.12f));
  }
  // ---- weights: a drag field each (no grabber over the digits), the full name beside it ----
  const bool show_weights =
      !v.components.empty() &&
      ImGui::CollapsingHeader("weights (drag, or double-click to type)", ImGuiTreeNodeFlags_DefaultOpen);
  for (size_t i = 0; show_weights && i < v.components.size(); ++i) {
    const auto& c = v.components[i];
    ImGui::PushID(static_cast<int>(i));
    float w = static_cast<float>(c.weight);
    ImGui::SetNextItemWidth(64);
    // Sent rounded to 0.001: a float from the widget (0.7f = 0.699999988...) would be saved
    // as that noise.
    if (ImGui::DragFloat("##w", &w, 0.01f, 0.0f, 4.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp))
      cmds->push(studio::SetWeight{c.name, std::round(static_cast<double>(w) * 1000.0) / 1000.0});
    ImGui::SameLine();
    ImGui::TextWrapped("%s", c.name.c_str());
    ImGui::PopID();
  }
  if (v.components.empty() && v.unavailable.empty() && v.source.empty())
  {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("No reward yet: type an instruction and press \"Author reward\".");
    ImGui::PopStyleColor();
  }
  // ---- program editor ----
  if (!v.source.empty() || ui.edited) {
    ImGui::Separator();
    ImGui::Checkbox("program", &ui.show_editor);
    ImGui::SameLine();
    if (v.compiled) ImGui::TextColored(ImVec4(0.4f, 0.85f, 0.4f, 1), "compiled, validated");
    else if (!v.errors.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%zu error(s)", v.errors.size());
    if (ui.show_editor) {
      // Errors by line, shown above the editor and as a gutter list (ImGui has no inline
      // annotations): "line 12: unknown builtin op 'aten::norm'".
      std::map<int, std::string> by_line;
      for (const auto& e : v.errors) by_line[e.line] += (by_line[e.line].empty() ? "" : "; ") + e.message;
      for (const auto& [line, msg] : by_line) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
        if (line > 0) ImGui::TextWrapped("line %d: %s", line, msg.c_str());
        else ImGui::TextWrapped("%s", msg.c_str());
        ImGui::PopStyleColor();
      }
      if (ImGui::InputTextMultiline("##program", &ui.editor, ImVec2(-1, 220),
                                    ImGuiInputTextFlags_AllowTabInput))
        ui.edited = true;
      ImGui::BeginDisabled(!ui.edited);
      if (ImGui::Button("Apply")) {
        cmds->push(studio::SetProgram{ui.editor});
        ui.edited = false;
      }
      ImGui::SameLine();
      if (ImGui::Button("Revert")) {
        ui.editor = v.source;
        ui.edited = false;
      }
      ImGui::EndDisabled();
    }
  }
}

}  // namespace grove::panels
