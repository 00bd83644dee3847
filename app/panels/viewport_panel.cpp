// Viewport: the scene through the shared renderer (the app renders it into a texture at the
// size this panel asks for), orbit/pan/zoom with the mouse, follow camera, style, overlays,
// and the simulation transport (play/pause/step/reset, speed).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "app/panels/panels.h"
#include "render/camera.h"

namespace grove::panels {
namespace {

void Toggle(const char* label, bool* v, const char* overlay, Commands* cmds) {
  if (ImGui::Checkbox(label, v)) cmds->push(studio::ViewOverlay{overlay, *v});
}

}  // namespace

void ViewportPanel(const studio::ViewportView& view, const studio::PreviewView& sim, ViewportUi& ui,
                   Commands* cmds) {
  // ---- toolbar ----
  int style = ui.style == "studio" ? 1 : 0;
  if (ImGui::RadioButton("sim", &style, 0)) cmds->push(studio::ViewStyle{"sim"});
  ImGui::SameLine();
  if (ImGui::RadioButton("studio", &style, 1)) cmds->push(studio::ViewStyle{"studio"});
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  Toggle("skeleton", &ui.skeleton, "skeleton", cmds);
  ImGui::SameLine();
  Toggle("contacts", &ui.contacts, "contacts", cmds);
  ImGui::SameLine();
  Toggle("COM", &ui.com, "com", cmds);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  if (ImGui::BeginCombo("##camera", ui.camera.c_str())) {
    std::vector<std::string> names{"free", "track"};
    if (view.spec) names = render::camera_names(*view.spec);
    for (const auto& n : names)
      if (n != "ring:N" && ImGui::Selectable(n.c_str(), n == ui.camera)) cmds->push(studio::ViewCamera{n});
    ImGui::EndCombo();
  }
  // transport
  if (ImGui::Button(sim.playing ? "Pause" : "Play"))
    cmds->push(studio::SimControl{sim.playing ? studio::SimControl::Pause : studio::SimControl::Play});
  ImGui::SameLine();
  if (ImGui::Button("Step")) cmds->push(studio::SimControl{studio::SimControl::Step});
  ImGui::SameLine();
  if (ImGui::Button("Reset")) cmds->push(studio::SimControl{studio::SimControl::Reset});
  ImGui::SameLine();
  float speed = static_cast<float>(sim.sim_speed);
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    cmds->push(studio::SimSpeed{speed});
  ImGui::SameLine();
  ImGui::TextDisabled("%s  t=%.2f s  %.1f ms", view.source.c_str(), sim.sim_time, ui.render_ms);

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
  ImVec2 size(static_cast<float>(ui.tex_width), static_cast<float>(ui.tex_height));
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
