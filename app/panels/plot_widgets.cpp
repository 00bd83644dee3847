#include <imgui.h>

#include <cstdio>

#include "app/panels/panels.h"

namespace grove::panels {

void PlotRing(const char* label, const studio::Ring& ring, float height, const char* unit) {
  char overlay[96];
  if (ring.empty()) {
    std::snprintf(overlay, sizeof overlay, "no data yet");
  } else {
    std::snprintf(overlay, sizeof overlay, "%.3f%s  [%.2f, %.2f]", ring.last(), unit, ring.min(),
                  ring.max());
  }
  float lo = ring.min(), hi = ring.max();
  if (hi - lo < 1e-6f) {
    lo -= 0.5f;
    hi += 0.5f;
  }
  ImGui::PlotLines(label, ring.data(), static_cast<int>(ring.size()), ring.offset(), overlay, lo, hi,
                   ImVec2(-120.0f, height));
}

bool Unavailable(const std::string& why) {
  if (why.empty()) return false;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.65f, 0.3f, 1.0f));
  ImGui::TextWrapped("%s", why.c_str());
  ImGui::PopStyleColor();
  return true;
}

}  // namespace grove::panels
