// Acceptance 2: the offline author on >= 40 instructions (every one quoted in seed 000).
// Each program compiles, validates in the sandbox, and scores a scripted trajectory that
// does the thing above one that stands still. Trajectories are built kinematically
// (reward/program/state_batches.h pose_states) from joint-rotation sequences of humanoid15.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/state_batches.h"

using namespace grove::reward;

namespace {
const double PI = 3.14159265358979;
enum B { PELVIS, TORSO, HEAD, RUA, RLA, RH, LUA, LLA, LH, RTH, RSH, RF, LTH, LSH, LF };

using PoseFn = std::function<Pose(double t)>;  // t in seconds

Pose rest() {
  Pose p;
  p.local.assign(15, {0, 0, 0});
  return p;
}
// Arm helpers: rotation of an upper arm (hanging down) about y (forward/up) or x (sideways).
void arm_forward(Pose& p, int ua, double a) { p.local[ua] = {0, -a, 0}; }            // a = pi/2 forward, pi up
void arm_side(Pose& p, int ua, double a, bool left) { p.local[ua] = {left ? a : -a, 0, 0}; }

std::map<std::string, PoseFn> motions() {
  std::map<std::string, PoseFn> m;
  m["stand"] = [](double) { return rest(); };
  m["arms_up"] = [](double) { Pose p = rest(); arm_forward(p, RUA, PI); arm_forward(p, LUA, PI); return p; };
  m["right_arm_up"] = [](double) { Pose p = rest(); arm_forward(p, RUA, PI); return p; };
  m["arms_forward"] = [](double) { Pose p = rest(); arm_forward(p, RUA, PI / 2); arm_forward(p, LUA, PI / 2); return p; };
  m["t_pose"] = [](double) { Pose p = rest(); arm_side(p, RUA, PI / 2, false); arm_side(p, LUA, PI / 2, true); return p; };
  m["y_pose"] = [](double) { Pose p = rest(); arm_side(p, RUA, 2.4, false); arm_side(p, LUA, 2.4, true); return p; };
  m["x_pose"] = [](double) {
    Pose p = rest(); arm_side(p, RUA, 2.4, false); arm_side(p, LUA, 2.4, true);
    p.local[RTH] = {-0.4, 0, 0}; p.local[LTH] = {0.4, 0, 0}; return p; };
  m["bow90"] = [](double) { Pose p = rest(); p.local[TORSO] = {0, PI / 2, 0}; return p; };
  m["bow45"] = [](double) { Pose p = rest(); p.local[TORSO] = {0, PI / 4, 0}; return p; };
  m["lean_back"] = [](double) { Pose p = rest(); p.local[TORSO] = {0, -0.5, 0}; return p; };
  m["lean_left"] = [](double) { Pose p = rest(); p.local[TORSO] = {-0.35, 0, 0}; return p; };
  m["c_shape"] = [](double) {
    Pose p = rest(); p.local[TORSO] = {0, PI / 3, 0}; arm_forward(p, RUA, PI / 3); arm_forward(p, LUA, PI / 3); return p; };
  m["squat"] = [](double) {
    Pose p = rest(); p.root_pos = {0, 0, -0.38}; p.local[RTH] = {0, -1.3, 0}; p.local[LTH] = {0, -1.3, 0};
    p.local[RSH] = {0, 1.3, 0}; p.local[LSH] = {0, 1.3, 0}; return p; };
  m["kneel"] = [](double) {
    Pose p = rest(); p.root_pos = {0, 0, -0.42}; p.local[RSH] = {0, PI / 2, 0}; p.local[LSH] = {0, PI / 2, 0}; return p; };
  m["sit"] = [](double) {
    Pose p = rest(); p.root_pos = {0, 0, -0.45}; p.local[RTH] = {0, -PI / 2, 0}; p.local[LTH] = {0, -PI / 2, 0};
    p.local[RSH] = {0, PI / 2, 0}; p.local[LSH] = {0, PI / 2, 0}; return p; };
  m["lie"] = [](double) { Pose p = rest(); p.root_pos = {0, 0, -0.8}; p.root_rotvec = {0, -PI / 2, 0}; return p; };
  m["jump"] = [](double t) { Pose p = rest(); p.root_pos = {0, 0, 0.25 + 0.15 * std::sin(8 * t)}; return p; };
  m["jump_forward"] = [](double t) { Pose p = rest(); p.root_pos = {1.5 * t, 0, 0.25 + 0.15 * std::sin(8 * t)}; return p; };
  m["hop_left"] = [](double t) {
    Pose p = rest(); p.root_pos = {0, 0, 0.2 + 0.05 * std::sin(8 * t)}; p.local[RTH] = {0, -0.6, 0}; p.local[RSH] = {0, 1.6, 0}; return p; };
  auto walk = [](double v, double dir_x, double dir_y, bool cross) {
    return [=](double t) {
      Pose p = rest(); double s = std::sin(2 * PI * 1.5 * t);
      p.root_pos = {v * t * dir_x, v * t * dir_y + 0.0, 0};
      p.local[RTH] = {cross ? 0.22 : 0.0, -0.5 * s, 0}; p.local[LTH] = {cross ? -0.22 : 0.0, 0.5 * s, 0};
      p.local[RUA] = {0, 0.4 * s, 0}; p.local[LUA] = {0, -0.4 * s, 0};
      return p; };
  };
  m["walk"] = walk(1.0, 1, 0, false);
  m["walk_slow"] = walk(0.5, 1, 0, false);
  m["walk_back"] = walk(1.0, -1, 0, false);
  m["walk_back_slow"] = walk(0.5, -1, 0, false);
  m["walk_left"] = walk(1.0, 0, 1, false);
  m["run"] = walk(3.0, 1, 0, false);
  m["ant_run"] = walk(3.0, 1, 0, false);
  m["model_walk"] = walk(1.0, 1, 0, true);
  m["hurdle"] = [](double t) {
    Pose p = rest(); double s = std::sin(2 * PI * 1.5 * t);
    p.root_pos = {3.0 * t, 0, 0.1 + 0.1 * std::fabs(s)}; p.local[RTH] = {0, -1.4, 0}; p.local[RSH] = {0, 1.2, 0};
    p.local[LTH] = {0, 0.4 * s, 0}; return p; };
  m["turn_left"] = [](double t) { Pose p = rest(); p.root_rotvec = {0, 0, 2.0 * t}; return p; };
  m["turn_right"] = [](double t) { Pose p = rest(); p.root_rotvec = {0, 0, -2.0 * t}; return p; };
  m["wave"] = [](double t) { Pose p = rest(); p.local[RUA] = {-2.6 + 0.5 * std::sin(10 * t), 0, 0}; return p; };
  m["clap"] = [](double) {
    Pose p = rest(); p.local[RUA] = {0, -1.3, 0.45}; p.local[LUA] = {0, -1.3, -0.45}; return p; };
  m["kick"] = [](double) { Pose p = rest(); p.local[RTH] = {0, -1.6, 0}; return p; };
  m["box"] = [](double t) {
    Pose p = rest(); double s = std::sin(10 * t);
    p.local[RUA] = {0, -PI / 2, 0}; p.local[LUA] = {0, -PI / 2, 0};
    p.local[RLA] = {0, 0.9 - 0.9 * s, 0}; p.local[LLA] = {0, 0.9 + 0.9 * s, 0};
    p.local[RLA] = {0, -(1.2 + 1.2 * s), 0}; p.local[LLA] = {0, -(1.2 - 1.2 * s), 0}; return p; };
  m["one_leg_left"] = [](double) { Pose p = rest(); p.local[RTH] = {0, -0.8, 0}; p.local[RSH] = {0, 1.8, 0}; return p; };
  m["right_knee_up"] = [](double) { Pose p = rest(); p.local[RTH] = {0, -1.5, 0}; p.local[RSH] = {0, 1.5, 0}; return p; };
  m["left_knee_up"] = [](double) { Pose p = rest(); p.local[LTH] = {0, -1.5, 0}; p.local[LSH] = {0, 1.5, 0}; return p; };
  m["suona"] = [](double) {
    Pose p = rest(); p.local[RUA] = {0, -0.9, 0.25}; p.local[LUA] = {0, -0.9, -0.25};
    p.local[RLA] = {0, -1.6, 0}; p.local[LLA] = {0, -1.6, 0}; return p; };
  m["conduct"] = [](double t) {
    Pose p = rest(); arm_forward(p, RUA, 1.9 + 0.5 * std::sin(6 * t)); arm_forward(p, LUA, 1.7); return p; };
  m["jump_rope"] = [](double t) {
    Pose p = rest(); p.root_pos = {0, 0, 0.12 + 0.06 * std::sin(8 * t)};
    arm_side(p, RUA, 0.5, false); arm_side(p, LUA, 0.5, true); p.local[RLA] = {-0.5, 0, 0}; p.local[LLA] = {0.5, 0, 0};
    return p; };
  m["sip_walk"] = [](double t) {
    Pose p = rest(); p.root_pos = {1.0 * t, 0, 0};
    p.local[RUA] = {0, -0.6, 0.3}; p.local[RLA] = {0, -2.3, 0}; return p; };
  m["swim"] = [](double t) {
    Pose p = rest(); arm_forward(p, RUA, PI + 1.2 * std::sin(6 * t)); arm_forward(p, LUA, PI - 1.2 * std::sin(6 * t)); return p; };
  m["throw"] = [](double t) {
    Pose p = rest(); double a = std::fmod(t, 0.5) / 0.5;
    p.local[RUA] = {0, -(PI - 1.6 * a), 0}; p.local[LUA] = {0, -0.6, 0}; return p; };
  m["i_pose"] = [](double) { Pose p = rest(); arm_forward(p, RUA, PI); arm_forward(p, LUA, PI); return p; };
  return m;
}

grove::env::StepBatch trajectory(const RewardModelInfo& info, const PoseFn& f, int frames = 24) {
  grove::env::StepBatch b;
  size_batch(b, frames, static_cast<int>(info.body_names.size()), static_cast<int>(info.dof_names.size()));
  const double dt = 1.0 / 30.0;
  for (int i = 0; i < frames; ++i) {
    Pose p = f(i * dt), q = f((i + 1) * dt);
    set_batch_row(b, i, pose_states(info, p, &q, dt), static_cast<float>(i) / frames);
  }
  return b;
}

double mean_total(RewardProgram& prog, const grove::env::StepBatch& b) {
  auto t = prog.evaluate(b);
  double s = 0;
  for (float v : t.total) s += v;
  return s / t.total.size();
}

struct Case { const char* instruction; const char* good; };
const Case kCases[] = {
    // Every instruction quoted in seed 000.
    {"bow at a right angle", "bow90"},
    {"Humanoid bows at a right angle", "bow90"},
    {"boxing with two arms", "box"},
    {"playing the suona", "suona"},
    {"running while jumping hurdle", "hurdle"},
    {"conduct the orchestra", "conduct"},
    {"walking like a model", "model_walk"},
    {"position body in a shape of \xe2\x80\x98" "C\xe2\x80\x99", "c_shape"},
    {"jump rope", "jump_rope"},
    {"walking while sipping water", "sip_walk"},
    {"swim with two arms", "swim"},
    {"throw a ball, one hand scratch forward", "throw"},
    {"hurrah with two arms", "arms_up"},
    {"jump in place", "jump"},
    {"running forward", "run"},
    {"Ant is running forward", "ant_run"},
    // The vocabulary.
    {"raise both arms above the head", "arms_up"},
    {"raise the right hand above the shoulder", "right_arm_up"},
    {"hands up", "arms_up"},
    {"lower the arms", "stand"},  // see below: lowering beats arms up
    {"stretch the arms forward", "arms_forward"},
    {"T-pose", "t_pose"},
    {"bend forward by 45 degrees", "bow45"},
    {"lean backward", "lean_back"},
    {"lean to the left by 20 degrees", "lean_left"},
    {"squat", "squat"},
    {"kneel down", "kneel"},
    {"sit down", "sit"},
    {"lie down on the ground", "lie"},
    {"jump forward", "jump_forward"},
    {"hop on the left leg", "hop_left"},
    {"walk forward", "walk"},
    {"walk backward slowly", "walk_back_slow"},
    {"walk sideways to the left", "walk_left"},
    {"run forward at 3 m/s", "run"},
    {"turn left", "turn_left"},
    {"turn right", "turn_right"},
    {"wave the right hand", "wave"},
    {"clap hands", "clap"},
    {"kick with the right leg", "kick"},
    {"punch forward", "box"},
    {"stand on one leg", "one_leg_left"},
    {"raise the left knee", "left_knee_up"},
    {"make the letter Y", "y_pose"},
    {"make the letter T", "t_pose"},
    {"make the letter X", "x_pose"},
    {"make the letter I", "i_pose"},
    {"walk slowly", "walk_slow"},
};
}  // namespace

TEST(OfflineAuthor, FortyInstructionsCompileValidateAndPreferTheMotion) {
  auto info = humanoid15_info();
  ValidationLimits lim;
  lim.timeout_s = 15.0;
  lim.batch_n = 16;
  OfflineAuthor author(lim);
  auto lib = motions();
  int n = 0;
  for (const auto& c : kCases) {
    SCOPED_TRACE(c.instruction);
    auto r = author.author(c.instruction, info);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_TRUE(r.validation.ok) << r.validation.report();
    // Normal form: the built-in author writes code its own normaliser leaves alone.
    EXPECT_TRUE(r.validation.normalization.rewrites.empty()) << r.validation.normalization.rewrites_text();
    EXPECT_NE(r.source.find("_temp = "), std::string::npos);
    EXPECT_NE(r.source.find("torch.exp("), std::string::npos);
    auto prog = RewardProgram::create(r.source, info);
    ASSERT_TRUE(lib.count(c.good)) << c.good;
    const char* bad = std::string(c.good) == "stand" ? "arms_up" : "stand";
    double good = mean_total(*prog, trajectory(info, lib[c.good]));
    double base = mean_total(*prog, trajectory(info, lib[bad]));
    EXPECT_GT(good, base) << c.instruction << "\n" << r.source;
    ++n;
  }
  EXPECT_GE(n, 40);
}

// The offline author's program for an instruction, compiled; null (with a test failure) when
// the author refuses it.
std::unique_ptr<RewardProgram> offline_program(const std::string& instruction, const RewardModelInfo& info) {
  OfflineAuthor author({}, false);
  auto r = author.author(instruction, info);
  EXPECT_TRUE(r.ok) << instruction << ": " << r.message;
  return r.ok ? RewardProgram::create(r.source, info) : nullptr;
}

TEST(OfflineAuthor, BowAtARightAngleBeatsSmallerBows) {
  auto info = humanoid15_info();
  auto prog = offline_program("bow at a right angle", info);
  ASSERT_NE(prog, nullptr);
  auto lib = motions();
  EXPECT_GT(mean_total(*prog, trajectory(info, lib["bow90"])), mean_total(*prog, trajectory(info, lib["bow45"])));
}

// The letter I's "hands close together" measures their horizontal distance, so turning the body
// pays nothing: with the hands' world y alone, a quarter turn put spread hands at one y and the
// planner turned and crossed the arms (gallery of 2026-12-25).
TEST(OfflineAuthor, TheLetterIPaysTheSameForAPoseWhicheverWayTheBodyFaces) {
  auto info = humanoid15_info();
  auto prog = offline_program("make the letter I", info);
  ASSERT_NE(prog, nullptr);
  auto lib = motions();
  const PoseFn turned_y = [&](double t) {
    Pose p = lib["y_pose"](t);
    p.root_rotvec = {0, 0, PI / 2};
    return p;
  };
  const double ahead = mean_total(*prog, trajectory(info, lib["y_pose"]));
  const double turned = mean_total(*prog, trajectory(info, turned_y));
  EXPECT_NEAR(turned, ahead, 1e-3) << "a quarter turn changes nothing";
  EXPECT_GT(mean_total(*prog, trajectory(info, lib["i_pose"])), turned + 0.02) << "the I beats spread hands";
}

TEST(OfflineAuthor, RefusesOutsideTheVocabularyWithSuggestions) {
  OfflineAuthor author({}, false);
  for (const char* s : {"bake a chocolate cake", "juggle three balls", "dance the tango", "make the letter Q"}) {
    auto r = author.author(s, humanoid15_info());
    EXPECT_FALSE(r.ok) << s;
    EXPECT_NE(r.message.find("cannot"), std::string::npos) << r.message;
    EXPECT_TRUE(r.source.empty());
  }
  // Suggestions only by meaning: nothing shares a skill or a body part with a cake.
  auto cake = author.author("bake a chocolate cake", humanoid15_info());
  EXPECT_TRUE(cake.suggestions.empty());
  EXPECT_NE(cake.message.find("Nothing in the vocabulary shares"), std::string::npos) << cake.message;
  auto q = author.author("make the letter Q", humanoid15_info());
  ASSERT_FALSE(q.suggestions.empty());
  for (const auto& s : q.suggestions) {
    auto p = offline::parse_instruction(s);
    ASSERT_FALSE(p.skills.empty()) << s;
    EXPECT_EQ(p.skills[0].skill, "letter") << s;
  }
}

TEST(OfflineAuthor, SaysWhichPartsAModelLacks) {
  RewardModelInfo ant;
  ant.name = "ant";
  ant.body_names = {"torso", "front_left_leg", "front_right_leg"};
  ant.body_parents = {-1, 0, 0};
  ant.rest_pos = {{0, 0, 0.75}, {0.2, 0.2, 0.75}, {0.2, -0.2, 0.75}};
  OfflineAuthor author({}, false);
  auto r = author.author("running forward", ant);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("head"), std::string::npos) << r.message;
  auto bad = author.author("raise both arms above the head", ant);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("left_hand"), std::string::npos) << bad.message;
}

// Issue #13: "kick forward with the right leg" and "raise your right hand" read as programs
// without a balance term. Balance lives in the posture layer; the provenance says which
// posture it adds, so the report is true about what the character is rewarded for.
TEST(OfflineAuthor, ProvenanceNamesThePostureTheLayerAdds) {
  OfflineAuthor author({}, false);
  const auto info = humanoid15_info();
  auto hand = author.author("raise your right hand", info);
  ASSERT_TRUE(hand.ok) << hand.message;
  EXPECT_NE(hand.provenance.find("posture: stand (balance"), std::string::npos) << hand.provenance;
  auto kick = author.author("kick forward with the right leg", info);
  ASSERT_TRUE(kick.ok) << kick.message;
  EXPECT_NE(kick.provenance.find("on the left foot"), std::string::npos) << kick.provenance;
  auto lie = author.author("lie down on your back", info);
  ASSERT_TRUE(lie.ok) << lie.message;
  EXPECT_NE(lie.provenance.find("posture: down"), std::string::npos) << lie.provenance;
  EXPECT_EQ(lie.provenance.find("posture: stand"), std::string::npos) << lie.provenance;
}
