// grove bench physics: single-threaded physics throughput (JSON on stdout).
//
//   humanoid15 raw World steps (PD holding the standing pose, contacts on the feet) and
//   through the hold env (30 Hz policy / 120 Hz physics); MuJoCo's humanoid.xml simulated
//   in ODE, and - where Debian's mujoco-testspeed is installed - MuJoCo itself on the same
//   file and timestep in the same run, with the ratio; VecEnv scaling, 1 vs 2 workers.
// The MuJoCo comparison uses testspeed's scenario on both sides: the model starts standing
// in its defined pose and, with zero controls, collapses onto the floor; contacts are active
// throughout (the mean contact count per step is reported for both). A sweep over QuickStep
// iteration counts reports, for each, ODE's speed and its joint constraint drift: the price of
// approaching MuJoCo's speed. --only runs one part.
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <regex>
#include <thread>
#include <cstdlib>
#include <ctime>

#include <sys/resource.h>
#include <sys/time.h>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "engine/env/task_registry.h"
#include "engine/model/model_loader.h"
#include "engine/project/throughput.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"

namespace grove::cli {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::ordered_json;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the calling thread: robust against other load on the machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct BenchArgs {
  long long steps = 20000;
  int envs = 4;
  std::string mujoco_model = "/usr/share/mujoco/model/humanoid/humanoid.xml";
  std::vector<int> sweep = {5, 8, 10, 12, 15, 20, 30};  // QuickStep iterations on humanoid.xml
  std::string only;                                     // empty: every part
  int repeats = 3;                                      // runs per humanoid.xml measurement (best counts)
};

// Raw World stepping; mean number of bodies in contact per step.
ordered_json bench_world(std::shared_ptr<const model::ModelSpec> spec, long long steps,
                         sim::ControlMode mode, sim::WorldOptions options = {}) {
  sim::World w(spec, options);
  std::vector<double> ctrl(w.actuator_count(), 0.0);
  if (mode == sim::ControlMode::Position) {
    std::vector<double> q = w.dof_positions();
    // PD targets = the defined pose (actuator order = their joints' dofs here)
    for (int a = 0; a < w.actuator_count() && a < (int)q.size(); ++a) ctrl[a] = q[a];
  }
  w.set_controls(ctrl, mode);
  double contact_sum = 0.0, anchor_sum = 0.0, anchor_max = 0.0;
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_seconds();
  for (long long i = 0; i < steps; ++i) {
    w.step();
    if ((i & 15) == 0) {
      for (auto c : w.body_contacts()) contact_sum += c;
      const double e = w.joint_anchor_error();
      anchor_sum += e;
      anchor_max = std::max(anchor_max, e);
    }
  }
  const double t = seconds_since(t0), cpu = thread_cpu_seconds() - c0;
  const float z = w.body_states()[2];
  return {{"steps", steps},
          {"seconds", t},
          {"steps_per_second", steps / t},
          {"cpu_seconds", cpu},
          {"steps_per_cpu_second", steps / cpu},
          {"timestep", spec->option.timestep},
          {"solver_iterations", options.solver_iterations},
          {"bodies_in_contact_mean", contact_sum / ((steps + 15) / 16)},
          {"final_root_height", z},
          {"joint_anchor_error_mean_m", anchor_sum / ((steps + 15) / 16)},
          {"joint_anchor_error_max_m", anchor_max},
          {"diverged", w.status() == sim::Status::Diverged}};
}

ordered_json bench_env(long long physics_steps) {
  env::TaskConfig c;
  c.task = "hold";
  c.max_steps = 1 << 30;
  auto e = env::make_task(c);
  env::Info info;
  e->reset(1, env::ResetOptions{}, &info);
  auto* ce = dynamic_cast<env::CharacterEnv*>(e.get());
  const int sub = ce->substeps();
  const long long control = physics_steps / sub;
  std::vector<float> act(e->act_dim(), 0.0f);
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_seconds();
  for (long long i = 0; i < control; ++i) e->step(act);
  const double t = seconds_since(t0), cpu = thread_cpu_seconds() - c0;
  return {{"control_steps", control},
          {"substeps", sub},
          {"seconds", t},
          {"physics_steps_per_second", control * sub / t},
          {"physics_steps_per_cpu_second", control * sub / cpu},
          {"control_steps_per_second", control / t},
          {"final_root_height", e->world().body_states()[2]}};
}

// 1-, 5- and 15-minute load averages (empty when /proc/loadavg is unreadable).
std::vector<double> load_average() {
  std::ifstream f("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(f >> a >> b >> c)) return {};
  return {a, b, c};
}

// The engine steps the VecEnv (project::measure_vecenv_throughput); this only reports rates.
ordered_json bench_vec(int envs, int workers, long long physics_steps) {
  project::VecEnvThroughputConfig c;
  c.envs = envs;
  c.workers = workers;
  c.physics_steps = physics_steps;
  const project::VecEnvThroughput r = project::measure_vecenv_throughput(c);
  const double t = r.wall_seconds, cpu = r.cpu_seconds, steps = (double)r.physics_steps;
  return {{"envs", envs},
          {"workers", workers},
          {"seconds", t},
          {"cpu_seconds", cpu},
          {"cpu_utilization", cpu / t},  // ideal: = workers on an idle machine
          {"physics_steps_per_second", steps / t},
          {"physics_steps_per_cpu_second", steps / cpu}};
}

// Runs `mujoco-testspeed FILE NSTEP 1 0 0` and parses its steps/s and contacts per step.
ordered_json bench_mujoco(const std::string& file, long long steps) {
  const std::string cmd = "mujoco-testspeed '" + file + "' " + std::to_string(steps) + " 1 0 0 2>&1";
  rusage before{}, after{};
  getrusage(RUSAGE_CHILDREN, &before);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {{"available", false}, {"reason", "cannot start mujoco-testspeed"}};
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  int rc = pclose(p);
  getrusage(RUSAGE_CHILDREN, &after);
  auto secs = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  // CPU time of the testspeed process (includes loading and compiling the model).
  const double child_cpu = secs(after.ru_utime) - secs(before.ru_utime) + secs(after.ru_stime) -
                           secs(before.ru_stime);
  std::smatch m;
  ordered_json j;
  if (rc != 0 || !std::regex_search(out, m, std::regex("Steps per second\\s*:\\s*([0-9.]+)")))
    return {{"available", false}, {"reason", "mujoco-testspeed failed or printed no 'Steps per second'"},
            {"output", out}};
  j["available"] = true;
  j["command"] = "mujoco-testspeed " + file + " " + std::to_string(steps) + " 1 0 0";
  j["steps_per_second"] = std::stod(m[1]);
  if (child_cpu > 0) {
    j["process_cpu_seconds"] = child_cpu;
    j["steps_per_cpu_second"] = steps / child_cpu;  // a lower bound: includes model compile
  }
  if (std::regex_search(out, m, std::regex("Contacts per step\\s*:\\s*([0-9.]+)")))
    j["contacts_per_step"] = std::stod(m[1]);
  if (std::regex_search(out, m, std::regex("dt = ([0-9.]+)"))) j["timestep"] = std::stod(m[1]);
  // The same command with one step: its CPU time is loading and compiling the model, which
  // the per-step figure below leaves out (the fair comparison with ODE's stepping loop).
  if (child_cpu > 0) {
    getrusage(RUSAGE_CHILDREN, &before);
    const std::string once = "mujoco-testspeed '" + file + "' 1 1 0 0 >/dev/null 2>&1";
    if (std::system(once.c_str()) == 0) {
      getrusage(RUSAGE_CHILDREN, &after);
      const double load_cpu = secs(after.ru_utime) - secs(before.ru_utime) + secs(after.ru_stime) -
                              secs(before.ru_stime);
      j["load_cpu_seconds"] = load_cpu;
      if (child_cpu - load_cpu > 0) j["steps_per_cpu_second_excluding_load"] = steps / (child_cpu - load_cpu);
    }
  }
  return j;
}

bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

ordered_json bench_humanoid15(const BenchArgs& a) {
  ordered_json j;
  auto h15 = std::make_shared<const model::ModelSpec>(
      model::load_model(env::resolve_model_path("models/humanoid15.xml")));
  auto h15_120 = std::make_shared<model::ModelSpec>(*h15);
  h15_120->option.timestep = 1.0 / 120.0;
  j["world"] = bench_world(h15_120, a.steps, sim::ControlMode::Position);
  j["world"]["scenario"] = "PD holding the standing pose at 120 Hz, feet on the floor";
  j["env"] = bench_env(a.steps);
  j["env"]["scenario"] = "hold task, zero actions, 30 Hz policy / 120 Hz physics";
  j["target_steps_per_second"] = 20000;
  return j;
}

// MuJoCo's steps per CPU second without its model compile (the fair peer of ODE's stepping
// loop), falling back to the figure that includes it.
double mujoco_cpu_rate(const ordered_json& mujoco) {
  if (mujoco.contains("steps_per_cpu_second_excluding_load"))
    return mujoco["steps_per_cpu_second_excluding_load"].get<double>();
  return mujoco.value("steps_per_cpu_second", 0.0);
}

ordered_json bench_mujoco_humanoid(const BenchArgs& a) {
  ordered_json mj;
  if (!std::ifstream(a.mujoco_model).good()) {
    mj["available"] = false;
    mj["reason"] = a.mujoco_model + " is absent (Debian package libmujoco-samples)";
    return mj;
  }
  auto spec = std::make_shared<const model::ModelSpec>(model::load_model(a.mujoco_model));
  mj["file"] = a.mujoco_model;
  mj["scenario"] = "starts standing in its defined pose, zero controls, collapses onto the floor "
                   "(testspeed's scenario); contacts active";
  // Best of `repeats` on both sides: this machine's neighbours make single runs vary by ~20%.
  const auto best = [&](auto run, const char* key) {
    ordered_json top;
    for (int r = 0; r < a.repeats; ++r) {
      ordered_json x = run();
      if (!x.contains(key)) return x;  // a failed peer run: report it as it is
      if (top.is_null() || x[key].template get<double>() > top[key].template get<double>()) top = x;
    }
    top["statistic"] = "best of " + std::to_string(a.repeats) + " runs";
    return top;
  };
  mj["ode"] = best([&] { return bench_world(spec, a.steps, sim::ControlMode::Torque); }, "steps_per_cpu_second");
  if (have_program("mujoco-testspeed")) {
    mj["mujoco"] = best([&] { return bench_mujoco(a.mujoco_model, a.steps); }, "steps_per_second");
  } else {
    mj["mujoco"] = {{"available", false}, {"reason", "mujoco-testspeed not installed (libmujoco-samples)"}};
  }
  const bool peer = mj["mujoco"].value("available", false);
  const double mcpu = peer ? mujoco_cpu_rate(mj["mujoco"]) : 0.0;
  if (peer) {
    mj["ratio_ode_over_mujoco"] =
        mj["ode"]["steps_per_second"].get<double>() / mj["mujoco"]["steps_per_second"].get<double>();
    if (mcpu > 0) mj["ratio_ode_over_mujoco_cpu"] = mj["ode"]["steps_per_cpu_second"].get<double>() / mcpu;
  }
  // Speed against accuracy: the same scenario at other QuickStep iteration counts. SOR sweeps
  // are most of ODE's cost; fewer of them leave more constraint drift (the joint anchor error:
  // MuJoCo's generalised coordinates have none). The frontier shows where ODE would meet
  // MuJoCo's speed and what that costs.
  ordered_json sweep = ordered_json::array();
  for (int it : a.sweep) {
    sim::WorldOptions o;
    o.solver_iterations = it;
    ordered_json r = best([&] { return bench_world(spec, a.steps, sim::ControlMode::Torque, o); }, "steps_per_cpu_second");
    ordered_json row{{"solver_iterations", it},
                     {"steps_per_cpu_second", r["steps_per_cpu_second"]},
                     {"joint_anchor_error_mean_m", r["joint_anchor_error_mean_m"]},
                     {"joint_anchor_error_max_m", r["joint_anchor_error_max_m"]},
                     {"bodies_in_contact_mean", r["bodies_in_contact_mean"]},
                     {"diverged", r["diverged"]}};
    if (mcpu > 0) row["ratio_ode_over_mujoco_cpu"] = r["steps_per_cpu_second"].get<double>() / mcpu;
    sweep.push_back(row);
  }
  mj["ode_iteration_sweep"] = sweep;
  return mj;
}

ordered_json bench_vecenv_scaling(const BenchArgs& a) {
  ordered_json v;
  const std::vector<double> load_before = load_average();
  v["one_worker"] = bench_vec(a.envs, 1, a.steps);
  v["two_workers"] = bench_vec(a.envs, 2, a.steps);
  const std::vector<double> load_after = load_average();
  // Wall-clock ratio: the real speed-up, meaningful only on an otherwise idle machine.
  v["ratio"] = v["two_workers"]["physics_steps_per_second"].get<double>() /
               v["one_worker"]["physics_steps_per_second"].get<double>();
  // CPU-time ratio: ~1.0 when parallel mode adds no per-step overhead (the speed-up an idle
  // machine would show is then ~ the worker count); robust against other load.
  v["cpu_efficiency_ratio"] = v["two_workers"]["physics_steps_per_cpu_second"].get<double>() /
                              v["one_worker"]["physics_steps_per_cpu_second"].get<double>();
  v["target_ratio"] = 1.7;
  const unsigned hw = std::thread::hardware_concurrency();
  v["hardware_threads"] = hw;
  v["loadavg_before"] = load_before;
  v["loadavg_after"] = load_after;
  // Our own run adds up to 2 to the 1-minute load; more than that means other work.
  if (!load_before.empty() && load_before[0] > std::max(0.5, (double)hw - 1.5)) {
    v["machine_loaded"] = true;
    v["load_note"] = "1-minute load average " + std::to_string(load_before[0]) + " on " + std::to_string(hw) +
                     " hardware threads before the run: other processes compete for the cores, so the "
                     "wall-clock ratio understates the scaling; see cpu_efficiency_ratio and "
                     "two_workers.cpu_utilization";
  } else {
    v["machine_loaded"] = false;
  }
  return v;
}

void run_bench(const BenchArgs& a) {
  sim::OdeThreadScope ode;
  ordered_json j;
  j["benchmark"] = "physics";
  j["note"] = "single-threaded unless stated. *_per_second are wall clock (what mujoco-testspeed "
              "reports too); *_per_cpu_second use CPU time and stay meaningful when the machine is busy";
  {
    sim::WorldOptions d;
    j["settings"] = {{"solver", "ODE dWorldQuickStep (SOR)"},
                     {"solver_iterations_default", d.solver_iterations},
                     {"space", "dSimpleSpace (all pairs; < 30 geoms)"},
                     {"max_contacts_per_geom_pair", 4},
                     {"threading", "one self-threaded ODE implementation per World"},
                     {"quaternion_canonicalisation", "every step (exact snapshot/restore)"},
                     {"ode_configuration", sim::ode_configuration()}};
  }
  j["loadavg"] = load_average();
  const auto part = [&a](const char* name) { return a.only.empty() || a.only == name; };
  if (part("humanoid15")) j["humanoid15"] = bench_humanoid15(a);
  if (part("mujoco")) j["mujoco_humanoid"] = bench_mujoco_humanoid(a);
  if (part("vecenv")) j["vecenv_scaling"] = bench_vecenv_scaling(a);
  std::cout << j.dump(2) << std::endl;
}

}  // namespace

void add_bench_physics(CLI::App& bench) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "physics", "ODE steps/s: humanoid15 (world, env), MuJoCo humanoid.xml in ODE vs MuJoCo (with a QuickStep "
                 "iteration sweep: speed against joint drift), VecEnv scaling");
  cmd->add_option("--steps", args->steps, "physics steps per measurement (default 20000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--envs", args->envs, "envs for the VecEnv scaling run (default 4)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mujoco-model", args->mujoco_model, "the MuJoCo model to compare on");
  cmd->add_option("--sweep", args->sweep,
                  "QuickStep iteration counts for the humanoid.xml speed/accuracy sweep "
                  "(default 5,8,10,12,15,20,30)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--repeats", args->repeats,
                  "runs of each humanoid.xml measurement (ODE, sweep, MuJoCo); the best counts (default 3)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--only", args->only, "run one part: humanoid15, mujoco or vecenv (default: all)")
      ->check(CLI::IsMember({"humanoid15", "mujoco", "vecenv"}));
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace grove::cli
