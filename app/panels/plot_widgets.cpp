#include <imgui.h>

#include <cfloat>
#include <cstdio>

#include "app/panels/panels.h"

namespace grove::panels {

void PlotRing(const char* label, const studio::Ring& ring, float height, const char* unit) {
  // The name and the current value go in the overlay, so the plot can use the full width.
  char overlay[160];
  if (ring.empty()) {
    std::snprintf(overlay, sizeof overlay, "%s: no data yet", label);
  } else {
    std::snprintf(overlay, sizeof overlay, "%s %.3f%s  [%.2f, %.2f]", label, ring.last(), unit, ring.min(),
                  ring.max());
  }
  ImGui::PushID(label);
  float lo = ring.min(), hi = ring.max();
  if (hi - lo < 1e-6f) {
    lo -= 0.5f;
    hi += 0.5f;
  }
  // ImGui 1.86 PlotLines takes no negative widths: stretch through the item width instead.
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::PlotLines("##plot", ring.data(), static_cast<int>(ring.size()), ring.offset(), overlay, lo, hi,
                   ImVec2(0.0f, height));
  ImGui::PopID();
}

void SameLineIfFits(float width) {
  // Decided before SameLine: a SameLine followed by a NewLine would count the spacing as
  // content past the last item (and past the window's edge).
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  if (x + width <= right) ImGui::SameLine();
}

bool Unavailable(const std::string& why) {
  if (why.empty()) return false;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.65f, 0.3f, 1.0f));
  ImGui::TextWrapped("%s", why.c_str());
  ImGui::PopStyleColor();
  return true;
}

}  // namespace grove::panels
