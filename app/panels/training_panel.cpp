// Training: solver and key hyperparameters, start/pause/resume/stop in the background,
// progress with ETA, return and component curves, checkpoints, play best.
#include <imgui.h>

#include <cstdio>

#include "app/panels/panels.h"

namespace grove::panels {
namespace {
const char* phase_name(studio::TrainingView::Phase p) {
  using P = studio::TrainingView::Phase;
  switch (p) {
    case P::Idle: return "idle";
    case P::Running: return "running";
    case P::Paused: return "paused";
    case P::Stopping: return "stopping (writing checkpoint)";
    case P::Done: return "done";
    case P::Failed: return "failed";
  }
  return "?";
}
}  // namespace

void TrainingPanel(const studio::TrainingView& v, TrainingUi& ui, Commands* cmds) {
  if (Unavailable(v.unavailable)) return;
  if (!ui.synced) {
    ui.solver = v.solver;
    ui.num_envs = v.num_envs;
    ui.learning_rate = static_cast<float>(v.learning_rate);
    ui.steps_per_iteration = v.steps_per_iteration;
    ui.synced = true;
  }
  bool running = v.running();
  // ---- settings (locked while a run is going) ----
  ImGui::BeginDisabled(running);
  bool edit = false;
  ImGui::SetNextItemWidth(80);
  if (ImGui::BeginCombo("solver", ui.solver.c_str())) {
    for (const auto& s : v.solvers)
      if (ImGui::Selectable(s.c_str(), s == ui.solver)) {
        ui.solver = s;
        edit = true;
      }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  edit |= ImGui::InputInt("envs", &ui.num_envs, 0);
  ImGui::SetNextItemWidth(80);
  edit |= ImGui::InputFloat("lr", &ui.learning_rate, 0, 0, "%.1e");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  edit |= ImGui::InputInt("steps/env/iter", &ui.steps_per_iteration, 0);
  if (edit)
    cmds->push(studio::TrainSettings{ui.solver, ui.num_envs, ui.learning_rate, ui.steps_per_iteration});
  ImGui::SetNextItemWidth(70);
  ImGui::InputInt("iterations", &ui.iterations, 0);
  ImGui::SameLine();
  if (ImGui::Button("Start")) cmds->push(studio::TrainStart{ui.iterations < 0 ? 0 : ui.iterations});
  ImGui::EndDisabled();
  // ---- run control ----
  ImGui::BeginDisabled(!running);
  ImGui::SameLine();
  if (v.phase == studio::TrainingView::Phase::Paused) {
    if (ImGui::Button("Resume")) cmds->push(studio::TrainControl{studio::TrainControl::Resume});
  } else if (ImGui::Button("Pause")) {
    cmds->push(studio::TrainControl{studio::TrainControl::Pause});
  }
  ImGui::SameLine();
  if (ImGui::Button("Stop")) cmds->push(studio::TrainControl{studio::TrainControl::Stop});
  ImGui::EndDisabled();

  char progress[128];
  if (v.eta_s >= 0)
    std::snprintf(progress, sizeof progress, "iter %lld/%lld  ETA %.0f s", static_cast<long long>(v.iteration),
                  static_cast<long long>(v.target_iterations), v.eta_s);
  else
    std::snprintf(progress, sizeof progress, "iter %lld  %s", static_cast<long long>(v.iteration),
                  phase_name(v.phase));
  ImGui::ProgressBar(static_cast<float>(v.progress), ImVec2(-1, 0), progress);
  ImGui::TextDisabled("%s  %lld env steps  %.0f s", phase_name(v.phase),
                      static_cast<long long>(v.env_steps), v.elapsed_s);
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());

  PlotRing("return", v.returns, 60.0f);
  for (size_t i = 0; i < v.components.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    PlotRing(v.components[i].name.c_str(), v.components[i].values, 26.0f);
    ImGui::PopID();
  }
  if (!v.checkpoints.empty() && ImGui::TreeNode("Checkpoints")) {
    for (const auto& c : v.checkpoints)
      ImGui::BulletText("%s%s  iter %lld  %.3f", c.best ? "* " : "", c.path.c_str(),
                        static_cast<long long>(c.iteration), c.score);
    ImGui::TreePop();
  }
  ImGui::BeginDisabled(v.checkpoints.empty());
  if (ImGui::Button("Play best")) cmds->push(studio::PlayBest{});
  ImGui::EndDisabled();
  if (!v.run_dir.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", v.run_dir.c_str());
  }
}

}  // namespace grove::panels
