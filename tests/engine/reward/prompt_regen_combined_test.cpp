#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "engine/reward/combined_reward.h"
#include "engine/reward/expert_rewards.h"
#include "engine/reward/author/prompt_builder.h"
#include "engine/reward/regeneration.h"
#include "engine/reward/program/state_batches.h"
#include "engine/model/body_state.h"

using namespace grove::reward;

namespace {
RewardModelInfo walker() {
  RewardModelInfo w;
  w.name = "walker16";
  const char* names[] = {"root", "spine", "neck_link", "tail", "l_arm", "r_arm", "l_leg", "r_leg"};
  for (int i = 0; i < 8; ++i) {
    w.body_names.push_back(names[i]);
    w.body_parents.push_back(i == 0 ? -1 : 0);
    w.rest_pos.push_back({0, 0, 1.0 + 0.1 * i});
  }
  w.dof_names = {"spine_y", "l_leg_y", "r_leg_y"};
  return w;
}
std::string part(const Prompt& p, const std::string& name) {
  for (const auto& kv : p.parts)
    if (kv.first == name) return kv.second;
  return "";
}
}  // namespace

TEST(PromptBuilder, SevenPartsAndEveryBodyWithItsIndexForTwoModels) {
  for (const auto& info : {humanoid15_info(), walker()}) {
    auto p = build_reward_prompt("conduct the orchestra", info);
    ASSERT_EQ(p.parts.size(), 7u);
    const char* order[] = {"role", "goal", "environment", "agent", "template", "principles", "instruction"};
    for (int i = 0; i < 7; ++i) EXPECT_EQ(p.parts[i].first, order[i]);
    for (size_t i = 0; i < info.body_names.size(); ++i) {
      EXPECT_NE(p.user.find("\"" + info.body_names[i] + "\",  # " + std::to_string(i)), std::string::npos)
          << info.body_names[i];
      EXPECT_NE(p.user.find(info.body_names[i] + "_pos = body_pos[:, " + std::to_string(i) + ", :]"), std::string::npos);
    }
    for (size_t d = 0; d < info.dof_names.size(); ++d)
      EXPECT_NE(p.user.find(std::to_string(d) + ": " + info.dof_names[d]), std::string::npos);
    EXPECT_NE(part(p, "instruction").find("conduct the orchestra"), std::string::npos);
    EXPECT_NE(p.user.find("[N, " + std::to_string(info.body_names.size()) + ", 3]"), std::string::npos);
    EXPECT_NE(part(p, "environment").find("z axis points up"), std::string::npos);
    EXPECT_NE(part(p, "principles").find("temperature"), std::string::npos);
    EXPECT_NE(part(p, "template").find("```python"), std::string::npos);
    EXPECT_NE(p.system.find("reward engineer"), std::string::npos);
  }
  // Not hard-coded to 15.
  EXPECT_EQ(build_reward_prompt("x", walker()).user.find("15 bodies"), std::string::npos);
}

// The principles say what the posture layer adds, by the instruction's posture mode.
TEST(PromptBuilder, ThePrinciplesNameThePostureTermsTheSystemAdds) {
  const std::string stand = part(build_reward_prompt("raise both arms above your head", humanoid15_info()), "principles");
  EXPECT_NE(stand.find("posture mode stand"), std::string::npos) << stand;
  EXPECT_NE(stand.find("Do not write balance"), std::string::npos);
  const std::string down = part(build_reward_prompt("lie down on your back", humanoid15_info()), "principles");
  EXPECT_NE(down.find("ends on the ground"), std::string::npos) << down;
  EXPECT_EQ(down.find("posture mode"), std::string::npos);
}

TEST(Regeneration, EightStrictDecreasesAndBelowThreshold) {
  std::vector<double> s = {0.5, 0.4, 0.3, 0.25, 0.2, 0.15, 0.12, 0.1, 0.09};  // 8 decreases, last 0.09
  EXPECT_EQ(regeneration_points(s), std::vector<size_t>{8});
  std::vector<double> seven = {0.5, 0.4, 0.3, 0.25, 0.2, 0.15, 0.12, 0.09};  // 7 decreases
  EXPECT_TRUE(regeneration_points(seven).empty());
  std::vector<double> equal = {0.5, 0.4, 0.3, 0.3, 0.2, 0.15, 0.12, 0.1, 0.09, 0.08};  // a tie resets
  EXPECT_TRUE(regeneration_points(equal).empty());
  std::vector<double> at = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1};  // latest exactly 0.1
  EXPECT_TRUE(regeneration_points(at).empty());
  at.push_back(0.05);  // 9th decrease, now below
  EXPECT_EQ(regeneration_points(at), std::vector<size_t>{9});
  // After a trigger the history restarts.
  RegenerationMonitor m;
  for (double v : s) m.observe(v);
  EXPECT_EQ(m.decreases(), 0);
  EXPECT_FALSE(m.observe(0.01));
}

namespace {
struct Const : grove::env::BatchReward {
  float v;
  explicit Const(float v) : v(v) {}
  grove::env::RewardTerms evaluate(const grove::env::StepBatch& b) override {
    grove::env::RewardTerms t;
    t.total.assign(b.n, v);
    t.names = {"c"};
    t.values = {t.total};
    return t;
  }
  std::vector<std::string> component_names() const override { return {"c"}; }
};
}  // namespace

TEST(CombinedReward, WeightsComponentsAndThreadSafeSwap) {
  auto info = humanoid15_info();
  auto b = dry_batch(info, 4, 1);
  CombinedReward c(std::make_shared<Const>(2.0f), {0.5, 2.0, 0.0, 1.0});
  c.set_vision_scores({0.1f, 0.2f, 0.3f, 0.4f});
  c.set_assist({1.0f, 0.0f, 0.0f, 0.0f});
  auto t = c.evaluate(b);
  EXPECT_FLOAT_EQ(t.total[0], 0.5f * 2 + 2 * 0.1f - 1.0f);
  EXPECT_FLOAT_EQ(t.total[3], 0.5f * 2 + 2 * 0.4f);
  EXPECT_EQ(t.names[4], "language/c");
  std::thread th([&] {
    for (int i = 0; i < 200; ++i) {
      c.set_weights({1.0, 0.0, 0.0, 0.0});
      c.swap_language(std::make_shared<Const>(float(i)));
    }
  });
  for (int i = 0; i < 200; ++i) c.evaluate(b);
  th.join();
  EXPECT_EQ(c.language_version(), 200);
  EXPECT_FLOAT_EQ(c.evaluate(b).total[0], 199.0f);
}

TEST(ExpertRewards, BowAngleAndAntForward) {
  auto info = humanoid15_info();
  grove::env::StepBatch b;
  size_batch(b, 2, 15, 0);
  Pose stand;
  stand.local.assign(15, {0, 0, 0});
  Pose bow = stand;
  bow.local[1] = {0, 3.14159265 / 2, 0};
  set_batch_row(b, 0, pose_states(info, stand), 0);
  set_batch_row(b, 1, pose_states(info, bow), 0);
  EXPECT_NEAR(torso_thigh_angle_deg(info, b, 0), 180.0, 1.0);
  auto e = make_expert_reward("humanoid_bow", info);
  auto t = e->evaluate(b);
  EXPECT_GT(t.total[1], t.total[0]);
  auto ant = make_expert_reward("ant_forward", info);
  b.body_states[grove::model::body_index(0, grove::model::body_state::kLinVel)] = 1.5f;  // the root's x velocity
  EXPECT_FLOAT_EQ(ant->evaluate(b).total[0], 1.5f);
}
