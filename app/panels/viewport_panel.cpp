// Viewport: the scene through the shared renderer (the app renders it into a texture at the
// size this panel asks for), orbit/pan/zoom with the mouse, follow camera, style, overlays,
// and the simulation transport (play/pause/step/reset, speed).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/panels/panels.h"
#include "render/camera.h"

namespace grove::panels {
namespace {

void Toggle(const char* label, bool* v, const char* overlay, Commands* cmds) {
  if (ImGui::Checkbox(label, v)) cmds->push(studio::ViewOverlay{overlay, *v});
}

// SameLine when an item `w` wide still fits on this row, else a new row: the toolbar wraps
// instead of running past the window's edge at small sizes.
void Next(float w) { SameLineIfFits(w); }
float CheckW(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}
float ButtonW(const char* label) { return ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x; }

// The info overlay (top left of the image) and the fall banner (top centre): drawn over
// the blitted image with a dark backing so they read on the floor and the sky alike.
void Overlay(const studio::PreviewView& sim, const studio::InspectView& in, const UiFrameTimes& fr,
             ViewportUi& ui, ImVec2 a, ImVec2 b) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float lh = ImGui::GetTextLineHeightWithSpacing();
  if (ui.info) {
    char lines[9][200];
    int n = 0;
    std::snprintf(lines[n++], 200, "sim t %.2f s   %.2fx real time", sim.sim_time, sim.realtime_measured);
    std::snprintf(lines[n++], 200, "UI %.0f fps   viewport %.0f/s, %.0f ms (%dx%d%s)", fr.fps, ui.images_per_second,
                  ui.render_ms, ui.tex_width, ui.tex_height, ui.interactive ? " interactive" : "");
    if (ui.timings) {
      // Each part's time: the UI frame, then the viewport image on its own thread.
      std::snprintf(lines[n++], 200, " UI ms: layout %.1f upload %.1f draw %.1f swap %.1f idle %.1f", fr.layout_ms,
                    fr.upload_ms, fr.draw_ms, fr.swap_ms, fr.idle_ms);
      const auto& p = ui.parts;
      std::snprintf(lines[n++], 200, " image ms: scene %.1f shadow %.1f draw %.1f msaa %.1f read %.1f", p.scene,
                    p.shadow, p.draw, p.resolve, p.read_back);
    }
    if (sim.on)
      std::snprintf(lines[n++], 200, "planner %.0f ms/plan   %.0f rollouts/s   best cost %.3g", sim.planner_ms,
                    sim.rollouts_per_second, sim.best_cost.empty() ? 0.0 : double(sim.best_cost.last()));
    if (sim.assist_on)
      std::snprintf(lines[n++], 200, "upright assist %.1f%% of m g h (max %.1f%%)", 100 * sim.assist_share_mean,
                    100 * sim.assist_share_max);
    if (in.no_fall_checked)
      std::snprintf(lines[n++], 200, "no_fall so far: %s", in.no_fall_pass ? "PASS" : "FAIL");
    float w = 0;
    for (int i = 0; i < n; ++i) w = std::max(w, ImGui::CalcTextSize(lines[i]).x);
    // For the layout check: the overlay's text against the image it is drawn on.
    ui.overlay_w = w + 12;
    ui.overlay_avail_w = b.x - a.x;
    const ImVec2 p(a.x + 6, a.y + 6);
    dl->AddRectFilled(ImVec2(p.x - 4, p.y - 3), ImVec2(p.x + w + 4, p.y + n * lh), IM_COL32(0, 0, 0, 150), 3.0f);
    for (int i = 0; i < n; ++i) {
      const bool fail = std::strncmp(lines[i], "no_fall so far: FAIL", 20) == 0;
      dl->AddText(ImVec2(p.x, p.y + i * lh), fail ? IM_COL32(255, 120, 100, 255) : IM_COL32(235, 235, 235, 255),
                  lines[i]);
    }
  }
  if (!in.up) {
    // The report's no-fall rule says down; louder when the reward still pays for it.
    std::string msg = in.down_but_rewarded
                          ? "ON THE FLOOR while the reward reads " + std::to_string(in.reward).substr(0, 4) +
                                ": the reward pays for a fall"
                          : "the character is down";
    if (!in.up_detail.empty()) msg += "\n" + in.up_detail;
    const float wrap = std::max(100.0f, (b.x - a.x) * 0.6f);
    const ImVec2 ts = ImGui::CalcTextSize(msg.c_str(), nullptr, false, wrap);
    const ImVec2 p((a.x + b.x - ts.x) * 0.5f, a.y + 8);
    dl->AddRectFilled(ImVec2(p.x - 8, p.y - 4), ImVec2(p.x + ts.x + 8, p.y + ts.y + 4),
                      in.down_but_rewarded ? IM_COL32(170, 30, 25, 220) : IM_COL32(150, 90, 20, 210), 4.0f);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), p, IM_COL32(255, 255, 255, 255), msg.c_str(), nullptr, wrap);
  }
}

}  // namespace

void ViewportPanel(const studio::ViewportView& view, const studio::PreviewView& sim,
                   const studio::InspectView& inspect, const UiFrameTimes& frame, ViewportUi& ui, Commands* cmds) {
  // ---- toolbar (wraps to a second row when narrow) ----
  int style = ui.style == "studio" ? 1 : 0;
  if (ImGui::RadioButton("sim", &style, 0)) cmds->push(studio::ViewStyle{"sim"});
  Next(CheckW("studio"));
  if (ImGui::RadioButton("studio", &style, 1)) cmds->push(studio::ViewStyle{"studio"});
  // The overlays in one menu (the toolbar stays one or two rows).
  Next(ButtonW("overlays"));
  if (ImGui::Button("overlays")) ImGui::OpenPopup("##overlays");
  if (ImGui::BeginPopup("##overlays")) {
    Toggle("skeleton", &ui.skeleton, "skeleton", cmds);
    Toggle("floor contacts (the no-fall rule's probes)", &ui.contacts, "contacts", cmds);
    Toggle("contact points and forces", &ui.forces, "forces", cmds);
    Toggle("centre of mass", &ui.com, "com", cmds);
    Toggle("support polygon", &ui.support, "support", cmds);
    ImGui::Separator();
    Toggle("info", &ui.info, "info", cmds);
    Toggle("frame times by part", &ui.timings, "timings", cmds);
    ImGui::EndPopup();
  }
  Next(90);
  ImGui::SetNextItemWidth(90);
  if (ImGui::BeginCombo("##camera", ui.camera.c_str())) {
    std::vector<std::string> names{"free", "track"};
    if (view.spec) names = render::camera_names(*view.spec);
    for (const auto& n : names)
      if (n != "ring:N" && ImGui::Selectable(n.c_str(), n == ui.camera)) cmds->push(studio::ViewCamera{n});
    ImGui::EndCombo();
  }
  // transport
  Next(ButtonW("Pause"));
  if (ImGui::Button(sim.playing ? "Pause" : "Play"))
    cmds->push(studio::SimControl{sim.playing ? studio::SimControl::Pause : studio::SimControl::Play});
  Next(ButtonW("Step"));
  if (ImGui::Button("Step")) cmds->push(studio::SimControl{studio::SimControl::Step});
  Next(ButtonW("Reset"));
  if (ImGui::Button("Reset")) cmds->push(studio::SimControl{studio::SimControl::Reset});
  float speed = static_cast<float>(sim.sim_speed);
  Next(110 + CheckW("speed"));
  ImGui::SetNextItemWidth(110);
  if (ImGui::DragFloat("speed", &speed, 0.01f, 0.1f, 4.0f, "%.2fx", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic))
    cmds->push(studio::SimSpeed{speed});
  char src[64];
  std::snprintf(src, sizeof src, "showing: %s", view.source.c_str());
  Next(ImGui::CalcTextSize(src).x);
  ImGui::TextDisabled("%s", src);

  // ---- image ----
  ui.image_w = 0;
  ImVec2 avail = ImGui::GetContentRegionAvail();
  ui.want_width = std::max(2, static_cast<int>(avail.x) & ~1);
  ui.want_height = std::max(2, static_cast<int>(avail.y) & ~1);
  if (!view.model_error.empty() && !view.spec) {
    Unavailable(view.model_error);
    return;
  }
  if (!ui.render_status.empty()) {
    Unavailable(ui.render_status);
    return;
  }
  if (!ui.texture) {
    ImGui::TextDisabled(view.spec ? "rendering..." : "no model: open a project");
    return;
  }
  // The display size; the texture may be smaller (rendered at a lower resolution while moving).
  ImVec2 size(static_cast<float>(ui.want_width), static_cast<float>(ui.want_height));
  if (ui.blit) {
    // The app copies the image here under the UI; this only reserves the space (and gets
    // the hover for the mouse).
    ImVec2 p = ImGui::GetCursorScreenPos();
    ui.image_x = p.x;
    ui.image_y = p.y;
    ui.image_w = size.x;
    ui.image_h = size.y;
    ImGui::InvisibleButton("##viewport_image", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
  } else {
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(ui.texture)), size,
                 ImVec2(0, ui.flip_v ? 1.0f : 0.0f), ImVec2(1, ui.flip_v ? 0.0f : 1.0f));
  }
  Overlay(sim, inspect, frame, ui, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (!ImGui::IsItemHovered() && !ImGui::IsItemActive()) return;
  // ---- mouse: orbit (left), pan (right / middle), zoom (wheel) ----
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) || ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
      ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || io.MouseWheel != 0.0f) {
    if (ui.camera != "free") cmds->push(studio::ViewCamera{"free"});
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    ui.yaw_deg -= io.MouseDelta.x * 0.4f;
    ui.pitch_deg = std::clamp(ui.pitch_deg + io.MouseDelta.y * 0.3f, -85.0f, 85.0f);
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    float d = ui.distance > 0 ? ui.distance : 3.0f;
    float s = d * 0.0015f;
    float yaw = ui.yaw_deg * 3.14159265f / 180.0f;
    // Screen right = (-sin yaw, cos yaw, 0) for an eye on +x rotated by yaw; screen up ~ z.
    ui.target[0] += s * io.MouseDelta.x * std::sin(yaw);
    ui.target[1] -= s * io.MouseDelta.x * std::cos(yaw);
    ui.target[2] += s * io.MouseDelta.y;
    ui.target_set = true;
  }
  if (io.MouseWheel != 0.0f) {
    float d = ui.distance > 0 ? ui.distance : 3.0f;
    ui.distance = std::clamp(d * std::pow(0.9f, io.MouseWheel), 0.3f, 50.0f);
  }
}

}  // namespace grove::panels
