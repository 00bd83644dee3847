#include "engine/reward/author/body_targets.h"

namespace grove::reward::offline {

namespace {

// Moving parts: word -> canonical part (paired parts get a side).
std::string part_of(const std::string& w) {
  if (w.rfind("hand", 0) == 0 || w.rfind("palm", 0) == 0 || w.rfind("fist", 0) == 0 || w.rfind("finger", 0) == 0 ||
      w.rfind("arm", 0) == 0)
    return "hand";
  if (w.rfind("elbow", 0) == 0) return "lower_arm";
  if (w.rfind("knee", 0) == 0) return "shin";
  if (w == "foot" || w == "feet" || w.rfind("toe", 0) == 0 || w.rfind("heel", 0) == 0) return "foot";
  return "head";  // head, forehead, chin
}

struct TargetWord {
  std::string target;
  bool paired;
};
TargetWord target_of(const std::string& w) {
  if (w.rfind("hip", 0) == 0 || w == "waist") return {"thigh", true};
  if (w.rfind("shoulder", 0) == 0) return {"upper_arm", true};
  if (w == "chest" || w == "heart" || w == "back") return {"torso", false};
  if (w == "belly" || w == "stomach" || w == "tummy") return {"pelvis", false};
  if (w.rfind("knee", 0) == 0 || w.rfind("shin", 0) == 0) return {"shin", true};
  if (w.rfind("toe", 0) == 0 || w == "foot" || w == "feet" || w.rfind("ankle", 0) == 0) return {"foot", true};
  if (w == "ground" || w == "floor") return {"ground", false};
  return {"head", false};  // head, forehead, neck, face, ears, nose, mouth
}

bool plural(const std::string& w) { return w == "feet" || (w.size() > 1 && w.back() == 's'); }

bool has_word(const std::string& span, const char* w) {
  return (" " + span + " ").find(std::string(" ") + w + " ") != std::string::npos;
}

std::string spatial_of(const std::string& rel) {
  if (rel == "above" || rel == "over") return "above";
  if (rel == "below" || rel == "under" || rel == "beneath") return "below";
  if (rel == "in front of") return "in_front";
  if (rel == "behind") return "behind";
  return "on";
}

// Builds the call from the words of the part phrase, the relation and the target phrase.
void emit(const std::smatch& m, const ClauseParams& cp, const std::string& part_sides, const std::string& part_word,
          const std::string& rel, const std::string& target_sides, const std::string& target_word,
          std::vector<RuleCall>* out) {
  RuleCall r;
  SkillCall& c = r.call;
  c.phrase = m.str(0);
  c.degrees = cp.degrees;
  c.speed = cp.speed;
  c.part = part_of(part_word);
  if (c.part != "head") {
    std::string sd = side_of(part_sides);
    r.side_explicit = has_word(part_sides, "left") || has_word(part_sides, "right");
    if (sd.empty()) sd = plural(part_word) ? "both" : "right";
    if (sd == "right" && plural(part_word) && !r.side_explicit) sd = "both";
    c.side = sd;
  }
  TargetWord t = target_of(target_word);
  c.target = t.target;
  c.spatial = spatial_of(rel);
  if (target_word == "back" && c.spatial == "on") c.spatial = "behind";
  if (t.paired) {
    bool l = has_word(target_sides, "left"), rt = has_word(target_sides, "right");
    if (has_word(target_sides, "opposite") || has_word(target_sides, "other")) c.target_side = "opposite";
    else if (l != rt) c.target_side = l ? "left" : "right";
    else c.target_side = "same";
    // A foot cannot rest on its own knee: "foot on the knee" means the other one.
    if (c.part == "foot" && c.target == "shin" && c.target_side == "same") c.target_side = "opposite";
  }
  // Two phrasings that are existing skills: hands above the head / shoulders, a knee on the ground.
  if (c.part == "hand" && c.spatial == "above" && (c.target == "head" || c.target == "upper_arm")) {
    c.skill = "raise_arms";
    c.relation = c.target == "head" ? "head" : "shoulders";
    c.part.clear();
    c.target.clear();
    c.target_side.clear();
    c.spatial.clear();
  } else if (c.part == "shin" && c.target == "ground") {
    c.skill = "kneel";
    c.side = "both";
    c.part.clear();
    c.target.clear();
    c.spatial.clear();
  } else {
    const bool low = c.target == "shin" || c.target == "foot" || c.target == "ground";
    c.skill = low ? "part_target_low" : "part_target";
  }
  out->push_back(r);
}

const std::string kSides = R"(((?: (?:your|the|his|her|its|both|two|one|a|left|right|each))*))";
const std::string kTargetSides = R"(((?: (?:your|the|his|her|its|both|two|one|a|left|right|each|other|opposite))*))";
const std::string kPart =
    R"( (hands?|palms?|fists?|fingers?|fingertips?|elbows?|knees?|feet|foot|toes?|heels?|head|forehead|chin|arms?))";
const std::string kTarget =
    R"( (hips?|waist|head|forehead|shoulders?|chest|belly|stomach|tummy|back|knees?|shins?|toes?|feet|foot|ankles?|ground|floor|neck|face|ears?|nose|mouth|heart))";
const std::string kRel =
    R"( (on top of|in front of|on|onto|upon|at|to|towards|toward|against|above|over|below|under|beneath|behind))";

}  // namespace

std::vector<SkillRule> body_target_rules() {
  std::vector<SkillRule> rules;
  // "put your hands on your hips", "bring the right knee up to the chest", "left hand to the right shoulder".
  rules.push_back(
      {std::regex(
           R"((?: (?:put|puts|putting|place|places|placing|rest|rests|resting|hold|holds|holding|keep|keeps|keeping|bring|brings|bringing|pull|pulls|pulling|raise|raises|raising|lift|lifts|lifting|hug|hugs|hugging|draw|draws|drawing|clasp|clasps|clasping|lay|lays|laying|set|sets|press|presses|pressing|touch|touches|touching|tap|taps|tapping|move|moves|moving))?)" +
           kSides + kPart + R"((?: up| down| together)?)" + kRel + kTargetSides + kTarget + " (?!height|level)"),
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         emit(m, cp, m.str(1), m.str(2), m.str(3), m.str(4), m.str(5), out);
       }});
  // "touch your toes", "touch the left knee with the right hand".
  rules.push_back(
      {std::regex(
           R"( (?:touch|touches|touching|tap|taps|tapping|grab|grabs|grabbing|hug|hugs|hugging|clasp|clasps|clasping|clutch|clutches|clutching|hold|holds|holding)(?: down)?)" +
           kTargetSides + kTarget + R"((?: (?:with|using))?(?:)" + kSides + kPart + R"()? )"),
       [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
         // No part named: both hands, or for one named side ("touch your right knee") the hand of that side.
         std::string part = m.str(4).empty() ? "hands" : m.str(4), sides = m.str(3);
         const std::string ts = " " + m.str(1) + " ";
         const bool tl = ts.find(" left ") != std::string::npos, tr = ts.find(" right ") != std::string::npos;
         if (m.str(4).empty() && tl != tr) {
           part = "hand";
           sides = tl ? " left" : " right";
         }
         emit(m, cp, sides, part, "on", m.str(1), m.str(2), out);
       }});
  // "reach down to your toes", "reach for the floor".
  rules.push_back({std::regex(R"( (?:reach|reaches|reaching|stretch|stretches|stretching)(?: down| up)? (?:to|for|towards|toward))" +
                              kTargetSides + kTarget + " "),
                   [](const std::smatch& m, const ClauseParams& cp, std::vector<RuleCall>* out) {
                     emit(m, cp, "", "hands", "on", m.str(1), m.str(2), out);
                   }});
  return rules;
}

std::vector<std::pair<std::string, std::string>> target_pairs(const SkillCall& c) {
  std::vector<std::string> sides;
  if (c.part == "head") sides = {""};
  else if (c.side == "left" || c.side == "right") sides = {c.side};
  else sides = {"left", "right"};
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : sides) {
    std::string part = s.empty() ? c.part : s + "_" + c.part;
    std::string target = c.target;
    if (!c.target_side.empty()) {
      std::string ts = c.target_side;
      if (ts == "same") ts = s.empty() ? "right" : s;
      if (ts == "opposite") ts = s == "left" ? "right" : "left";
      target = ts + "_" + c.target;
    }
    out.push_back({part, target});
  }
  return out;
}

const std::vector<std::string>& body_part_words() {
  static const std::vector<std::string> w = {"hand", "palm", "fist", "finger", "elbow", "knee", "foot", "toe", "heel",
                                             "head", "hip", "waist", "shoulder", "chest", "belly", "stomach", "back",
                                             "shin", "ankle", "ground", "floor", "neck", "face", "arm", "leg"};
  return w;
}

}  // namespace grove::reward::offline
