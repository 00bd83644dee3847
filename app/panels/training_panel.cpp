// Training: solver and key hyperparameters, start/pause/resume/stop in the background,
// progress with ETA, return and component curves, checkpoints, play best.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "app/panels/panels.h"
#include "app/studio/core/plot_axis.h"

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
  // The fields show the session project's solver section; they follow it whenever it
  // changes (open, a script's `solver`, a run starting), and every edit goes back into it.
  if (ui.settings_version != v.settings_version) {
    ui.iterations = v.iterations;
    ui.num_envs = v.num_envs;
    ui.learning_rate = v.learning_rate;
    ui.steps_per_iteration = v.steps_per_iteration;
    ui.settings_version = v.settings_version;
  }
  bool running = v.running();
  const bool plans = v.solver == "mpc";
  // ---- settings (locked while a run is going) ----
  ImGui::BeginDisabled(running);
  const float field = ImGui::CalcTextSize("0000000").x + ImGui::GetStyle().FramePadding.x * 2;
  ImGui::SetNextItemWidth(field);
  if (ImGui::BeginCombo("solver", v.solver.c_str())) {
    for (const auto& s : v.solvers)
      if (ImGui::Selectable(s.c_str(), s == v.solver)) {
        studio::TrainSettings t;
        t.solver = s;
        cmds->push(t);
      }
    ImGui::EndCombo();
  }
  if (plans) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("mpc plans live (the Preview panel) and `grove run` plans the episode: it does not train. "
                       "Choose ppo, sac or dqn to train a policy.");
    ImGui::PopStyleColor();
  } else {
    studio::TrainSettings t;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    if (ImGui::InputInt("envs", &ui.num_envs, 0)) t.num_envs = ui.num_envs;
    ImGui::SetNextItemWidth(field * 1.3f);
    if (ImGui::InputDouble("lr", &ui.learning_rate, 0, 0, "%.2g") && ui.learning_rate > 0) t.learning_rate = ui.learning_rate;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    if (ImGui::InputInt("steps/env/iter", &ui.steps_per_iteration, 0)) t.steps_per_iteration = ui.steps_per_iteration;
    int iters = static_cast<int>(ui.iterations);
    ImGui::SetNextItemWidth(field);
    if (ImGui::InputInt("iterations", &iters, 0)) {
      ui.iterations = iters;
      t.iterations = iters;
    }
    if (t.num_envs > 0 || t.learning_rate > 0 || t.steps_per_iteration > 0 || t.iterations > 0) cmds->push(t);
    ImGui::SameLine();
    if (ImGui::Button("Start")) cmds->push(studio::TrainStart{static_cast<int>(std::max<int64_t>(0, ui.iterations))});
  }
  ImGui::EndDisabled();
  // ---- run control ----
  if (!plans || running) {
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
  }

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

  if (!v.returns.empty() || running) {
    TracePlot("return", "iteration", nullptr, {{"return", &v.returns, "mean episode return per iteration"}},
              ui.return_plot, 70.0f);
    std::vector<Trace> comps;
    for (const auto& c : v.components)
      comps.push_back({studio::short_component_name(c.name), &c.values, c.name + ": mean per step over the iteration"});
    if (!comps.empty()) TracePlot("train_components", "iteration", nullptr, comps, ui.components_plot, 80.0f);
  }
  if (!v.checkpoints.empty() && ImGui::TreeNode("Checkpoints")) {
    for (const auto& c : v.checkpoints) {
      const std::string file = std::filesystem::path(c.path).filename().string();
      ImGui::Bullet();
      ImGui::TextWrapped("%s%s  iter %lld  %.3f", c.best ? "* " : "", file.c_str(),
                         static_cast<long long>(c.iteration), c.score);
    }
    ImGui::TreePop();
  }
  ImGui::BeginDisabled(v.checkpoints.empty());
  if (ImGui::Button("Play best")) cmds->push(studio::PlayBest{});
  ImGui::EndDisabled();
  if (!v.run_dir.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("run folder: %s", v.run_dir.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace grove::panels
