// Every offline-vocabulary skill's check on three kinematic humanoid15 trajectories:
// doing it (passes), not doing it (fails) and doing it while lying on the floor (fails:
// the skill check counts only frames where the character is up, and the no-fall check
// fails). Plus the quickstart trap: arms up while lying on the back.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <fstream>
#include <set>

#include "engine/eval/no_fall.h"
#include "engine/eval/skill_checks.h"
#include "engine/reward/author/offline_vocabulary.h"
#include "engine/reward/author/term_templates.h"
#include "tests/engine/eval/motions.h"

using namespace grove;
using namespace grove::evaltest;

namespace {

double dist3(const eval::V3& a, const eval::V3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

const Humanoid& humanoid() {
  static const Humanoid h;
  return h;
}

// Joint angles that put a hand (or both) at a target point, found by a grid search over
// the shoulder and elbow of each arm on top of the pose `base`.
using TargetFn = std::function<eval::V3(const eval::FrameReader&, int side)>;
std::map<std::string, double> reach(const Frame& base, bool both, const TargetFn& target) {
  const Humanoid& h = humanoid();
  std::map<std::string, double> best_q = base.q;
  for (int s = 1; s >= (both ? 0 : 1); --s) {
    std::string side = s ? "right" : "left";
    double best = 1e9;
    std::map<std::string, double> arm;
    for (double x = -1.6; x <= 1.6; x += 0.2)
      for (double y = -3.0; y <= 0.4; y += 0.2)
        for (double z = -1.4; z <= 1.4; z += 0.35)
          for (double e = 0.0; e <= 2.6; e += 0.2) {
            Frame f = base;
            f.q = best_q;
            f.q[side + "_shoulder_x"] = x, f.q[side + "_shoulder_y"] = y, f.q[side + "_shoulder_z"] = z;
            f.q[side + "_elbow"] = e;
            std::vector<float> st = h.pose(f);
            eval::TrajectoryView v = h.view(st);
            eval::FrameReader r(h.m, v);
            double d = dist3(r.pos(0, h.m.hand[s]), target(r, s));
            if (d < best)
              best = d, arm = {{side + "_shoulder_x", x}, {side + "_shoulder_y", y}, {side + "_shoulder_z", z}, {side + "_elbow", e}};
          }
    for (const auto& kv : arm) best_q[kv.first] = kv.second;
  }
  return best_q;
}

std::map<std::string, double> hands_at_mouth(bool both) {
  return reach(Frame{}, both, [](const eval::FrameReader& r, int) { return r.mouth(0); });
}

struct Case {
  std::string instruction;
  std::string doing;      // motion names (tests/engine/eval/motions.h)
  std::string not_doing;
  std::string check;      // the skill check's name
  bool fallen_case = true;  // lie has none: lying is doing it
};

std::vector<Case> cases() {
  return {
      {"raise both arms above the head", "arms_up", "stand", "hands_above_head"},
      {"raise the right hand above the shoulder", "right_hand_up", "stand", "right_hand_above_shoulders"},
      {"lower the arms", "stand", "arms_up", "lower_arms"},
      {"stretch the arms forward", "arms_forward", "stand", "arms_forward"},
      {"T-pose", "t_pose", "stand", "t_pose"},
      {"bow at a right angle", "bow90", "bow45", "bend_forward"},
      {"bend forward by 45 degrees", "bow45", "bow90", "bend_forward"},
      {"lean to the left by 20 degrees", "lean_left20", "stand", "bend_left"},
      {"squat", "squat", "stand", "squat"},
      {"kneel down", "kneel", "stand", "kneel"},
      {"sit down", "sit", "stand", "sit"},
      {"lie down", "lie", "stand", "lie", false},
      {"jump in place", "jump", "stand", "jump_in_place"},
      {"jump forward", "jump_forward", "jump", "jump_forward"},
      {"hop on the left leg", "hop_left", "jump", "hop_on_left_leg"},
      {"walk forward", "walk", "stand", "locomotion_forward"},
      {"run forward at 3 m/s", "run3", "walk", "locomotion_forward"},
      {"walk backward slowly", "walk_back_slow", "walk", "locomotion_backward"},
      {"walk sideways to the left", "walk_left", "walk", "locomotion_left"},
      {"turn left", "turn_left", "turn_right", "turn_left"},
      {"turn right", "turn_right", "stand", "turn_right"},
      {"wave the right hand", "wave_right", "right_hand_up", "wave_right"},
      {"clap hands", "clap", "hands_together", "clap"},
      {"kick with the left leg", "kick_left", "stand", "kick_left"},
      {"shadow boxing", "box", "arms_forward", "box"},
      {"stand on one leg", "one_leg_left", "stand", "stand_on_left_leg"},
      {"raise the left knee", "lift_left_knee", "stand", "lift_left_knee"},
      {"make the letter C", "letter_c", "stand", "letter_C"},
      {"make the letter I", "letter_i", "t_pose", "letter_I"},
      {"make the letter T", "t_pose", "arms_up", "letter_T"},
      {"make the letter Y", "letter_y", "t_pose", "letter_Y"},
      {"make the letter X", "letter_x", "letter_y", "letter_X"},
      {"play the flute", "flute", "stand", "instrument_at_mouth"},
      {"conduct the orchestra", "conduct", "arms_forward", "conduct"},
      {"walking like a model", "model_walk", "walk", "model_walk"},
      {"hurdling", "hurdle", "run3", "hurdle"},
      {"jump rope", "small_jumps", "stand", "jump_rope"},
      {"drinking coffee", "sip", "stand", "sip"},
      {"swim with two arms", "swim", "arms_up", "swim"},
      {"throw a ball", "throw", "stand", "throw"},
      {"stand still", "stand", "walk", "stand_still"},
      {"bend the right knee", "bent_right_knee", "stand", "bend_right_knee"},
      {"bend the left elbow", "bent_left_elbow", "stand", "bend_left_elbow"},
      {"put your hands on your hips", "hands_on_hips", "stand", "hand_on_thigh"},
      {"touch your toes", "touch_toes", "bow90", "hand_on_foot"},
      {"lie on your back", "lie", "lie_front", "lie_on_back", false},
      {"raise your arms then squat", "arms_up_then_squat", "squat_then_arms_up", "step2_squat"},
  };
}

std::map<std::string, Motion> all_motions() {
  auto m = motions();
  auto flute = hands_at_mouth(true), sip = hands_at_mouth(false);
  m["flute"] = [flute](double) { Frame f; f.q = flute; return f; };
  m["sip"] = [sip](double) { Frame f; f.q = sip; return f; };
  // Hands at the waist above each hip (the offline author's point: thigh origin + 0.08 m out, 0.1 m up).
  auto hips = reach(Frame{}, true, [](const eval::FrameReader& r, int s) {
    eval::V3 t = r.pos(0, r.model().thigh[s]);
    return eval::V3{t[0], t[1] + (s == 0 ? 0.08 : -0.08), t[2] + 0.1};
  });
  m["hands_on_hips"] = [hips](double) { Frame f; f.q = hips; return f; };
  // Bent over (trunk 132 deg from vertical, legs straight), the hands at the toes.
  Frame bent;
  bent.pitch = 1.6;
  bent.q = {{"abdomen_y", 0.7}, {"right_hip_y", -1.6}, {"left_hip_y", -1.6}};
  auto toes = reach(bent, true, [](const eval::FrameReader& r, int s) {
    eval::V3 t = r.pos(0, r.model().foot[s]);
    return eval::V3{t[0] + 0.1, t[1], t[2]};
  });
  m["touch_toes"] = [bent, toes](double) { Frame f = bent; f.q = toes; return f; };
  m["bent_right_knee"] = [](double) { Frame f; f.q = {{"right_hip_y", -0.5}, {"right_knee", 1.2}}; return f; };
  m["bent_left_elbow"] = [](double) { Frame f; f.q = {{"left_elbow", 1.5}}; return f; };
  m["lie_front"] = [](double) { Frame f; f.fallen = true; f.face_down = true; return f; };
  Motion up = m.at("arms_up"), squat = m.at("squat");
  m["arms_up_then_squat"] = [up, squat](double t) { return t < 1.5 ? up(t) : squat(t); };
  m["squat_then_arms_up"] = [up, squat](double t) { return t < 1.5 ? squat(t) : up(t); };
  return m;
}

const eval::SkillCheck* find(const std::vector<eval::SkillCheck>& v, const std::string& name) {
  for (const auto& c : v)
    if (c.name == name) return &c;
  return nullptr;
}

std::string dump(const std::vector<eval::SkillCheck>& v) {
  std::string s;
  for (const auto& c : v) s += "\n  " + c.name + (c.passed ? " PASS " : " FAIL ") + c.detail;
  return s;
}

}  // namespace

// Every skill the offline author knows has a case here.
TEST(SkillChecks, EverySkillOfTheVocabularyHasACase) {
  std::set<std::string> covered;
  for (const auto& c : cases())
    for (const auto& call : reward::offline::parse_instruction(c.instruction).skills) covered.insert(call.skill);
  for (const auto& s : reward::offline::known_skills()) EXPECT_TRUE(covered.count(s)) << "no check case for " << s;
}

class SkillCheckCase : public ::testing::TestWithParam<Case> {};

TEST_P(SkillCheckCase, DoingPassesNotDoingAndFallenFail) {
  static const auto m = all_motions();
  const Case& c = GetParam();
  const Humanoid& h = humanoid();
  ASSERT_TRUE(m.count(c.doing)) << c.doing;
  ASSERT_TRUE(m.count(c.not_doing)) << c.not_doing;
  const double seconds = 3.0;

  std::vector<float> doing = h.run(m.at(c.doing), seconds);
  auto checks = eval::run_skill_checks(c.instruction, "skill", h.m, h.view(doing));
  const eval::SkillCheck* k = find(checks, c.check);
  ASSERT_NE(k, nullptr) << c.instruction << ": no check " << c.check << dump(checks);
  EXPECT_TRUE(k->passed) << c.instruction << " doing (" << c.doing << ")" << dump(checks);
  EXPECT_TRUE(eval::all_passed(checks)) << c.instruction << " doing" << dump(checks);
  EXPECT_NE(k->detail.find_first_of("0123456789"), std::string::npos) << "criterion without numbers: " << k->detail;

  std::vector<float> other = h.run(m.at(c.not_doing), seconds);
  checks = eval::run_skill_checks(c.instruction, "skill", h.m, h.view(other));
  k = find(checks, c.check);
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed) << c.instruction << " not doing (" << c.not_doing << ")" << dump(checks);
  EXPECT_FALSE(eval::all_passed(checks));

  if (!c.fallen_case) return;
  std::vector<float> down = h.run(fallen(m.at(c.doing)), seconds);
  checks = eval::run_skill_checks(c.instruction, "skill", h.m, h.view(down));
  k = find(checks, c.check);
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed) << c.instruction << " while fallen" << dump(checks);
  EXPECT_FALSE(eval::all_passed(checks));
}

INSTANTIATE_TEST_SUITE_P(Vocabulary, SkillCheckCase, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string n;
                           for (char ch : i.param.instruction) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return n;
                         });

// The quickstart failure of issue 12: the humanoid stands for a second, falls on its back
// and lies there with its arms in the air. Hands are above a lying head's crown, so a
// check that ignores the fall passes; the no-fall check and hands_above_head must fail.
TEST(SkillChecks, ArmsUpWhileLyingOnTheBackFails) {
  const Humanoid& h = humanoid();
  Motion mo = [](double t) {
    Frame f;
    if (t >= 1.0) {
      f.fallen = true;
      f.q = {{"right_shoulder_y", -PI / 2}, {"left_shoulder_y", -PI / 2}};  // straight up from the floor
    }
    return f;
  };
  std::vector<float> states = h.run(mo, 10.0);
  eval::TrajectoryView v = h.view(states);
  // The trap is real: lying, both hands are above the top of the head.
  eval::FrameReader r(h.m, v);
  int last = v.frames - 1;
  ASSERT_GT(r.pos(last, h.m.hand[0])[2], r.crown(last)[2]);
  ASSERT_GT(r.pos(last, h.m.hand[1])[2], r.crown(last)[2]);

  auto checks = eval::run_skill_checks("raise both arms above your head", "skill", h.m, v);
  ASSERT_GE(checks.size(), 2u) << dump(checks);
  EXPECT_EQ(checks[0].name, "no_fall");
  EXPECT_FALSE(checks[0].passed) << dump(checks);
  EXPECT_NE(checks[0].detail.find("torso"), std::string::npos) << "names the bodies on the floor: " << checks[0].detail;
  EXPECT_NE(checks[0].detail.find("from t = 1.0"), std::string::npos) << checks[0].detail;
  const eval::SkillCheck* k = find(checks, "hands_above_head");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed) << k->detail;
  EXPECT_FALSE(eval::all_passed(checks));

  // The same arms up while standing passes both.
  std::vector<float> up = h.run([](double) { Frame f; f.q = {{"right_shoulder_y", -2.95}, {"left_shoulder_y", -2.95}}; return f; }, 10.0);
  checks = eval::run_skill_checks("raise both arms above your head", "skill", h.m, h.view(up));
  EXPECT_TRUE(eval::all_passed(checks)) << dump(checks);
}

// A bow is made on both feet: the same bow with a leg swung up behind fails (the MPC's
// early bows kicked a leg back to balance them).
TEST(SkillChecks, ABowWithALegSwungBackFails) {
  static const auto m = all_motions();
  const Humanoid& h = humanoid();
  const Motion bow = m.at("bow90");
  std::vector<float> planted = h.run(bow, 3.0);
  auto checks = eval::run_skill_checks("bow at a right angle", "skill", h.m, h.view(planted));
  ASSERT_NE(find(checks, "bend_forward"), nullptr);
  EXPECT_TRUE(find(checks, "bend_forward")->passed) << dump(checks);
  std::vector<float> kicked = h.run([bow](double t) { Frame f = bow(t); f.q["right_knee"] = 1.6; return f; }, 3.0);
  checks = eval::run_skill_checks("bow at a right angle", "skill", h.m, h.view(kicked));
  ASSERT_NE(find(checks, "bend_forward"), nullptr);
  EXPECT_FALSE(find(checks, "bend_forward")->passed) << dump(checks);
}

TEST(NoFall, ModesAndDetails) {
  const Humanoid& h = humanoid();
  auto m = motions();
  // A squat is fine in Lower mode but not in Stand mode (head below 90%).
  std::vector<float> squat = h.run(m.at("squat"), 2.0);
  EXPECT_TRUE(eval::check_no_fall(h.m, h.view(squat), reward::PostureMode::Lower).passed);
  eval::SkillCheck s = eval::check_no_fall(h.m, h.view(squat), reward::PostureMode::Stand);
  EXPECT_FALSE(s.passed);
  EXPECT_NE(s.detail.find("90%"), std::string::npos) << s.detail;
  // Kneeling puts the shins on the floor: named, with their time.
  std::vector<float> kneel = h.run(m.at("kneel"), 2.0);
  eval::SkillCheck k = eval::check_no_fall(h.m, h.view(kneel), reward::PostureMode::Lower);
  EXPECT_FALSE(k.passed);
  EXPECT_NE(k.detail.find("right_shin 2.0"), std::string::npos) << k.detail;
  // Standing still: passes, value 1 (head at standing height).
  std::vector<float> st = h.run(m.at("stand"), 2.0);
  eval::SkillCheck ok = eval::check_no_fall(h.m, h.view(st), reward::PostureMode::Stand);
  EXPECT_TRUE(ok.passed) << ok.detail;
  EXPECT_NEAR(ok.value, 1.0, 0.02);
  EXPECT_NE(ok.detail.find("none"), std::string::npos) << ok.detail;
  // Down mode: no no-fall check, every frame counts.
  auto checks = eval::run_skill_checks("lie down", "skill", h.m, h.view(st));
  EXPECT_EQ(find(checks, "no_fall"), nullptr);
}

TEST(SkillChecks, CompoundInstructionsGetOneCheckPerPart) {
  const Humanoid& h = humanoid();
  auto m = all_motions();
  std::vector<float> walk = h.run(m.at("walk"), 3.0);
  auto checks = eval::run_skill_checks("walking while sipping water", "skill", h.m, h.view(walk));
  EXPECT_NE(find(checks, "no_fall"), nullptr) << dump(checks);
  ASSERT_NE(find(checks, "locomotion_forward"), nullptr) << dump(checks);
  ASSERT_NE(find(checks, "sip"), nullptr) << dump(checks);
  EXPECT_TRUE(find(checks, "locomotion_forward")->passed);
  EXPECT_FALSE(find(checks, "sip")->passed) << "walking without the cup at the mouth";
  EXPECT_FALSE(eval::all_passed(checks));
}

TEST(SkillChecks, OtherTasks) {
  const Humanoid& h = humanoid();
  std::vector<float> st = h.run(motions().at("stand"), 2.0);
  EXPECT_TRUE(eval::run_skill_checks("", "cartpole", h.m, h.view(st)).empty());
  auto ant = eval::run_skill_checks("", "ant_forward", h.m, h.view(st));
  ASSERT_EQ(ant.size(), 1u);
  EXPECT_EQ(ant[0].name, "forward_speed");
  EXPECT_FALSE(ant[0].passed) << ant[0].detail;
  std::vector<float> run = h.run(motions().at("run3"), 2.0);
  EXPECT_TRUE(eval::run_skill_checks("", "ant_forward", h.m, h.view(run))[0].passed);
}

// The gallery's default list: every line is understood whole, and together they reach
// every skill of the offline vocabulary (so `grove gallery` checks every skill).
TEST(SkillChecks, GalleryListCoversTheVocabulary) {
  std::ifstream in(std::string(GROVE_TESTDATA_DIR) + "/../../projects/gallery_instructions.txt");
  ASSERT_TRUE(in) << "projects/gallery_instructions.txt";
  std::set<std::string> covered;
  int lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++lines;
    auto p = reward::offline::parse_instruction(line);
    EXPECT_FALSE(p.skills.empty()) << line;
    EXPECT_TRUE(p.unknown_words.empty()) << line;
    for (const auto& c : p.skills) covered.insert(c.skill);
  }
  EXPECT_GE(lines, static_cast<int>(reward::offline::known_skills().size()));
  for (const auto& s : reward::offline::known_skills()) EXPECT_TRUE(covered.count(s)) << "the gallery list lacks " << s;
}
