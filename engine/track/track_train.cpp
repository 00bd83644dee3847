#include "engine/track/track_train.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "engine/env/vec_env.h"
#include "engine/learn/algorithm.h"
#include "engine/learn/trainer.h"
#include "engine/sim/world.h"
#include "engine/track/track_env.h"

namespace grove::track {

TrackSetup make_setup(std::shared_ptr<const model::ModelSpec> spec, robot::ResolvedRobot robot, int solver_iterations,
                      TrackConfig config, const std::string& library_dir) {
  TrackSetup s;
  s.spec = std::move(spec);
  s.robot = std::move(robot);
  s.solver_iterations = solver_iterations;
  s.config = std::move(config);
  if (s.config.action_base != "target" && s.config.action_base != "reference" && s.config.action_base != "default")
    throw std::invalid_argument("track.action_base is '" + s.config.action_base + "' (target, reference, default)");
  if (s.config.num_envs < 1) throw std::invalid_argument("track.num_envs must be >= 1");
  const double rate = s.robot.physics_hz / s.robot.policy_every;
  s.library = std::make_shared<const std::vector<Reference>>(load_references(library_dir, s.robot.joints, rate, s.robot.kp, s.robot.kd));
  return s;
}

namespace {

std::unique_ptr<TrackEnv> make_env(const TrackSetup& s, int index) {
  return std::make_unique<TrackEnv>(s.spec, s.robot, s.solver_iterations, s.library, s.config, index);
}

}  // namespace

TrainSummary train_tracker(const TrackSetup& s, const std::string& run_dir, bool resume,
                           const std::function<void(const learn::TrainerStats&)>& progress) {
  env::VecEnvOptions vo;
  vo.num_envs = s.config.num_envs;
  vo.workers = std::max(1, s.config.workers);
  vo.deterministic = vo.workers == 1;
  auto venv = std::make_unique<env::VecEnv>([&s](int i) -> std::unique_ptr<env::Env> { return make_env(s, i); }, vo);
  learn::set_torch_threads(1);
  learn::KeyValues kv = learn::to_kv(s.config.ppo);
  if (s.config.experts > 0) kv["net.experts"] = std::to_string(s.config.experts);
  kv["kl_schedule"] = s.config.kl_schedule;
  auto algo = learn::make_algorithm(s.config.experts > 0 ? "ppo_moe" : "ppo", kv, TrackEnv::kObsDim,
                                    (int)s.robot.joints.size(), (uint64_t)s.config.seed);
  learn::TrainerOptions to;
  to.run_dir = run_dir;
  to.max_iterations = s.config.max_iterations;
  to.checkpoint_every = 5;
  to.seed = (uint64_t)s.config.seed;
  to.write_tensorboard = false;
  learn::Trainer trainer(std::move(algo), std::move(venv), to);
  TrainSummary out;
  if (resume) out.resumed = trainer.resume();
  if (progress) trainer.set_iteration_hook(progress);
  const auto t0 = std::chrono::steady_clock::now();
  trainer.start();
  const double budget = s.config.budget_minutes * 60.0;
  while (trainer.running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (budget > 0 && el > budget) {
      trainer.stop();
      break;
    }
  }
  trainer.wait();
  auto st = trainer.stats();
  if (st->state == learn::TrainerState::Failed) throw std::runtime_error("training failed: " + st->error);
  out.iterations = st->iteration;
  out.env_steps = st->env_steps;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.mean_episode_return = st->mean_episode_return;
  out.mean_episode_length = st->last.mean_episode_length;
  out.checkpoint = st->last_checkpoint;
  return out;
}

std::unique_ptr<learn::Algorithm> load_tracker(const std::string& checkpoint) {
  auto a = learn::load_algorithm_from_checkpoint(checkpoint);
  if (a->obs_dim() != TrackEnv::kObsDim)
    throw std::runtime_error(checkpoint + ": the policy takes " + std::to_string(a->obs_dim()) +
                             " observations, the tracking env makes " + std::to_string(TrackEnv::kObsDim));
  return a;
}

EvalSummary evaluate(const TrackSetup& s, learn::Algorithm* policy, const std::vector<int>& clips,
                     const std::function<void(int, int)>& progress, std::vector<RolloutTrace>* traces) {
  auto env = make_env(s, 0);
  if (policy && policy->act_dim() != env->act_dim())
    throw std::runtime_error("the policy makes " + std::to_string(policy->act_dim()) + " actions, the rig has " +
                             std::to_string(env->act_dim()) + " joints");
  std::vector<ClipOutcome> out;
  int done = 0;
  for (int c : clips) {
    RolloutTrace t;
    out.push_back(run_clip(*env, policy, c, (uint64_t)s.config.seed * 7919 + c, s.config.success_keypoint_m,
                           traces ? &t : nullptr));
    if (traces) traces->push_back(std::move(t));
    if (progress) progress(++done, (int)clips.size());
  }
  return summarize(std::move(out));
}

std::vector<std::vector<float>> reference_states(const TrackSetup& s, int clip, const std::vector<int>& frames) {
  robot::RobotRig rig(*s.spec, s.robot, s.solver_iterations);
  const Reference& r = (*s.library)[clip];
  std::vector<std::vector<float>> out;
  for (int f : frames) {
    const RefFrame& fr = r.frames[std::max(0, std::min((int)r.frames.size() - 1, f))];
    std::vector<double> q = rig.world().dof_positions();
    for (size_t i = 0; i < s.robot.dof.size(); ++i) q[s.robot.dof[i]] = fr.q[i];
    rig.world().set_dof_positions(q);
    rig.world().set_root_pose(fr.pos, fr.quat);
    out.push_back(rig.world().body_states());
  }
  return out;
}

}  // namespace grove::track
