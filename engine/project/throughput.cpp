#include "engine/project/throughput.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "engine/env/character_env.h"
#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"

namespace grove::project {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// User + system CPU time of the whole process (all worker threads).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

void require_positive(int64_t v, const char* what) {
  if (v <= 0) throw std::invalid_argument(std::string(what) + " must be positive");
}

}  // namespace

PpoThroughput measure_ppo_throughput(const PpoThroughputConfig& a) {
  require_positive(a.envs, "envs");
  require_positive(a.workers, "workers");
  require_positive(a.iterations, "iterations");
  require_positive(a.rollout_steps, "rollout_steps");
  env::TaskConfig tc;
  tc.task = a.task;
  tc.model = a.model;
  tc.upright_assist = true;
  env::VecEnvOptions vo;
  vo.num_envs = a.envs;
  vo.workers = a.workers;
  vo.deterministic = a.workers == 1;
  auto vec = std::make_unique<env::VecEnv>([tc](int) { return env::make_task(tc); }, vo);
  if (a.workers == 1) learn::set_torch_deterministic(1);
  else learn::set_torch_threads(std::max(1, a.torch_threads));
  learn::KeyValues kv = {{"net.hidden", a.hidden},
                         {"learning_rate", a.learning_rate},
                         {"rollout_steps", std::to_string(a.rollout_steps)}};
  auto algo = learn::make_algorithm("ppo", kv, vec->obs_dim(), vec->act_dim(), 1);
  algo->start(*vec, 1);
  algo->iterate(*vec);  // warm-up: allocations, first-touch, LibTorch kernels

  PpoThroughput r;
  const auto t0 = Clock::now();
  const double c0 = process_cpu_seconds();
  for (int i = 0; i < a.iterations; ++i) {
    learn::IterationStats s = algo->iterate(*vec);
    r.collect_seconds += s.collect_seconds;
    r.update_seconds += s.update_seconds;
    r.env_steps += s.steps_this_iteration;
  }
  r.wall_seconds = seconds_since(t0);
  r.cpu_seconds = process_cpu_seconds() - c0;
  return r;
}

VecEnvThroughput measure_vecenv_throughput(const VecEnvThroughputConfig& a) {
  require_positive(a.envs, "envs");
  require_positive(a.workers, "workers");
  require_positive(a.physics_steps, "physics_steps");
  const std::string task = a.task;
  auto factory = [task](int) {
    env::TaskConfig c;
    c.task = task;
    c.max_steps = 1 << 30;
    return env::make_task(c);
  };
  env::VecEnvOptions o;
  o.num_envs = a.envs;
  o.workers = a.workers;
  o.deterministic = false;
  env::VecEnv vec(factory, o);
  vec.reset(1);
  auto* ce = dynamic_cast<env::CharacterEnv*>(&vec.env(0));
  const int sub = ce ? ce->substeps() : 1;
  const int64_t rounds = std::max<int64_t>(1, a.physics_steps / sub / a.envs);
  std::vector<float> act((size_t)a.envs * vec.act_dim(), 0.0f);
  vec.step(act);  // warm-up: workers started, first-step allocations done
  VecEnvThroughput r;
  const auto t0 = Clock::now();
  const double c0 = process_cpu_seconds();
  for (int64_t i = 0; i < rounds; ++i) vec.step(act);
  r.wall_seconds = seconds_since(t0);
  r.cpu_seconds = process_cpu_seconds() - c0;
  r.physics_steps = rounds * a.envs * sub;
  return r;
}

}  // namespace grove::project
