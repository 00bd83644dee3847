#include "engine/reward/author/posture_mode.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "engine/reward/author/instruction_parser.h"

namespace grove::reward {

namespace {
int rank(PostureMode m) {
  switch (m) {
    case PostureMode::Stand: return 0;
    case PostureMode::Lower: return 1;
    case PostureMode::Move: return 2;
    case PostureMode::Airborne: return 3;
    case PostureMode::Down: return 4;
  }
  return 0;
}
}  // namespace

const char* to_string(PostureMode m) {
  switch (m) {
    case PostureMode::Stand: return "stand";
    case PostureMode::Lower: return "lower";
    case PostureMode::Move: return "move";
    case PostureMode::Airborne: return "airborne";
    case PostureMode::Down: return "down";
  }
  return "stand";
}

bool parse_posture_mode(const std::string& s, PostureMode* out) {
  for (PostureMode m : {PostureMode::Stand, PostureMode::Lower, PostureMode::Move, PostureMode::Airborne,
                        PostureMode::Down})
    if (s == to_string(m)) {
      *out = m;
      return true;
    }
  return false;
}

PostureMode posture_for_skill(const std::string& s, char letter) {
  if (s == "lie" || s == "sit" || s == "kneel" || s == "crawl" || s == "fall") return PostureMode::Down;
  if (s == "jump" || s == "hop" || s == "jump_rope" || s == "hurdle") return PostureMode::Airborne;
  // Swimming strokes are done standing (there is no water): on its feet, the body balances
  // while the arms stroke. As a moving skill (no balance term) the arms whirled at 3.5 m/s
  // and threw the body down within 3.6 s.
  if (s == "locomotion" || s == "turn" || s == "model_walk") return PostureMode::Move;
  // part_target_low: the body-part family with a target at the knees, feet or floor ("touch your toes").
  if (s == "bend" || s == "squat" || s == "touch_toes" || s == "part_target_low") return PostureMode::Lower;
  // The letter C bends the trunk 60 deg forward (its template): standing's head-height term
  // held the head up against it, and the arms flailed in front of an upright body (gallery
  // 2026-12-24); as a bend it gets the bow's posture layer and key poses.
  if (s == "letter" && letter == 'C') return PostureMode::Lower;
  // Explicitly standing: stand_still, bend_knee, bend_elbow, part_target ("hands on the hips"), and the rest.
  return PostureMode::Stand;
}

PostureMode combine(PostureMode a, PostureMode b) { return rank(b) > rank(a) ? b : a; }

std::string support_side_for_skill(const std::string& s, const std::string& side) {
  auto other = [](const std::string& x) { return std::string(x == "left" ? "right" : "left"); };
  // The same defaults as the templates and checks: one_leg/hop stand on the named side
  // (left by default); kick/lift_leg move the named leg (right by default).
  if (s == "one_leg" || s == "hop") return side == "right" ? "right" : "left";
  if (s == "kick" || s == "lift_leg") return other(side == "both" ? "right" : side);
  return "";
}

std::string support_side_for_instruction(const std::string& instruction) {
  const offline::ParsedInstruction p = offline::parse_instruction(instruction);
  std::string side;
  for (const auto& c : p.skills) {
    const std::string s = support_side_for_skill(c.skill, c.side);
    if (s.empty()) continue;
    if (!side.empty() && s != side) return "";  // two skills on different feet: no single support
    side = s;
  }
  return side;
}

double stance_width_for_skill(const std::string& skill, char letter) {
  return skill == "letter" && letter == 'X' ? kLetterXFeetApart : 0.0;
}

double stance_width_for_instruction(const std::string& instruction) {
  double w = 0.0;
  for (const auto& c : offline::parse_instruction(instruction).skills)
    w = std::max(w, stance_width_for_skill(c.skill, c.letter));
  return w;
}

PostureMode posture_for_calls(const std::vector<offline::SkillCall>& calls) {
  PostureMode m = PostureMode::Stand;
  for (const auto& c : calls) m = combine(m, posture_for_skill(c.skill, c.letter));
  return m;
}

PostureMode posture_for_instruction(const std::string& instruction) {
  const offline::ParsedInstruction p = offline::parse_instruction(instruction);
  PostureMode m = posture_for_calls(p.skills);
  // Fully understood by the offline parse: its skills decide.
  if (!p.skills.empty() && p.unknown_words.empty()) return m;
  // Open-vocabulary instructions (the LLM author's): also the words that leave standing.
  std::string low;
  for (char c : instruction) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::istringstream in(low);
  for (std::string w; in >> w;) {
    while (!w.empty() && !std::isalpha(static_cast<unsigned char>(w.back()))) w.pop_back();
    auto starts = [&](const char* stem) { return w.rfind(stem, 0) == 0; };
    if (starts("lie") || starts("lying") || starts("lay") || starts("sit") || starts("sat") || starts("kneel") ||
        starts("knelt") || starts("crawl") || starts("fall") || starts("fell") || starts("roll") || starts("prone") ||
        starts("supine") || starts("push-up") || starts("pushup") || starts("plank"))
      m = combine(m, PostureMode::Down);
    else if (starts("jump") || starts("hop") || starts("leap") || starts("skip") || starts("bounc"))
      m = combine(m, PostureMode::Airborne);
    else if (starts("walk") || starts("run") || starts("jog") || starts("march") || starts("turn") ||
             starts("spin") || starts("step") || starts("sprint") || starts("danc"))
      m = combine(m, PostureMode::Move);
    else if (starts("squat") || starts("crouch") || starts("bow") || starts("bend") || starts("lean") ||
             starts("stoop") || starts("toe"))
      m = combine(m, PostureMode::Lower);
  }
  return m;
}

}  // namespace grove::reward
