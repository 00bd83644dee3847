#include "app/studio/ui/studio_app.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/panels/panels.h"
#include "app/studio/core/commands.h"
#include "app/studio/parts/controller.h"
#include "app/studio/core/frame_stats.h"
#include "app/studio/core/script.h"
#include "app/studio/ui/layout_check.h"
#include "app/studio/ui/viewport_renderer.h"
#include "render/image_io.h"

namespace grove::studio {
namespace {

using Clock = std::chrono::steady_clock;

// Everything the panels keep between frames.
struct UiState {
  panels::ViewportUi viewport;
  panels::InstructionUi instruction;
  panels::RewardUi reward;
  panels::TrainingUi training;
  panels::PreviewUi preview;
  panels::JointsUi joints;
  panels::ScoringUi scoring;
  panels::ExportUi exports;
  panels::ProjectUi project;
  panels::LogUi log;
  panels::UiFrameTimes frame;  // the UI's frame rate and parts (smoothed), for the info overlay
  std::string select_tab;    // a script's `panel NAME`: selected on the next frame
  float preview_h = 0.0f;    // the Preview panel's content height last frame
};

// ImGuiTabItemFlags_SetSelected for the tab a script asked for (once).
ImGuiTabItemFlags Tab(UiState& ui, const char* name) {
  if (ui.select_tab != name) return 0;
  ui.select_tab.clear();
  return ImGuiTabItemFlags_SetSelected;
}

// Fixed layout (no ini file), proportional to the window: left column instruction + reward,
// centre viewport over the log, right column preview (with the planner), a tab window for
// training / joints, and one for scoring / export / project. The instruction and preview
// windows take the height their content had last frame (a refusal's suggestions, the
// planner plot), within bounds.
void Layout(int w, int h, const StudioState& st, UiState& ui, Commands& cmds) {
  const float menu = ImGui::GetFrameHeight();
  const float side = std::clamp(w * 0.28f, 340.0f, 560.0f);
  const float left = side, right = side;
  const float logh = std::clamp(h * 0.2f, 110.0f, 240.0f);
  const float cw = w - left - right;
  const float body = h - menu;
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
  const float pad = ImGui::GetStyle().WindowPadding.y;
  auto place = [&](float x, float y, float ww, float hh) {
    ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(ww, hh), ImGuiCond_Always);
  };
  if (ImGui::BeginMainMenuBar()) {
    panels::ProjectMenu(st.project, &cmds);
    ImGui::TextDisabled("  %s%s", st.project.loaded ? st.project.name.c_str() : "no project",
                        st.project.dirty ? " *" : "");
    if (st.busy) ImGui::TextDisabled("  working...");
    ImGui::EndMainMenuBar();
  }
  const float instr_h = std::clamp(ui.instruction.content_h + pad, 150.0f, body * 0.5f);
  place(0, menu, left, instr_h);
  if (ImGui::Begin("Instruction", nullptr, fixed))
    panels::InstructionPanel(st.instruction, st.project, ui.instruction, &cmds);
  ImGui::End();
  place(0, menu + instr_h, left, body - instr_h);
  if (ImGui::Begin("Reward", nullptr, fixed)) panels::RewardPanel(st.reward, ui.reward, &cmds);
  ImGui::End();

  place(left, menu, cw, body - logh);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  // No background: the viewport image is blitted under the UI (ViewportRenderer::blit).
  if (ImGui::Begin("Viewport", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBackground))
    panels::ViewportPanel(st.viewport, st.preview, st.inspect, ui.frame, ui.viewport, &cmds);
  ImGui::End();
  ImGui::PopStyleVar();
  place(left, h - logh, cw, logh);
  if (ImGui::Begin("Log", nullptr, fixed)) panels::LogPanel(st.log, ui.log);
  ImGui::End();

  const float tools_h = std::clamp(body * 0.3f, 190.0f, 360.0f);
  const float prev_h = std::clamp(ui.preview_h + pad, 130.0f, body * 0.42f);
  place(w - right, menu, right, prev_h);
  if (ImGui::Begin("Preview", nullptr, fixed)) {
    panels::PreviewPanel(st.preview, ui.preview, &cmds);
    ui.preview_h = ImGui::GetCursorPosY();
  }
  ImGui::End();
  place(w - right, menu + prev_h, right, body - prev_h - tools_h);
  if (ImGui::Begin("Inspect", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
    if (ImGui::BeginTabBar("inspect")) {
      if (ImGui::BeginTabItem("Training", nullptr, Tab(ui, "training"))) {
        panels::TrainingPanel(st.training, ui.training, &cmds);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Joints", nullptr, Tab(ui, "joints"))) {
        panels::JointsPanel(st.inspect, ui.joints);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();
  place(w - right, h - tools_h, right, tools_h);
  if (ImGui::Begin("Tools", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
    if (ImGui::BeginTabBar("tools")) {
      if (ImGui::BeginTabItem("Scoring", nullptr, Tab(ui, "scoring"))) {
        panels::ScoringPanel(st.scoring, ui.scoring, &cmds);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Export", nullptr, Tab(ui, "export"))) {
        panels::ExportPanel(st.exports, ui.exports, &cmds);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Project", nullptr, Tab(ui, "project"))) {
        panels::ProjectPanel(st.project, ui.project, &cmds);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();
}

// Uploads the compare-styles frames when they change.
void UploadCompare(const render::GlApi& gl, const ScoringView& v, panels::ScoringUi& ui) {
  if (ui.uploaded_version == v.compare_version) return;
  for (size_t i = 0; i < 2; ++i) {
    if (i >= v.compare.size() || v.compare[i].rgb.empty()) continue;
    const auto& f = v.compare[i];
    if (!ui.textures[i]) gl.GenTextures(1, &ui.textures[i]);
    gl.BindTexture(GL_TEXTURE_2D, ui.textures[i]);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, f.width, f.height, 0, GL_RGB, GL_UNSIGNED_BYTE, f.rgb.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }
  ui.uploaded_version = v.compare_version;
}

}  // namespace

int run_studio(const AppOptions& opt) {
  // Parse the script first: a bad line fails before any window opens.
  std::optional<ScriptRunner> script;
  if (!opt.script.empty()) {
    try {
      script.emplace(load_script(opt.script), opt.script);
    } catch (const ScriptError& e) {
      std::cerr << "grove-studio: " << e.what() << "\n";
      return 2;
    }
  }
  std::string settings_path = opt.settings_path.empty() ? default_settings_path() : opt.settings_path;
  std::string settings_warning;
  ControllerOptions copt;
  copt.settings = load_settings(settings_path, &settings_warning);
  copt.settings_path = settings_path;
  copt.echo_log = script.has_value();

  std::unique_ptr<Window> window;
  try {
    window = std::make_unique<Window>(opt.window);
  } catch (const std::exception& e) {
    std::cerr << "grove-studio: " << e.what() << "\n";
    return 4;
  }
  Controller controller(copt);
  if (!settings_warning.empty()) controller.log(Level::Warning, settings_warning);
  controller.log(Level::Info, "GL: " + window->gl_renderer());
  ViewportRenderer viewport(window->gl());
  Commands cmds;
  if (!opt.project.empty()) cmds.push(OpenProject{opt.project});

  UiState ui;
  StudioState st;
  FrameStats stats;
  Acks acks;
  std::optional<Screenshot> pending_shot;
  uint64_t pending_shot_seq = 0;
  std::optional<LayoutCheck> pending_layout;
  uint64_t pending_layout_seq = 0;
  size_t failures_logged = 0;
  bool quitting = false;
  bool stop_sent = false;  // the training stop (with checkpoint) asked for on quit
  Clock::time_point quit_started;
  int exit_code = 0;
  const auto t0 = Clock::now();
  auto last = t0;
  double last_cpu = thread_cpu_seconds();
  int frame = 0;

  // Smoothed per-part times of the UI frame (ms) for the overlay.
  auto smooth = [](double& avg, double v) { avg = avg > 0 ? 0.9 * avg + 0.1 * v : v; };
  auto ms_since = [](Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); };
  while (true) {
    const auto frame_start = Clock::now();
    window->begin_frame();
    controller.copy_state(st);
    acks.controller_done = st.done_seq;
    if (st.failed_seq > acks.failed_seq) {
      acks.failed_seq = st.failed_seq;
      acks.failed_reason = st.failed_reason;
    }
    double now = std::chrono::duration<double>(Clock::now() - t0).count();
    if (script && !quitting) {
      auto s = script->step(st, acks, cmds, now);
      for (const auto& note : script->take_notes()) controller.log(Level::Info, note);
      if (s == ScriptRunner::Status::Failed) {
        std::cerr << "grove-studio: " << script->error() << "\n";
        controller.log(Level::Error, script->error());
        exit_code = 1;
        quitting = true;
        quit_started = Clock::now();
      }
      // `on-error continue`: each failure logged once as it happens; the exit code says so.
      for (; failures_logged < script->failures().size(); ++failures_logged) {
        controller.log(Level::Error, "failed (continuing): " + script->failures()[failures_logged]);
        std::cerr << "grove-studio: " << script->failures()[failures_logged] << "\n";
        exit_code = 1;
      }
    }
    // Route commands: window-side ones here, the rest to the controller.
    for (auto& q : cmds.drain()) {
      if (!is_window_command(q.command)) {
        controller.submit(std::move(q));
        continue;
      }
      if (auto* c = std::get_if<LayoutCheck>(&q.command)) {
        pending_layout = *c;  // checked after this frame's windows are submitted
        pending_layout_seq = q.seq;
        continue;
      }
      if (auto* s = std::get_if<Screenshot>(&q.command)) {
        pending_shot = *s;  // taken after this frame is drawn
        pending_shot_seq = q.seq;
        continue;
      }
      if (auto* v = std::get_if<ViewStyle>(&q.command)) ui.viewport.style = v->style;
      if (auto* v = std::get_if<ViewOverlay>(&q.command)) {
        if (v->name == "skeleton") ui.viewport.skeleton = v->on;
        if (v->name == "contacts") ui.viewport.contacts = v->on;
        if (v->name == "com") ui.viewport.com = v->on;
        if (v->name == "forces") ui.viewport.forces = v->on;
        if (v->name == "support") ui.viewport.support = v->on;
        if (v->name == "info") ui.viewport.info = v->on;
        if (v->name == "timings") ui.viewport.timings = v->on;
      }
      if (auto* v = std::get_if<ViewCamera>(&q.command)) ui.viewport.camera = v->name;
      if (auto* v = std::get_if<ShowPanel>(&q.command)) ui.select_tab = v->name;
      if (std::holds_alternative<MeasureFrames>(q.command)) {
        stats = FrameStats(0);
        viewport.reset_stats();
        controller.log(Level::Info, "frame statistics restarted");
      }
      if (std::holds_alternative<Quit>(q.command) && !quitting) {
        quitting = true;
        quit_started = Clock::now();
      }
      acks.window_done = q.seq;
    }
    // Closing the window while training: stop the run (it writes a checkpoint), keep
    // drawing until it has, then exit.
    if (window->should_close() && !quitting) {
      quitting = true;
      quit_started = Clock::now();
    }
    if (quitting) window->cancel_close();
    if (quitting && st.training.running() && !stop_sent) {
      cmds.push(TrainControl{TrainControl::Stop, true});
      stop_sent = true;
    }

    Layout(window->width(), window->height(), st, ui, cmds);
    if (pending_layout) {
      const LayoutReport r = check_layout(window->width(), window->height());
      // With what the widgets show (tests compare them with the session).
      nlohmann::json j = nlohmann::json::parse(r.json);
      // The viewport's info overlay is drawn over the image, not laid out by ImGui: its own
      // line in the check, clipped when its text is wider than the image.
      const auto& vpu = ui.viewport;
      const bool overlay_cut = vpu.info && vpu.overlay_avail_w > 0 && vpu.overlay_w > vpu.overlay_avail_w;
      j["viewport_overlay"] = {{"w", vpu.overlay_w}, {"avail_w", vpu.overlay_avail_w}, {"clipped", overlay_cut}};
      if (overlay_cut) j["clipped"].push_back("Viewport overlay");
      j["widgets"] = {{"instruction_box", ui.instruction.text},
                      {"training",
                       {{"solver", st.training.solver},
                        {"iterations", ui.training.iterations},
                        {"num_envs", ui.training.num_envs},
                        {"learning_rate", ui.training.learning_rate},
                        {"steps_per_iteration", ui.training.steps_per_iteration}}}};
      std::ofstream out(pending_layout->path);
      out << j.dump(1) << "\n";
      if (!out) {
        acks.failed_seq = pending_layout_seq;
        acks.failed_reason = "cannot write " + pending_layout->path;
      }
      const size_t clipped = j["clipped"].size();
      controller.log(clipped ? Level::Warning : Level::Info,
                     "layout check " + pending_layout->path + ": " + std::to_string(clipped) +
                         " window(s) with clipped content at " + std::to_string(window->width()) + "x" +
                         std::to_string(window->height()));
      acks.window_done = pending_layout_seq;
      pending_layout.reset();
    }
    if (quitting && st.training.running()) {
      ImGui::SetNextWindowPos(ImVec2(window->width() * 0.5f, window->height() * 0.5f), ImGuiCond_Always,
                              ImVec2(0.5f, 0.5f));
      ImGui::Begin("Closing", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
      ImGui::Text("Stopping training and writing a checkpoint...");
      ImGui::End();
    }
    smooth(ui.frame.layout_ms, ms_since(frame_start));
    auto part = Clock::now();
    viewport.render(st.viewport, ui.viewport);
    UploadCompare(window->gl(), st.scoring, ui.scoring);
    smooth(ui.frame.upload_ms, ms_since(part));
    part = Clock::now();
    const int fb_h = window->height();
    window->end_frame([&] { viewport.blit(ui.viewport, fb_h); });
    if (pending_shot) {
      int w = 0, h = 0;
      reward::Image img;
      img.rgb = window->read_back_buffer(&w, &h);
      img.width = w;
      img.height = h;
      try {
        render::write_png(pending_shot->path, img);
        controller.log(Level::Info, "screenshot " + pending_shot->path);
      } catch (const std::exception& e) {
        acks.failed_seq = pending_shot_seq;
        acks.failed_reason = e.what();
        controller.log(Level::Error, std::string("screenshot: ") + e.what());
      }
      acks.window_done = pending_shot_seq;
      pending_shot.reset();
    }
    smooth(ui.frame.draw_ms, ms_since(part));
    part = Clock::now();
    window->swap();
    smooth(ui.frame.swap_ms, ms_since(part));
    // The frame cap: a UI that redraws faster than the display only takes cores from the
    // viewport's renderer and the planner.
    part = Clock::now();
    if (opt.max_fps > 0) std::this_thread::sleep_until(last + std::chrono::duration_cast<Clock::duration>(
                                                                  std::chrono::duration<double>(1.0 / opt.max_fps)));
    smooth(ui.frame.idle_ms, ms_since(part));

    auto t = Clock::now();
    double cpu = thread_cpu_seconds();
    const double dt = std::chrono::duration<double>(t - last).count();
    stats.add(dt, cpu - last_cpu);
    if (dt > 0) ui.frame.fps = ui.frame.fps > 0 ? 0.9 * ui.frame.fps + 0.1 / dt : 1.0 / dt;
    last = t;
    last_cpu = cpu;
    ++frame;
    if (opt.frames > 0 && frame >= opt.frames && !quitting) {
      quitting = true;
      quit_started = t;
    }
    if (quitting) {
      bool training = st.training.running();
      double waited = std::chrono::duration<double>(t - quit_started).count();
      if (!training || waited > 120.0) break;
    }
  }
  if (!opt.report.empty()) {
    nlohmann::json j = nlohmann::json::parse(report_json(stats.summary(), window->width(), window->height(),
                                                         window->gl_renderer(),
                                                         st.training.running() || st.training.iteration > 0,
                                                         st.training.iteration));
    j["max_fps"] = opt.max_fps;
    // The viewport's images over the same window, and the UI frame's parts at the end.
    const ViewportStats vs = viewport.stats();
    const auto& vp = vs.mean_parts;
    j["viewport"] = {{"style", ui.viewport.style},
                     {"images", vs.images},
                     {"interactive_images", vs.interactive_images},
                     {"images_per_second", vs.images_per_second},
                     {"ms_per_image", vs.mean_ms},
                     {"mean_pixels", vs.mean_pixels},
                     {"display_size", std::to_string(ui.viewport.want_width) + "x" + std::to_string(ui.viewport.want_height)},
                     {"parts_ms",
                      {{"scene", vp.scene},
                       {"shadow_pass", vp.shadow},
                       {"draw", vp.draw},
                       {"msaa_resolve", vp.resolve},
                       {"read_back", vp.read_back},
                       {"texture_upload", vp.upload}}}};
    const auto& f = ui.frame;
    j["ui_frame_parts_ms"] = {{"layout", f.layout_ms}, {"upload", f.upload_ms}, {"draw", f.draw_ms},
                              {"swap", f.swap_ms},     {"idle", f.idle_ms}};
    j["preview"] = {{"on", st.preview.on},
                    {"sim_time", st.preview.sim_time},
                    {"realtime_factor", st.preview.realtime_measured},
                    {"planner_ms", st.preview.planner_ms},
                    {"rollouts_per_second", st.preview.rollouts_per_second}};
    std::ofstream out(opt.report);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "grove-studio: cannot write " << opt.report << "\n";
      exit_code = exit_code ? exit_code : 1;
    }
  }
  controller.shutdown();
  return exit_code;
}

}  // namespace grove::studio
