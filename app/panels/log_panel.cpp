// Log: messages, warnings, errors and the LLM transcript, filterable, following the tail.
#include <imgui.h>

#include "app/panels/panels.h"

namespace grove::panels {

void LogPanel(const std::vector<studio::LogLine>& log, LogUi& ui) {
  ImGui::Checkbox("info", &ui.info);
  ImGui::SameLine();
  ImGui::Checkbox("warnings", &ui.warnings);
  ImGui::SameLine();
  ImGui::Checkbox("errors", &ui.errors);
  ImGui::SameLine();
  ImGui::Checkbox("LLM transcript", &ui.llm);
  ImGui::BeginChild("##log", ImVec2(0, 0), true);
  for (const auto& l : log) {
    using studio::Level;
    bool show = (l.level == Level::Info && ui.info) || (l.level == Level::Warning && ui.warnings) ||
                (l.level == Level::Error && ui.errors) || (l.level == Level::Llm && ui.llm);
    if (!show) continue;
    ImVec4 c(0.85f, 0.85f, 0.85f, 1);
    if (l.level == Level::Warning) c = ImVec4(0.95f, 0.75f, 0.3f, 1);
    if (l.level == Level::Error) c = ImVec4(1.0f, 0.42f, 0.38f, 1);
    if (l.level == Level::Llm) c = ImVec4(0.55f, 0.75f, 1.0f, 1);
    ImGui::PushStyleColor(ImGuiCol_Text, c);
    ImGui::TextWrapped("%7.2f  %s", l.time, l.text.c_str());
    ImGui::PopStyleColor();
  }
  // Follow the tail when new lines arrive.
  if (log.size() != ui.seen) {
    ImGui::SetScrollHereY(1.0f);
    ui.seen = log.size();
  }
  ImGui::EndChild();
}

}  // namespace grove::panels
