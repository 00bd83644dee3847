// The posture layer: standing scores above leaning, falling and lying; the gate opens only
// while the character is up; the mode picks the terms; skills that go down get none.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/env/step_batch.h"
#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"
#include "engine/reward/combined_reward.h"
#include "engine/reward/posture_reward.h"
#include "engine/model/body_state.h"

namespace grove::reward {
namespace {

model::ModelSpec humanoid15() { return model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml"); }

// Body states of `spec` with its defined joint angles, the root at `pos`, rotated by
// `angle` about the y axis (a lean forward; pi/2 lies on the face).
std::vector<float> pose(const model::ModelSpec& spec, double angle, model::Vec3 pos) {
  const model::Quat q{std::cos(angle / 2), 0, std::sin(angle / 2), 0};
  return model::forward_kinematics(spec, model::default_dof_positions(spec), pos, q);
}

env::StepBatch batch_of(const model::ModelSpec& spec, const std::vector<std::vector<float>>& states) {
  // Sized by hand: grove_reward uses env/step_batch.h header-only.
  env::StepBatch b;
  b.n = static_cast<int>(states.size());
  b.bodies = static_cast<int>(spec.bodies.size());
  b.dofs = spec.dof_count() - 6;
  b.body_states.assign(static_cast<size_t>(b.n) * b.bodies * model::kBodyStateWidth, 0.0f);
  b.dof_pos.assign(static_cast<size_t>(b.n) * b.dofs, 0.0f);
  b.dof_vel.assign(static_cast<size_t>(b.n) * b.dofs, 0.0f);
  b.contacts.assign(static_cast<size_t>(b.n) * b.bodies, 0.0f);
  b.progress.assign(static_cast<size_t>(b.n), 0.0f);
  for (size_t i = 0; i < states.size(); ++i)
    std::copy(states[i].begin(), states[i].end(), b.body_states.begin() + static_cast<long>(i * states[i].size()));
  return b;
}

size_t index_of(const env::RewardTerms& t, const std::string& name) {
  for (size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i] == name) return i;
  ADD_FAILURE() << "no component " << name;
  return 0;
}

TEST(PostureReward, StandingScoresAboveLeaningAndLyingAndOnlyStandingOpensTheGate) {
  const model::ModelSpec spec = humanoid15();
  auto posture = make_posture_reward(spec, "raise both arms above your head");
  ASSERT_NE(posture, nullptr);
  EXPECT_EQ(posture->mode(), PostureMode::Stand);
  const model::Vec3 root = spec.bodies[0].pos;
  // Standing; leaning 25 degrees forward about the feet; lying on the back at floor level.
  const double lean = 25 * M_PI / 180;
  const double hip = root[2] - 0.075;
  const std::vector<float> standing = pose(spec, 0.0, root);
  const std::vector<float> leaning = pose(spec, lean, {root[0] + hip * std::sin(lean), root[1], root[2] * std::cos(lean)});
  const std::vector<float> lying = pose(spec, -M_PI / 2, {root[0], root[1], 0.12});
  env::StepBatch b = batch_of(spec, {standing, leaning, lying});
  // The lying body touches the floor with its trunk.
  b.contacts[2 * b.bodies + 0] = 1.0f;
  const env::RewardTerms t = posture->evaluate(b);
  ASSERT_EQ(t.total.size(), 3u);
  EXPECT_GT(t.total[0], 0.9f);
  EXPECT_GT(t.total[0], t.total[1] + 0.1f);
  EXPECT_GT(t.total[1], t.total[2]);
  const size_t up = index_of(t, "up");
  EXPECT_EQ(up, t.names.size() - 1) << "the gate is the last component";
  EXPECT_GT(t.values[up][0], 0.95f);
  EXPECT_LT(t.values[up][1], 0.3f) << "a 25-degree lean is a fall under way";
  EXPECT_LT(t.values[up][2], 0.01f);
  EXPECT_NEAR(t.values[index_of(t, "head_height")][0], 1.0f, 1e-4);
  EXPECT_LT(t.values[index_of(t, "head_height")][2], 0.01f);
}

TEST(PostureReward, ModesPickTheirTermsAndSkillsThatGoDownGetNone) {
  const model::ModelSpec spec = humanoid15();
  auto names = [&](const char* instruction) {
    auto p = make_posture_reward(spec, instruction);
    return p ? p->component_names() : std::vector<std::string>{};
  };
  const auto stand = names("wave the right hand");
  EXPECT_NE(std::find(stand.begin(), stand.end(), "balance"), stand.end());
  EXPECT_NE(std::find(stand.begin(), stand.end(), "head_height"), stand.end());
  const auto lower = names("bow at a right angle");
  EXPECT_EQ(std::find(lower.begin(), lower.end(), "head_height"), lower.end()) << "a bow lowers the head";
  EXPECT_NE(std::find(lower.begin(), lower.end(), "balance"), lower.end());
  const auto move = names("walk forward");
  EXPECT_EQ(std::find(move.begin(), move.end(), "com_velocity"), move.end()) << "walking moves the CoM";
  std::string why;
  EXPECT_EQ(make_posture_reward(spec, "lie down on your back", &why), nullptr);
  EXPECT_NE(why.find("down"), std::string::npos) << why;
  EXPECT_EQ(posture_for_instruction("sit on the floor"), PostureMode::Down);
  EXPECT_EQ(posture_for_instruction("jump in place"), PostureMode::Airborne);
  // The letter C bends forward (a lowering skill); the other letters stand.
  EXPECT_EQ(posture_for_instruction("make the letter C"), PostureMode::Lower);
  EXPECT_EQ(posture_for_instruction("make the letter I"), PostureMode::Stand);
  // Open-vocabulary words that leave standing (no offline parse).
  EXPECT_EQ(posture_for_instruction("do a cartwheel and then roll on the floor"), PostureMode::Down);
}

TEST(PostureReward, SingleSupportSkillsBalanceOverTheStanceFoot) {
  EXPECT_EQ(support_side_for_instruction("stand on one leg"), "left");
  EXPECT_EQ(support_side_for_instruction("stand on the right leg"), "right");
  EXPECT_EQ(support_side_for_instruction("kick with the left leg"), "right");
  EXPECT_EQ(support_side_for_instruction("raise the right knee"), "left");
  EXPECT_EQ(support_side_for_instruction("hop on the right leg"), "right");
  EXPECT_EQ(support_side_for_instruction("raise both arms above your head"), "");
  EXPECT_EQ(support_side_for_instruction("bend the right knee"), "") << "both feet may stay down";
  EXPECT_EQ(support_side_for_instruction("kick with the left leg and kick with the right leg"), "")
      << "two skills on different feet";
  const model::ModelSpec spec = humanoid15();
  auto both = make_posture_reward(spec, "raise both arms above your head");
  auto one = make_posture_reward(spec, "stand on one leg");
  ASSERT_NE(both, nullptr);
  ASSERT_NE(one, nullptr);
  EXPECT_EQ(both->support_foot(), -1);
  // In the defined pose the CoM is between the feet: centred for two feet, half the stance
  // width from the stance foot for one.
  const env::StepBatch b = batch_of(spec, {pose(spec, 0.0, spec.bodies[0].pos)});
  const PostureFigures f2 = posture_figures(both->model(), b, 0, both->support_foot());
  const PostureFigures f1 = posture_figures(one->model(), b, 0, one->support_foot());
  EXPECT_LT(f2.capture_distance, 0.05);
  // The CoM sits a little behind the soles' centres: sideways half the stance width.
  EXPECT_NEAR(f1.capture_distance, std::hypot(0.5 * one->model().rest_stance_width, f2.capture_distance), 0.01);
  EXPECT_GT(f1.capture_distance, f2.capture_distance + 0.04);
  // A foot raised 10 cm over the other: a stance error for a skill on both feet, none for
  // the stance foot's skill.
  env::StepBatch lifted = b;
  const int rf = one->model().right_foot;
  lifted.body_states[model::body_index(static_cast<size_t>(rf), model::body_state::kPos + 2)] += 0.10f;
  const PostureFigures s2 = posture_figures(both->model(), lifted, 0, both->support_foot());
  const PostureFigures s1 = posture_figures(one->model(), lifted, 0, one->support_foot());
  EXPECT_NEAR(s2.stance_error - f2.stance_error, 2.0 * (0.10 - 0.02), 0.01);
  EXPECT_NEAR(s1.stance_error, f1.stance_error, 1e-6);
}

// A skill on both feet balances over the centre of both, whichever touches: a foot that
// skims off the floor for a frame must not move the target by half a stance (T-pose and
// "make the letter T" fell chasing it).
TEST(PostureReward, TwoFootSkillsBalanceOverBothFeetWhicheverTouches) {
  const model::ModelSpec spec = humanoid15();
  auto both = make_posture_reward(spec, "T-pose");
  ASSERT_NE(both, nullptr);
  env::StepBatch b = batch_of(spec, {pose(spec, 0.0, spec.bodies[0].pos)});
  const int lf = both->model().left_foot, rf = both->model().right_foot;
  b.contacts[static_cast<size_t>(lf)] = b.contacts[static_cast<size_t>(rf)] = 1.0f;
  const PostureFigures down = posture_figures(both->model(), b, 0, both->support_foot());
  b.contacts[static_cast<size_t>(lf)] = 0.0f;  // the left foot skims off
  const PostureFigures skim = posture_figures(both->model(), b, 0, both->support_foot());
  EXPECT_NEAR(skim.capture_distance, down.capture_distance, 1e-6);
  EXPECT_LT(down.capture_distance, 0.05);
}

// "Make the letter X" asks for the feet wide apart: the stance term holds that width
// instead of pulling the feet back to the defined pose's.
TEST(PostureReward, AWideStanceSkillHoldsItsWidth) {
  const model::ModelSpec spec = humanoid15();
  auto x = make_posture_reward(spec, "make the letter X");
  auto t = make_posture_reward(spec, "make the letter T");
  ASSERT_NE(x, nullptr);
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(x->model().target_stance_width, kLetterXFeetApart, 1e-9);
  EXPECT_NEAR(t->model().target_stance_width, t->model().rest_stance_width, 1e-9);
  // Feet moved apart sideways to the X's width: no stance error for the X, a large one for the T.
  env::StepBatch b = batch_of(spec, {pose(spec, 0.0, spec.bodies[0].pos)});
  const int lf = x->model().left_foot, rf = x->model().right_foot;
  b.contacts[static_cast<size_t>(lf)] = b.contacts[static_cast<size_t>(rf)] = 1.0f;
  const double extra = 0.5 * (kLetterXFeetApart - x->model().rest_stance_width);
  const float side = b.body_states[model::body_index(static_cast<size_t>(lf), 1)] >
                             b.body_states[model::body_index(static_cast<size_t>(rf), 1)]
                         ? 1.0f
                         : -1.0f;
  b.body_states[model::body_index(static_cast<size_t>(lf), 1)] += side * static_cast<float>(extra);
  b.body_states[model::body_index(static_cast<size_t>(rf), 1)] -= side * static_cast<float>(extra);
  const PostureFigures fx = posture_figures(x->model(), b, 0, x->support_foot());
  const PostureFigures ft = posture_figures(t->model(), b, 0, t->support_foot());
  EXPECT_NEAR(fx.stance_width, kLetterXFeetApart, 0.02);
  EXPECT_LT(fx.stance_error, 0.03);
  EXPECT_GT(ft.stance_error, 0.2);
}

TEST(PostureReward, AModelWithoutHeadAndFeetGetsNoneWithTheReason) {
  const model::ModelSpec cart = model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/cartpole.xml");
  std::string why;
  EXPECT_EQ(make_posture_reward(cart, "raise both arms above your head", &why), nullptr);
  EXPECT_NE(why.find("no head and two feet"), std::string::npos) << why;
}

// A constant language term, to see what the combined reward does with it.
class Constant : public env::BatchReward {
 public:
  env::RewardTerms evaluate(const env::StepBatch& b) override {
    env::RewardTerms t;
    t.total.assign(static_cast<size_t>(b.n), 1.0f);
    t.names = {"arms_up"};
    t.values = {t.total};
    return t;
  }
  std::vector<std::string> component_names() const override { return {"arms_up"}; }
};

TEST(PostureReward, TheCombinedRewardGatesTheSkillByUpAndAddsThePostureTerm) {
  const model::ModelSpec spec = humanoid15();
  const model::Vec3 root = spec.bodies[0].pos;
  env::StepBatch b = batch_of(spec, {pose(spec, 0.0, root), pose(spec, -M_PI / 2, {root[0], root[1], 0.12})});
  b.contacts[b.bodies + 0] = 1.0f;
  RewardWeights w;
  w.posture = 2.0;
  CombinedReward c(std::make_shared<Constant>(), w);
  const env::RewardTerms before = c.evaluate(b);
  EXPECT_FLOAT_EQ(before.total[0], before.total[1]) << "without a posture layer a fall scores like standing";
  auto posture = make_posture_reward(spec, "raise both arms above your head");
  c.set_posture(posture);
  const env::RewardTerms t = c.evaluate(b);
  const env::RewardTerms p = posture->evaluate(b);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(t.total[i], p.values.back()[i] * 1.0f + 2.0f * p.total[i], 1e-5) << "row " << i;
  EXPECT_GT(t.total[0], 2.5f);
  EXPECT_LT(t.total[1] - 2.0f * p.total[1], 0.01f) << "arms up while lying earns nothing";
  EXPECT_LT(t.total[1], 0.2f * t.total[0]);
  EXPECT_NE(std::find(t.names.begin(), t.names.end(), "posture/balance"), t.names.end());
  EXPECT_NE(std::find(t.names.begin(), t.names.end(), "posture"), t.names.end());
}

}  // namespace
}  // namespace grove::reward
