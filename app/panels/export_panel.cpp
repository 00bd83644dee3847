// Export: screenshot of the window, video of the preview, a contact sheet, and a headless
// `grove render --batch` of the project. Everything but the screenshot runs off the UI thread.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels/panels.h"

namespace grove::panels {

void ExportPanel(const studio::ExportView& v, ExportUi& ui, Commands* cmds) {
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##shot", &ui.screenshot);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) cmds->push(studio::Screenshot{ui.screenshot});
  ImGui::SetNextItemWidth(-170);
  ImGui::InputText("##video", &ui.video);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(50);
  ImGui::InputFloat("s", &ui.video_seconds, 0, 0, "%.1f");
  ImGui::SameLine();
  ImGui::BeginDisabled(v.busy);
  if (ImGui::Button("Record")) cmds->push(studio::RecordVideo{ui.video, ui.video_seconds});
  ImGui::SetNextItemWidth(-110);
  ImGui::InputText("##sheet", &ui.sheet);
  ImGui::SameLine();
  if (ImGui::Button("Contact sheet")) cmds->push(studio::ContactSheet{ui.sheet});
  if (ImGui::Button("Headless render batch")) cmds->push(studio::RenderBatch{});
  ImGui::EndDisabled();
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());
  for (size_t i = v.outputs.size(); i-- > 0 && i + 5 >= v.outputs.size();)
    ImGui::BulletText("%s", v.outputs[i].c_str());
}

}  // namespace grove::panels
