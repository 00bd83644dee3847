#include "engine/reward/author/offline_vocabulary.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/lexicon.h"

namespace grove::reward::offline {

bool is_filler_word(const std::string& w) {
  static const std::set<std::string> f = {
      "a", "an", "the", "with", "using", "to", "of", "in", "on", "at", "by", "for", "from", "into", "onto", "his",
      "her", "your", "its", "their", "my", "our", "yourself", "himself", "herself", "itself", "is", "are", "be",
      "please", "humanoid", "character", "agent", "person", "man", "woman", "robot", "ant", "it", "he", "she",
      "they", "you", "i", "we", "s", "can", "could", "would", "should", "will", "now", "just", "so", "this", "that",
      "there", "here", "if", "also", "too", "very", "really", "some", "all", "first", "try", "start", "begin",
      "continue", "lets", "let", "do", "does", "again", "then", "as", "gently", "nicely", "properly", "body", "way",
      "me", "us", "go", "get", "make", "give", "same", "time", "position", "letter", "shape"};
  if (f.count(w)) return true;
  return false;
}

bool is_vocabulary_word(const std::string& w) {
  static const std::set<std::string> v = {
      "left", "right", "both", "two", "one", "each", "up", "down", "forward", "forwards", "backward", "backwards",
      "back", "sideways", "ahead", "high", "low", "hand", "hands", "arm", "arms", "leg", "legs", "foot", "feet",
      "knee", "knees", "head", "still", "place", "spot", "around", "over", "above", "below", "front", "behind",
      "side", "sides", "straight", "wide", "out", "pose", "times", "seconds", "degrees", "hold", "keep", "stay"};
  if (v.count(w)) return true;
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.'; });
}

const std::vector<std::string>& lexicon_verbs() {
  static const std::vector<std::string> v = {
      "raise", "lift", "lower", "wave", "clap", "applaud", "kick", "punch", "box", "jump", "leap", "hop", "walk",
      "run", "jog", "sprint", "march", "turn", "spin", "rotate", "bow", "bend", "lean", "tilt", "squat", "crouch",
      "kneel", "sit", "lie", "stand", "touch", "reach", "stretch", "extend", "throw", "swim", "conduct", "drink",
      "sip", "cheer", "flex"};
  return v;
}

const std::vector<std::string>& lexicon_nouns() {
  static const std::vector<std::string> n = {"hand", "arm", "leg", "foot", "knee", "head", "shoulder", "hip",
                                             "chest", "toe", "elbow", "back", "waist", "shin", "ankle", "neck",
                                             "belly", "stomach"};
  return n;
}

const std::vector<PartNames>& part_table() {
  static const std::vector<PartNames> t = {
      {"pelvis", {"pelvis", "torso_root", "root", "base", "Pelvis", "hips", "torso"}},
      {"torso", {"torso", "chest", "spine", "upper_body", "Torso", "Spine1", "lwaist", "waist"}},
      {"head", {"head", "Head", "neck"}},
      {"right_upper_arm", {"right_upper_arm", "R_Shoulder", "right_shoulder", "upper_arm_right"}},
      {"right_lower_arm", {"right_lower_arm", "R_Elbow", "right_elbow", "lower_arm_right", "right_forearm"}},
      {"right_hand", {"right_hand", "R_Hand", "R_Wrist", "right_wrist", "hand_right"}},
      {"left_upper_arm", {"left_upper_arm", "L_Shoulder", "left_shoulder", "upper_arm_left"}},
      {"left_lower_arm", {"left_lower_arm", "L_Elbow", "left_elbow", "lower_arm_left", "left_forearm"}},
      {"left_hand", {"left_hand", "L_Hand", "L_Wrist", "left_wrist", "hand_left"}},
      {"right_thigh", {"right_thigh", "R_Hip", "right_hip", "thigh_right"}},
      {"right_shin", {"right_shin", "R_Knee", "right_knee", "shin_right"}},
      {"right_foot", {"right_foot", "R_Ankle", "right_ankle", "foot_right"}},
      {"left_thigh", {"left_thigh", "L_Hip", "left_hip", "thigh_left"}},
      {"left_shin", {"left_shin", "L_Knee", "left_knee", "shin_left"}},
      {"left_foot", {"left_foot", "L_Ankle", "left_ankle", "foot_left"}},
  };
  return t;
}

int resolve_part(const RewardModelInfo& info, const std::string& part) {
  for (const auto& p : part_table())
    if (part == p.part)
      for (const char* c : p.candidates) {
        int i = info.body_index(c);
        if (i >= 0) return i;
      }
  if (part == "pelvis" && !info.body_names.empty()) return 0;  // the root stands in for the pelvis
  return -1;
}

const std::vector<Phrasing>& phrasings() {
  static const std::vector<Phrasing> p = {
      {"raise_arms", "raise both arms above the head"},
      {"raise_arms", "raise the right hand above the shoulder"},
      {"raise_arms", "hurrah with two arms"},
      {"lower_arms", "lower the arms"},
      {"arms_forward", "stretch the arms forward"},
      {"t_pose", "T-pose"},
      {"bend", "bow at a right angle"},
      {"bend", "bend forward by 45 degrees"},
      {"bend", "lean backward"},
      {"bend", "lean to the left by 20 degrees"},
      {"squat", "squat"},
      {"kneel", "kneel down"},
      {"sit", "sit down"},
      {"lie", "lie down on the ground"},
      {"jump", "jump in place"},
      {"jump", "jump forward"},
      {"hop", "hop on the left leg"},
      {"locomotion", "walk forward"},
      {"locomotion", "run forward at 3 m/s"},
      {"locomotion", "walk backward slowly"},
      {"locomotion", "walk sideways to the left"},
      {"turn", "turn left"},
      {"turn", "turn around"},
      {"wave", "wave the right hand"},
      {"clap", "clap hands"},
      {"kick", "kick with the right leg"},
      {"box", "boxing with two arms"},
      {"box", "punch forward"},
      {"one_leg", "stand on one leg"},
      {"lift_leg", "raise the left knee"},
      {"letter", "position body in a shape of 'C'"},
      {"letter", "make the letter Y"},
      {"instrument", "playing the suona"},
      {"conduct", "conduct the orchestra"},
      {"model_walk", "walking like a model"},
      {"hurdle", "running while jumping hurdle"},
      {"jump_rope", "jump rope"},
      {"sip", "walking while sipping water"},
      {"swim", "swim with two arms"},
      {"throw", "throw a ball, one hand scratch forward"},
      {"stand_still", "stand still"},
      {"lie", "lie down on your back"},
      {"part_target", "put your hands on your hips"},
      {"part_target", "put the left hand on the right shoulder"},
      {"part_target", "bring the right knee to the chest"},
      {"part_target", "put both hands on the head"},
      {"part_target_low", "touch your toes"},
      {"part_target_low", "touch the left knee with the right hand"},
      {"bend_knee", "bend the right knee"},
      {"bend_elbow", "bend the left elbow"},
      {"wave", "wave with the left hand while standing on one leg"},
      {"raise_arms", "raise the left arm then wave the right hand"},
  };
  return p;
}

std::vector<std::string> concepts_of(const std::string& instruction) {
  std::vector<std::string> out;
  auto add = [&](const std::string& c) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  const ParsedInstruction p = parse_instruction(instruction);
  for (const auto& c : p.skills) {
    add("skill:" + c.skill);
    if (!c.part.empty()) add("part:" + c.part);
    if (!c.target.empty()) add("part:" + c.target);
  }
  // Body words and sides as written, and what unknown words stand for.
  auto part_concept = [](const std::string& w) -> std::string {
    static const std::vector<std::pair<const char*, const char*>> m = {
        {"hand", "hand"}, {"arm", "hand"}, {"palm", "hand"}, {"fist", "hand"}, {"finger", "hand"},
        {"elbow", "lower_arm"}, {"knee", "shin"}, {"leg", "foot"}, {"foot", "foot"}, {"feet", "foot"},
        {"toe", "foot"}, {"heel", "foot"}, {"head", "head"}, {"hip", "thigh"}, {"waist", "thigh"},
        {"shoulder", "upper_arm"}, {"chest", "torso"}, {"back", "torso"}, {"belly", "pelvis"},
        {"stomach", "pelvis"}, {"ground", "ground"}, {"floor", "ground"}, {"ankle", "foot"}, {"shin", "shin"}};
    for (const auto& [k, v] : m)
      if (w.rfind(k, 0) == 0) return v;
    return "";
  };
  std::istringstream in(p.normalized);
  for (std::string w; in >> w;) {
    if (w == "left" || w == "right") add("side:" + w);
    std::string pc = part_concept(w);
    if (pc.empty() && !is_filler_word(w) && !is_vocabulary_word(w)) {
      std::string canon = default_lexicon().canonical(w);
      if (!canon.empty()) {
        pc = part_concept(canon);
        if (pc.empty()) add("verb:" + canon);
      }
    }
    if (!pc.empty()) add("part:" + pc);
  }
  // A skill's verb also counts as the verb ("raise" ~ raise_arms, "bend" ~ bend_knee).
  for (const auto& c : p.skills) {
    const std::string& s = c.skill;
    for (const char* v : {"raise", "lower", "wave", "clap", "kick", "jump", "hop", "turn", "bend", "squat", "kneel",
                          "sit", "lie", "stand", "throw", "swim"})
      if (s.rfind(v, 0) == 0) add(std::string("verb:") + v);
    if (s == "locomotion") add("verb:walk");
    if (s == "part_target" || s == "part_target_low") add("verb:touch");
  }
  return out;
}

std::vector<std::string> nearest_phrasings(const std::string& instruction, size_t count) {
  const auto mine = concepts_of(instruction);
  std::vector<std::pair<int, size_t>> scored;  // -score, table order
  const auto& table = phrasings();
  for (size_t i = 0; i < table.size(); ++i) {
    const auto theirs = concepts_of(table[i].example);
    int score = 0;
    for (const auto& c : mine)
      if (std::find(theirs.begin(), theirs.end(), c) != theirs.end())
        score += c.rfind("skill:", 0) == 0 ? 3 : c.rfind("verb:", 0) == 0 ? 2 : 1;
    // A phrasing only by sides in common is not near in meaning.
    bool only_sides = true;
    for (const auto& c : mine)
      if (c.rfind("side:", 0) != 0 && std::find(theirs.begin(), theirs.end(), c) != theirs.end()) only_sides = false;
    if (score > 0 && !only_sides) scored.push_back({-score, i});
  }
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && out.size() < count; ++i) out.push_back(table[scored[i].second].example);
  return out;
}

}  // namespace grove::reward::offline
