// Issue #13 acceptance: compounds ("X while Y", "X and Y"), sequences ("X then Y"), the
// body-part family and the new skills produce programs whose components each rank a
// trajectory doing the instruction above ones that do not: the mirror image (the other
// hand or leg: sides bound to the wrong skill would win there), the sequence reversed
// (terms not switched by progress would not see the order), standing, lying. For every
// component: the doing trajectory scores at least as high as every not-doing one and
// clearly higher than at least one; the total beats every not-doing one. Trajectories are
// kinematic humanoid15 poses (reward/program/state_batches.h), as in offline_author_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/program/normalize.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/author/posture_mode.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/state_batches.h"

using namespace grove::reward;

namespace {
const double PI = 3.14159265358979;
enum B { PELVIS, TORSO, HEAD, RUA, RLA, RH, LUA, LLA, LH, RTH, RSH, RF, LTH, LSH, LF };
using PoseFn = std::function<Pose(double t)>;  // t in seconds; the episode lasts kSeconds

const int kFrames = 30;
const double kDt = 1.0 / 30.0;

Pose rest() {
  Pose p;
  p.local.assign(15, {0, 0, 0});
  return p;
}
// The mirror image of a pose: left and right bodies swapped, sideways rotations negated.
Pose mirror(const Pose& in) {
  Pose p = in;
  auto flip = [](std::array<double, 3> r) { return std::array<double, 3>{-r[0], r[1], -r[2]}; };
  const std::pair<int, int> pairs[] = {{RUA, LUA}, {RLA, LLA}, {RH, LH}, {RTH, LTH}, {RSH, LSH}, {RF, LF}};
  for (int i = 0; i < 15; ++i) p.local[i] = flip(in.local[i]);
  for (auto [r, l] : pairs) {
    p.local[r] = flip(in.local[l]);
    p.local[l] = flip(in.local[r]);
  }
  p.root_pos[1] = -in.root_pos[1];
  p.root_rotvec = flip(in.root_rotvec);
  return p;
}

// Poses, each a function of time.
Pose left_wave(double t) { Pose p = rest(); p.local[LUA] = {2.6 + 0.5 * std::sin(10 * t), 0, 0}; return p; }
Pose right_wave(double t) { return mirror(left_wave(t)); }
Pose arms_up(double) { Pose p = rest(); p.local[LUA] = {0, -PI, 0}; p.local[RUA] = {0, -PI, 0}; return p; }
Pose right_knee_bent(double) { Pose p = rest(); p.local[RTH] = {0, -0.3, 0}; p.local[RSH] = {0, 1.3, 0}; return p; }
Pose right_foot_up(Pose p) { p.local[RTH] = {0, -0.8, 0}; p.local[RSH] = {0, 1.8, 0}; return p; }  // standing on the left
Pose akimbo(double) {
  Pose p = rest();
  p.local[RUA] = {-0.5, 0, 0}; p.local[RLA] = {1.2, 0, 0};
  p.local[LUA] = {0.5, 0, 0};  p.local[LLA] = {-1.2, 0, 0};
  return p;
}
// Folded at the hips (137 degrees, legs straight), the arms hanging towards the toes.
Pose toe_touch(double) {
  Pose p = rest();
  p.local[PELVIS] = {0, 2.4, 0};
  p.local[RTH] = {0, -2.4, 0}; p.local[LTH] = {0, -2.4, 0};
  p.local[RUA] = {0, -2.02, 0}; p.local[LUA] = {0, -2.02, 0};
  return p;
}
Pose right_knee_to_chest(double) { Pose p = rest(); p.local[RTH] = {0, -1.9, 0}; p.local[RSH] = {0, 1.9, 0}; return p; }
Pose squat(double) {
  Pose p = rest(); p.root_pos = {0, 0, -0.38}; p.local[RTH] = {0, -1.3, 0}; p.local[LTH] = {0, -1.3, 0};
  p.local[RSH] = {0, 1.3, 0}; p.local[LSH] = {0, 1.3, 0}; return p;
}
Pose walk(double t) {
  Pose p = rest(); double s = std::sin(2 * PI * 1.5 * t);
  p.root_pos = {1.0 * t, 0, 0};
  p.local[RTH] = {0, -0.5 * s, 0}; p.local[LTH] = {0, 0.5 * s, 0};
  return p;
}
Pose clap(Pose p) { p.local[RUA] = {0, -1.3, 0.45}; p.local[LUA] = {0, -1.3, -0.45}; return p; }
Pose turn_left(double t) { Pose p = rest(); p.root_rotvec = {0, 0, 2.0 * t}; return p; }
Pose lie_back(double) { Pose p = rest(); p.root_pos = {0, 0, -0.8}; p.root_rotvec = {0, -PI / 2, 0}; return p; }
Pose lie_front(double) { Pose p = rest(); p.root_pos = {0, 0, -0.8}; p.root_rotvec = {0, PI / 2, 0}; return p; }
Pose stand(double) { return rest(); }

// The first half of the episode one motion, the second half another (time restarts).
PoseFn then(PoseFn a, PoseFn b) {
  const double half = kFrames * kDt / 2;
  return [=](double t) { return t < half ? a(t) : b(t - half); };
}

grove::env::StepBatch trajectory(const RewardModelInfo& info, const PoseFn& f) {
  grove::env::StepBatch b;
  size_batch(b, kFrames, static_cast<int>(info.body_names.size()), static_cast<int>(info.dof_names.size()));
  for (int i = 0; i < kFrames; ++i) {
    Pose p = f(i * kDt), q = f((i + 1) * kDt);
    set_batch_row(b, i, pose_states(info, p, &q, kDt), static_cast<float>(i) / kFrames);
  }
  return b;
}

struct Means {
  double total = 0;
  std::map<std::string, double> comp;
};
Means means(RewardProgram& prog, const grove::env::StepBatch& b) {
  auto t = prog.evaluate(b);
  Means m;
  for (float v : t.total) m.total += v / t.total.size();
  for (size_t c = 0; c < t.names.size(); ++c)
    for (float v : t.values[c]) m.comp[t.names[c]] += v / t.values[c].size();
  return m;
}

struct Case {
  const char* instruction;
  PoseFn doing;
  std::vector<std::pair<const char*, PoseFn>> not_doing;
  size_t min_components;
};

std::vector<Case> cases() {
  auto mirrored = [](PoseFn f) { return [f](double t) { return mirror(f(t)); }; };
  PoseFn wave_one_leg = [](double t) { return right_foot_up(left_wave(t)); };
  PoseFn arm_knee = [](double t) { Pose p = right_knee_bent(t); p.local[LUA] = {0, -PI, 0}; return p; };
  PoseFn clap_walk = [](double t) { return clap(walk(t)); };
  PoseFn clap_stand = [](double t) { return clap(rest()); };
  PoseFn wave_stand = [](double t) { Pose p = left_wave(t); return p; };
  return {
      {"wave with the left hand while standing on one leg", wave_one_leg,
       {{"mirror", mirrored(wave_one_leg)}, {"stand", stand}, {"lie", lie_back}}, 4},
      {"raise the left arm and bend the right knee", arm_knee, {{"mirror", mirrored(arm_knee)}, {"stand", stand}}, 2},
      {"clap your hands while walking forward", clap_walk, {{"walk", walk}, {"clap", clap_stand}, {"fallen", lie_front}}, 3},
      {"stand still and wave with your left hand", wave_stand, {{"mirror", right_wave}, {"walk", walk}}, 3},
      {"put your hands on your hips", akimbo, {{"stand", stand}, {"arms up", arms_up}}, 2},
      {"touch your toes", toe_touch, {{"stand", stand}, {"arms up", arms_up}}, 2},
      {"bring your right knee up to your chest", right_knee_to_chest,
       {{"mirror", mirrored(right_knee_to_chest)}, {"stand", stand}}, 1},
      {"raise both arms then squat", then(arms_up, squat),
       {{"reversed", then(squat, arms_up)}, {"stand", stand}, {"lie", lie_back}}, 4},
      {"walk forward then turn left", then(walk, turn_left), {{"reversed", then(turn_left, walk)}, {"stand", stand}, {"lie", lie_back}}, 3},
      {"wave with the right hand, then wave with the left hand", then(right_wave, left_wave),
       {{"reversed", then(left_wave, right_wave)}, {"stand", stand}}, 4},
      {"lie down on your back", lie_back, {{"on the front", lie_front}, {"stand", stand}}, 2},
      {"stand still", stand, {{"walk", walk}}, 1},
      {"bend the right knee", right_knee_bent, {{"mirror", mirrored(right_knee_bent)}, {"stand", stand}}, 1},
  };
}
}  // namespace

TEST(OfflineCompounds, EachComponentPrefersTheTrajectoryThatDoesIt) {
  auto info = humanoid15_info();
  OfflineAuthor author({}, false);
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.instruction);
    auto r = author.author(c.instruction, info);
    ASSERT_TRUE(r.ok) << r.message;
    auto n = normalize_reward_source(r.source, info);
    EXPECT_TRUE(n.rewrites.empty()) << n.rewrites_text();
    auto prog = RewardProgram::create(r.source, info);
    const Means doing = means(*prog, trajectory(info, c.doing));
    EXPECT_GE(doing.comp.size(), c.min_components) << r.source;
    std::map<std::string, Means> nd;
    for (const auto& [name, f] : c.not_doing) {
      nd[name] = means(*prog, trajectory(info, f));
      EXPECT_GT(doing.total, nd[name].total + 0.05) << "total vs " << name << "\n" << r.source;
    }
    for (const auto& [comp, v] : doing.comp) {
      bool clearly = false;
      for (const auto& [name, m] : nd) {
        EXPECT_GE(v, m.comp.at(comp) - 0.02) << comp << " scores " << name << " above doing it\n" << r.source;
        clearly |= v > m.comp.at(comp) + 0.05;
      }
      EXPECT_TRUE(clearly) << comp << " (" << v << ") does not tell doing from not doing\n" << r.source;
    }
  }
}

TEST(OfflineCompounds, SequencesSwitchTermsByProgress) {
  auto info = humanoid15_info();
  OfflineAuthor author({}, false);
  auto r = author.author("raise both arms then squat", info);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.source.find("step1_active = (progress < 0.5).float()"), std::string::npos) << r.source;
  EXPECT_NE(r.source.find("step2_active = (progress >= 0.5).float()"), std::string::npos) << r.source;
  EXPECT_NE(r.provenance.find("[step 2]"), std::string::npos) << r.provenance;
  // Early in the episode only step 1's terms count: arms up scores, a squat does not.
  auto prog = RewardProgram::create(r.source, info);
  grove::env::StepBatch early;
  size_batch(early, 2, 15, static_cast<int>(info.dof_names.size()));
  set_batch_row(early, 0, pose_states(info, arms_up(0)), 0.1f);
  set_batch_row(early, 1, pose_states(info, squat(0)), 0.1f);
  auto t = prog->evaluate(early);
  EXPECT_GT(t.total[0], t.total[1] + 0.3);
  grove::env::StepBatch late = early;
  set_batch_row(late, 0, pose_states(info, arms_up(0)), 0.9f);
  set_batch_row(late, 1, pose_states(info, squat(0)), 0.9f);
  t = prog->evaluate(late);
  EXPECT_GT(t.total[1], t.total[0] + 0.2);
}

TEST(OfflineCompounds, SidesBindToTheirOwnSkill) {
  auto p = offline::parse_instruction("wave with the left hand while standing on the right leg");
  ASSERT_EQ(p.skills.size(), 2u);
  for (const auto& c : p.skills) {
    if (c.skill == "wave") EXPECT_EQ(c.side, "left");
    else EXPECT_EQ(c.side, "right") << c.skill;
  }
  auto q = offline::parse_instruction("raise the left arm and bend the right knee");
  ASSERT_EQ(q.skills.size(), 2u);
  EXPECT_EQ(q.skills[0].skill, "raise_arms");
  EXPECT_EQ(q.skills[0].side, "left");
  EXPECT_EQ(q.skills[1].skill, "bend_knee");
  EXPECT_EQ(q.skills[1].side, "right");
  // A side that fits no skill of its clause is reported, not given to another clause.
  auto bad = offline::parse_instruction("stand on one leg and clap with the left foot");
  EXPECT_FALSE(bad.unknown_words.empty());
}

// The new skills and the body-part family have posture modes (posture_mode.h): the
// posture layer must not ask for head height while touching the toes.
TEST(OfflineCompounds, NewSkillsHavePostureModes) {
  EXPECT_EQ(posture_for_instruction("touch your toes"), PostureMode::Lower);
  EXPECT_EQ(posture_for_instruction("put your palms on the floor"), PostureMode::Lower);
  EXPECT_EQ(posture_for_instruction("put your hands on your hips"), PostureMode::Stand);
  EXPECT_EQ(posture_for_instruction("bring your right knee to your chest"), PostureMode::Stand);
  EXPECT_EQ(posture_for_instruction("stand still"), PostureMode::Stand);
  EXPECT_EQ(posture_for_instruction("bend the right knee"), PostureMode::Stand);
  EXPECT_EQ(posture_for_instruction("lie down on your back"), PostureMode::Down);
  EXPECT_EQ(posture_for_instruction("raise your arms then squat"), PostureMode::Lower);
  EXPECT_EQ(posture_for_instruction("wave with the left hand while standing on one leg"), PostureMode::Stand);
}
