// Instruction: what the character should do, who writes the reward (offline author or an
// OpenAI-compatible LLM endpoint), and the history of instructions and programs.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/panels/panels.h"

namespace grove::panels {

void InstructionPanel(const studio::InstructionView& v, const studio::ProjectView& project,
                      InstructionUi& ui, Commands* cmds) {
  // The box follows the session: a new project, a script's `instruction`, a clicked
  // suggestion — whenever the view's instruction changes and the user is not typing in it.
  if (!ui.synced || ui.synced_file != project.file) {
    ui.base_url = v.base_url;
    ui.model = v.model;
    ui.key_env = v.key_env;
    ui.synced = true;
    ui.synced_file = project.file;
    ui.seen_instruction = v.instruction + "\x01";  // force the copy below
    ui.seen_author = v.author + "\x01";
  }
  if (v.instruction != ui.seen_instruction && !ui.editing) {
    ui.text = v.instruction;
    ui.seen_instruction = v.instruction;
  }
  if (v.author != ui.seen_author) {
    ui.author = v.author;
    ui.seen_author = v.author;
  }
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextMultiline("##instruction", &ui.text, ImVec2(-1, 48));
  ui.editing = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit()) cmds->push(studio::SetInstruction{ui.text});

  int kind = ui.author == "llm" ? 1 : 0;
  bool changed = ImGui::RadioButton("offline", &kind, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("LLM", &kind, 1);
  if (changed) {
    ui.author = kind ? "llm" : "offline";
    studio::SetAuthor a;
    a.kind = ui.author;
    a.kind_only = true;
    cmds->push(a);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(v.authoring || !project.loaded);
  if (ImGui::Button(v.authoring ? "authoring..." : "Author reward")) {
    if (ui.text != v.instruction) cmds->push(studio::SetInstruction{ui.text});
    cmds->push(studio::Author{});
  }
  ImGui::EndDisabled();

  if (kind == 1 && ImGui::TreeNodeEx("LLM endpoint", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool edit = false;
    ImGui::SetNextItemWidth(-90);
    ImGui::InputText("base URL", &ui.base_url);
    edit |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SetNextItemWidth(-90);
    ImGui::InputText("model", &ui.model);
    edit |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SetNextItemWidth(-90);
    // Only the variable's NAME: the key is read from the environment by the author.
    ImGui::InputText("key env var", &ui.key_env);
    edit |= ImGui::IsItemDeactivatedAfterEdit();
    if (edit) cmds->push(studio::SetAuthor{"llm", ui.base_url, ui.model, ui.key_env, false});
    if (ImGui::Button("Test connection")) {
      cmds->push(studio::SetAuthor{"llm", ui.base_url, ui.model, ui.key_env, false});
      cmds->push(studio::TestConnection{});
    }
    if (!v.connection.empty()) ImGui::TextWrapped("%s", v.connection.c_str());
    ImGui::TreePop();
  }
  Unavailable(v.unavailable);
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());
  // A refusal's suggestions: one click puts the phrasing in the box and authors it.
  // Chips wrap to the panel's width (the panel grows to show them all).
  if (!v.suggestions.empty()) {
    ImGui::TextUnformatted("Try:");
    for (size_t i = 0; i < v.suggestions.size(); ++i) {
      ImGui::PushID(static_cast<int>(1000 + i));
      const float w = ImGui::CalcTextSize(v.suggestions[i].c_str()).x + 2 * ImGui::GetStyle().FramePadding.x;
      SameLineIfFits(w);
      if (ImGui::SmallButton(v.suggestions[i].c_str())) {
        ui.text = v.suggestions[i];
        cmds->push(studio::SetInstruction{ui.text});
        cmds->push(studio::Author{});
      }
      ImGui::PopID();
    }
  }
  if (!v.history.empty() && ImGui::TreeNode("History")) {
    for (size_t i = v.history.size(); i-- > 0;) {
      const auto& h = v.history[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::Bullet();
      ImGui::TextWrapped("%s  (%s: %s)", h.instruction.c_str(), h.author.c_str(), h.outcome.c_str());
      if (!h.source.empty()) {
        ImGui::SameLine();
        if (ImGui::SmallButton("use")) cmds->push(studio::SetProgram{h.source});
      }
      ImGui::PopID();
    }
    ImGui::TreePop();
  }
  ui.content_h = ImGui::GetCursorPosY();
}

}  // namespace grove::panels
