// Project: new / open / save / save as (the same TOML `grove run` executes), recent projects.
// Studio settings (recent list, LLM endpoint) live in ~/.config/grove/studio.toml, not here.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels/panels.h"

namespace grove::panels {

void ProjectPanel(const studio::ProjectView& v, ProjectUi& ui, Commands* cmds) {
  if (v.loaded) {
    ImGui::Text("%s%s", v.name.c_str(), v.dirty ? " *" : "");
    ImGui::TextDisabled("%s", v.file.empty() ? "(never saved)" : v.file.c_str());
    if (!v.description.empty()) ImGui::TextWrapped("%s", v.description.c_str());
    ImGui::TextDisabled("model: %s", v.model_path.c_str());
  } else {
    ImGui::TextDisabled("no project open");
  }
  if (!v.error.empty()) Unavailable(v.error);
  if (ImGui::Button("New")) cmds->push(studio::NewProject{});
  ImGui::SameLine();
  ImGui::BeginDisabled(!v.loaded || v.file.empty());
  if (ImGui::Button("Save")) cmds->push(studio::SaveProject{""});
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(-80);
  ImGui::InputTextWithHint("##open", "path/to/project.toml", &ui.open_path);
  ImGui::SameLine();
  if (ImGui::Button("Open") && !ui.open_path.empty()) cmds->push(studio::OpenProject{ui.open_path});
  ImGui::SetNextItemWidth(-80);
  ImGui::InputTextWithHint("##saveas", "save as ...toml", &ui.save_as_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(!v.loaded || ui.save_as_path.empty());
  if (ImGui::Button("Save as")) cmds->push(studio::SaveProject{ui.save_as_path});
  ImGui::EndDisabled();
  if (!v.recent.empty()) {
    ImGui::TextDisabled("recent");
    for (const auto& r : v.recent)
      if (ImGui::Selectable(r.c_str())) cmds->push(studio::OpenProject{r});
  }
}

void ProjectMenu(const studio::ProjectView& v, Commands* cmds) {
  if (!ImGui::BeginMenu("Project")) return;
  if (ImGui::MenuItem("New")) cmds->push(studio::NewProject{});
  if (ImGui::BeginMenu("Open recent", !v.recent.empty())) {
    for (const auto& r : v.recent)
      if (ImGui::MenuItem(r.c_str())) cmds->push(studio::OpenProject{r});
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S", false, v.loaded && !v.file.empty()))
    cmds->push(studio::SaveProject{""});
  ImGui::EndMenu();
}

}  // namespace grove::panels
