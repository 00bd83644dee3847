// Scoring: which scorer is active, its score over time, and "compare styles" (the same pose
// rendered sim and studio, side by side with their scores). A scorer that cannot run is one
// line — what is missing — with an "install" action that copies the install command (the
// studio does not run it: front ends call the engine, not external programs) and the full
// message on hover or on "details".
#include <imgui.h>

#include "app/panels/panels.h"

namespace grove::panels {
namespace {

// "grove models install NAME ..." out of a scorer's message, or "".
std::string install_command(const std::string& why) {
  const size_t a = why.find("grove models install");
  if (a == std::string::npos) return "";
  size_t b = why.find("   ", a);  // the command ends before the "(downloads ...)" note
  if (b == std::string::npos) b = why.find_first_of(")\n", a);
  return why.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

}  // namespace

void ScoringPanel(const studio::ScoringView& v, ScoringUi& ui, Commands* cmds) {
  ImGui::Text("scorer: %s", v.scorer.c_str());
  if (!v.unavailable.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.95f, 0.65f, 0.3f, 1.0f), "not available");
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
      ImGui::TextUnformatted(v.unavailable.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    const std::string cmd = install_command(v.unavailable);
    if (!cmd.empty()) {
      ImGui::SameLine();
      if (ImGui::SmallButton("install")) {
        ImGui::SetClipboardText(cmd.c_str());
        ui.install_hint = "copied to the clipboard; run it in a terminal: " + cmd;
      }
    }
    ImGui::SameLine();
    if (ImGui::SmallButton(ui.details ? "hide" : "details")) ui.details = !ui.details;
    if (ui.details) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("%s", v.unavailable.c_str());
      ImGui::PopStyleColor();
    }
    if (!ui.install_hint.empty()) ImGui::TextWrapped("%s", ui.install_hint.c_str());
  }
  if (!v.score.empty())
    TracePlot("score", "sample", nullptr, {{"score", &v.score, "the scorer's score of the viewport pose, every 2 s"}},
              ui.score_plot, 60.0f);
  if (ImGui::Button("Compare styles")) cmds->push(studio::CompareStyles{});
  ImGui::SameLine();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(v.unavailable.empty() ? "the pose in both render styles, scored"
                                           : "the pose in both render styles (not scored)");
  ImGui::PopStyleColor();
  // Both frames side by side, scaled to the panel's width.
  const float avail = ImGui::GetContentRegionAvail().x;
  for (size_t i = 0; i < v.compare.size() && i < 2; ++i) {
    const auto& f = v.compare[i];
    if (i) ImGui::SameLine();
    ImGui::BeginGroup();
    if (ui.textures[i] && f.width > 0) {
      const float w = (avail - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
      const float h = w * f.height / static_cast<float>(f.width);
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(ui.textures[i])), ImVec2(w, h));
    }
    if (f.scored) ImGui::Text("%s: %.3f", f.style.c_str(), f.score);
    else ImGui::Text("%s: not scored", f.style.c_str());
    ImGui::EndGroup();
  }
}

}  // namespace grove::panels
