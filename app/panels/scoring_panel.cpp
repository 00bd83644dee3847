// Scoring: which scorer is active, its score over time, and "compare styles" (the same pose
// rendered sim and studio, side by side with their scores). Says which model is missing
// when a scorer cannot run.
#include <imgui.h>

#include "app/panels/panels.h"

namespace grove::panels {

void ScoringPanel(const studio::ScoringView& v, const ScoringUi& ui, Commands* cmds) {
  ImGui::Text("scorer: %s", v.scorer.c_str());
  Unavailable(v.unavailable);
  PlotRing("score", v.score, 40.0f);
  if (ImGui::Button("Compare styles")) cmds->push(studio::CompareStyles{});
  for (size_t i = 0; i < v.compare.size() && i < 2; ++i) {
    const auto& f = v.compare[i];
    if (i) ImGui::SameLine();
    ImGui::BeginGroup();
    if (ui.textures[i] && f.width > 0) {
      float h = 150.0f, w = h * f.width / static_cast<float>(f.height);
      ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(ui.textures[i])), ImVec2(w, h));
    }
    if (f.scored) ImGui::Text("%s: %.3f", f.style.c_str(), f.score);
    else ImGui::Text("%s: not scored", f.style.c_str());
    ImGui::EndGroup();
  }
}

}  // namespace grove::panels
