#include "app/studio/ui/layout_check.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <nlohmann/json.hpp>

namespace grove::studio {

LayoutReport check_layout(int width, int height) {
  nlohmann::json windows = nlohmann::json::array(), clipped = nlohmann::json::array();
  ImGuiContext& g = *ImGui::GetCurrentContext();
  for (ImGuiWindow* w : g.Windows) {
    if (!w->WasActive && !w->Active) continue;
    if (w->Hidden || (w->Flags & ImGuiWindowFlags_Tooltip)) continue;
    const std::string name = w->Name;
    if (name.rfind("Debug##", 0) == 0) continue;
    // A multi-line text box is a child window that scrolls its own text (ImGui gives it
    // NoMove): what it holds is being edited, not laid out.
    if ((w->Flags & ImGuiWindowFlags_ChildWindow) && (w->Flags & ImGuiWindowFlags_NoMove)) continue;
    // This frame's content extent (DC survives until the window's next Begin).
    const float content_w = w->DC.CursorMaxPos.x - w->DC.CursorStartPos.x;
    const float content_h = w->DC.CursorMaxPos.y - w->DC.CursorStartPos.y;
    // Content is drawn up to the window's inner clip rectangle (half the padding past the
    // work area): anything beyond it is cut.
    const float avail_w = w->InnerClipRect.Max.x - w->DC.CursorStartPos.x;
    const bool scroll_x = w->ScrollbarX;
    const bool cut = !scroll_x && content_w > avail_w + 1.0f;
    windows.push_back({{"name", name},
                       {"x", w->Pos.x}, {"y", w->Pos.y}, {"w", w->Size.x}, {"h", w->Size.y},
                       {"content_w", content_w}, {"avail_w", avail_w}, {"content_h", content_h},
                       {"scrolls_y", w->ScrollbarY}, {"clipped", cut}});
    if (cut) clipped.push_back(name);
  }
  LayoutReport r;
  r.clipped = static_cast<int>(clipped.size());
  r.json = nlohmann::json{{"width", width}, {"height", height}, {"windows", windows}, {"clipped", clipped}}.dump(1);
  return r;
}

}  // namespace grove::studio
