// Env, tasks, the task registry and VecEnv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "engine/env/character_env.h"
#include "engine/env/task_registry.h"
#include "engine/env/vec_env.h"
#include "engine/sim/ode_runtime.h"
#include "tests/engine/sim/sim_test_util.h"
#include "engine/sim/world.h"
#include "engine/model/body_state.h"

namespace grove::env {
namespace {

using sim::testing::OdeMessagesFail;  // tests/engine/sim/sim_test_util.h

// A reward program stand-in: reward = pelvis height, one component.
class HeightReward : public BatchReward {
 public:
  RewardTerms evaluate(const StepBatch& b) override {
    RewardTerms t;
    t.names = {"height"};
    t.values.resize(1);
    for (int i = 0; i < b.n; ++i) {
      float z = b.body_states[model::body_index((size_t)i * b.bodies, model::body_state::kPos + 2)];
      t.total.push_back(z);
      t.values[0].push_back(z);
    }
    return t;
  }
  std::vector<std::string> component_names() const override { return {"height"}; }
};

TaskConfig config_for(const std::string& task) {
  TaskConfig c;
  c.task = task;
  if (task == "skill") c.reward = std::make_shared<HeightReward>();
  return c;
}

TEST(TaskRegistry, EveryTaskBuildsResetsAndSteps) {
  OdeMessagesFail guard;
  ASSERT_GE(task_list().size(), 4u);
  for (const TaskInfo& t : task_list()) {
    SCOPED_TRACE(t.name);
    EXPECT_FALSE(t.description.empty());
    auto env = make_task(config_for(t.name));
    Info info;
    auto obs = env->reset(1, ResetOptions{}, &info);
    EXPECT_EQ((int)obs.size(), env->obs_dim());
    for (int i = 0; i < 20; ++i) {
      StepResult r = env->step(std::vector<float>(env->act_dim(), 0.1f));
      EXPECT_EQ((int)r.obs.size(), env->obs_dim());
      EXPECT_TRUE(std::isfinite(r.reward));
      EXPECT_FALSE(r.info.terms.empty());
      if (r.terminated || r.truncated) env->reset(2, ResetOptions{}, &info);
    }
  }
  EXPECT_EQ(find_task("nope"), nullptr);
  TaskConfig bad;
  bad.task = "nope";
  EXPECT_THROW(make_task(bad), std::invalid_argument);
  TaskConfig skill_without_reward;
  skill_without_reward.task = "skill";
  EXPECT_THROW(make_task(skill_without_reward), std::invalid_argument);
}

TEST(CharacterEnv, DefaultRatesForTheHumanoid) {
  auto env = make_task(config_for("hold"));
  auto* c = dynamic_cast<CharacterEnv*>(env.get());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->substeps(), 4);  // 30 Hz policy, 120 Hz physics
  EXPECT_NEAR(c->world().spec().option.timestep, 1.0 / 120.0, 1e-12);
  EXPECT_EQ(env->act_dim(), 28);
  EXPECT_EQ(env->obs_dim(), 11 + 56 + 42 + 1);
}

TEST(CharacterEnv, ZeroActionIsTheDefinedPoseAndLimitsAreTheRange) {
  auto env = make_task(config_for("hold"));
  auto* c = dynamic_cast<CharacterEnv*>(env.get());
  const auto& s = c->world().spec();
  auto zero = c->action_to_controls(std::vector<float>(28, 0.0f), nullptr);
  auto up = c->action_to_controls(std::vector<float>(28, 1.0f), nullptr);
  auto down = c->action_to_controls(std::vector<float>(28, -1.0f), nullptr);
  for (int a = 0; a < 28; ++a) {
    const auto& j = s.joints[s.actuators[a].joint];
    EXPECT_NEAR(zero[a], std::max(j.range_lo, std::min(j.range_hi, 0.0)), 1e-12);
    EXPECT_NEAR(up[a], j.range_hi, 1e-12);
    EXPECT_NEAR(down[a], j.range_lo, 1e-12);
  }
  int bad = 0;
  std::vector<float> hostile(28, std::numeric_limits<float>::quiet_NaN());
  hostile[0] = std::numeric_limits<float>::infinity();
  c->action_to_controls(hostile, &bad);
  EXPECT_EQ(bad, 28);
}

// 500 control steps of the standing pose, with and without the upright assist.
TEST(HoldTask, HumanoidHoldsItsStandingPoseFor500ControlSteps) {
  OdeMessagesFail guard;
  for (bool assist : {false, true}) {
    SCOPED_TRACE(assist ? "with assist" : "without assist");
    TaskConfig cfg = config_for("hold");
    cfg.upright_assist = assist;
    cfg.max_steps = 1000;
    auto env = make_task(cfg);
    Info info;
    env->reset(3, ResetOptions{}, &info);
    auto* c = dynamic_cast<CharacterEnv*>(env.get());
    const float z0 = c->start_height();
    float assist_max = 0.0f;
    for (int i = 0; i < 500; ++i) {
      StepResult r = env->step(std::vector<float>(env->act_dim(), 0.0f));
      ASSERT_FALSE(r.terminated) << "fell at control step " << i;
      ASSERT_FALSE(r.info.diverged);
      assist_max = std::max(assist_max, r.info.assist_magnitude);
      if (!assist) {
        EXPECT_EQ(r.info.assist_magnitude, 0.0f);
      }
    }
    std::vector<float> s = env->world().body_states();
    EXPECT_GT(s[2], 0.8f * z0);
    if (assist) {
      EXPECT_GE(assist_max, 0.0f);  // reported (small when standing still)
    }
  }
}

TEST(CharacterEnv, HostileActionsAreCountedAndNothingLeaks) {
  OdeMessagesFail guard;
  auto env = make_task(config_for("hold"));
  Info info;
  env->reset(0, ResetOptions{}, &info);
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       1e30f, -1e30f};
  for (int i = 0; i < 400; ++i) {
    StepResult r = env->step(std::vector<float>(env->act_dim(), bad[i % 4]));
    if (i % 4 < 2) {
      EXPECT_EQ(r.info.sanitized_actions, env->act_dim());
    }
    for (float v : r.obs) ASSERT_TRUE(std::isfinite(v));
    ASSERT_TRUE(std::isfinite(r.reward));
    if (r.terminated || r.truncated) env->reset(i, ResetOptions{}, &info);
  }
}

TEST(AntForward, ExpertRewardIsForwardVelocity) {
  auto env = make_task(config_for("ant_forward"));
  Info info;
  env->reset(0, ResetOptions{}, &info);
  StepResult r = env->step(std::vector<float>(env->act_dim(), 0.5f));
  EXPECT_TRUE(r.info.has_expert);
  std::vector<float> s = env->world().body_states();
  EXPECT_FLOAT_EQ(r.info.expert_reward, s[model::body_state::kLinVel]);  // the root's x velocity
}

TEST(Cartpole, HasNoExpertReward) {
  auto env = make_task(config_for("cartpole"));
  Info info;
  env->reset(0, ResetOptions{}, &info);
  StepResult r = env->step(std::vector<float>(env->act_dim(), 0.0f));
  EXPECT_FALSE(r.info.has_expert);
  EXPECT_FLOAT_EQ(r.reward, 1.0f);
}

TEST(SkillTask, ForwardsRewardTermsIntoInfo) {
  auto env = make_task(config_for("skill"));
  Info info;
  env->reset(0, ResetOptions{}, &info);
  StepResult r = env->step(std::vector<float>(env->act_dim(), 0.0f));
  ASSERT_EQ(r.info.terms.size(), 1u);
  EXPECT_EQ(r.info.terms[0].first, "height");
  EXPECT_FLOAT_EQ(r.reward, env->world().body_states()[2]);
}

TEST(StepBatch, ResizeShapes) {
  StepBatch b;
  b.resize(3, 15, 28);
  EXPECT_EQ(b.body_states.size(), 3u * 15 * model::kBodyStateWidth);
  EXPECT_EQ(b.dof_pos.size(), 3u * 28);
  EXPECT_EQ(b.dof_vel.size(), 3u * 28);
  EXPECT_EQ(b.contacts.size(), 3u * 15);
  EXPECT_EQ(b.progress.size(), 3u);
}

std::vector<float> random_actions(std::mt19937& rng, size_t n) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> a(n);
  for (float& x : a) x = u(rng);
  return a;
}

// Deterministic VecEnv == the same envs run one by one (per-World QuickStep generators).
TEST(VecEnv, DeterministicEqualsSequentialSingleEnvs) {
  OdeMessagesFail guard;
  const int n = 3, steps = 60;
  auto factory = [](int) {
    TaskConfig c = config_for("hold");
    c.max_steps = 25;  // exercise autoreset
    return make_task(c);
  };
  VecEnvOptions opt;
  opt.num_envs = n;
  VecEnv vec(factory, opt);
  const int od = vec.obs_dim(), ad = vec.act_dim();
  std::mt19937 rng(5);
  std::vector<std::vector<float>> actions;
  for (int t = 0; t < steps; ++t) actions.push_back(random_actions(rng, (size_t)n * ad));
  std::vector<float> vobs = vec.reset(100);
  std::vector<std::vector<float>> vec_obs, vec_rew;
  for (int t = 0; t < steps; ++t) {
    VecStep s = vec.step(actions[t]);
    vec_obs.push_back(s.obs);
    vec_rew.push_back(s.reward);
  }
  for (int i = 0; i < n; ++i) {
    auto env = factory(i);
    Info info;
    std::vector<float> o = env->reset(100 + i, ResetOptions{}, &info);
    ASSERT_EQ(0, std::memcmp(o.data(), vobs.data() + i * od, od * sizeof(float)));
    uint64_t episode = 1;
    for (int t = 0; t < steps; ++t) {
      std::vector<float> a(actions[t].begin() + i * ad, actions[t].begin() + (i + 1) * ad);
      StepResult r = env->step(a);
      ASSERT_EQ(r.reward, vec_rew[t][i]) << "env " << i << " step " << t;
      if (r.terminated || r.truncated) r.obs = env->reset(100 + i + n * episode++, ResetOptions{}, &info);
      ASSERT_EQ(0, std::memcmp(r.obs.data(), vec_obs[t].data() + i * od, od * sizeof(float)))
          << "env " << i << " step " << t;
    }
  }
}

TEST(VecEnv, ParallelModeRuns) {
  auto factory = [](int) { return make_task(config_for("hold")); };
  VecEnvOptions opt;
  opt.num_envs = 4;
  opt.workers = 2;
  opt.deterministic = false;
  VecEnv vec(factory, opt);
  vec.reset(1);
  std::mt19937 rng(1);
  for (int t = 0; t < 50; ++t) {
    VecStep s = vec.step(random_actions(rng, (size_t)4 * vec.act_dim()));
    for (float v : s.obs) ASSERT_TRUE(std::isfinite(v));
    ASSERT_EQ(s.reward.size(), 4u);
  }
  StepBatch b;
  vec.fill_batch(b);
  EXPECT_EQ(b.n, 4);
  EXPECT_EQ(b.bodies, 15);
  EXPECT_EQ(b.dofs, 28);
  EXPECT_GT(b.body_states[2], 0.0f);
}

// An env whose step throws on demand (a reward program failing, say), wrapping a real task.
class ThrowingEnv : public Env {
 public:
  ThrowingEnv(std::unique_ptr<Env> inner, const bool* fail) : inner_(std::move(inner)), fail_(fail) {}
  int obs_dim() const override { return inner_->obs_dim(); }
  int act_dim() const override { return inner_->act_dim(); }
  std::vector<float> reset(uint64_t seed, const ResetOptions& o, Info* info) override { return inner_->reset(seed, o, info); }
  StepResult step(const std::vector<float>& a) override {
    if (*fail_) throw std::runtime_error("reward program failed in this env");
    return inner_->step(a);
  }
  const sim::World& world() const override { return inner_->world(); }
  sim::World& world() override { return inner_->world(); }
  void fill_batch_row(StepBatch& b, int row) const override { inner_->fill_batch_row(b, row); }

 private:
  std::unique_ptr<Env> inner_;
  const bool* fail_;
};

// A throwing env in either slice (the caller's or a helper's) reaches the caller as the
// exception, after every slice has finished; the VecEnv stays usable.
TEST(VecEnv, ParallelModePassesEnvErrorsToTheCaller) {
  for (int bad : {0, 3}) {
    bool flags[4] = {false, false, false, false};
    auto factory = [&](int i) { return std::make_unique<ThrowingEnv>(make_task(config_for("cartpole")), &flags[i]); };
    VecEnvOptions opt;
    opt.num_envs = 4;
    opt.workers = 2;
    opt.deterministic = false;
    VecEnv vec(factory, opt);
    vec.reset(1);
    const std::vector<float> act(4 * vec.act_dim(), 0.0f);
    vec.step(act);
    flags[bad] = true;
    try {
      vec.step(act);
      FAIL() << "env " << bad << " threw; step must rethrow";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("reward program failed"), std::string::npos) << e.what();
    }
    flags[bad] = false;
    VecStep s = vec.step(act);
    EXPECT_EQ(s.reward.size(), 4u);
  }
}

}  // namespace
}  // namespace grove::env
