#include "engine/reward/offline_vocabulary.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace grove::reward::offline {

bool is_filler_word(const std::string& w) {
  static const std::set<std::string> f = {
      "a", "an", "the", "with", "while", "and", "to", "of", "in", "on", "at", "by", "his", "her", "your", "its",
      "their", "is", "are", "be", "please", "humanoid", "character", "agent", "person", "man", "woman", "robot",
      "ant", "it", "then", "as", "if", "he", "she", "they", "you", "my", "for", "from", "into", "s", "bows",
      "body", "both", "two", "one", "left", "right", "some", "up", "down", "slowly", "slow", "quickly", "fast",
      "quick", "briskly", "gently", "degrees", "degree", "deg", "m", "per", "second", "meters", "metres", "ms",
      "angle", "times", "keep", "keeping", "hands", "hand", "arms", "arm", "legs", "leg", "feet", "foot",
      "place", "self", "itself", "high", "low", "again", "around", "all", "way", "very", "small", "big",
      "forward", "forwards", "backward", "backwards", "ahead", "sideways", "over", "above", "below", "front",
      "while", "also", "same", "time", "letter", "shape", "position", "this", "that"};
  if (f.count(w)) return true;
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.'; });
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
  };
  return p;
}

namespace {
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) cur += static_cast<char>(std::tolower(c));
    else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t prev = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t t = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = t;
    }
  }
  return d[b.size()];
}
}  // namespace

std::vector<std::string> nearest_phrasings(const std::string& instruction, size_t count) {
  auto iw = words(instruction);
  std::vector<std::pair<double, std::string>> scored;
  for (const auto& p : phrasings()) {
    auto pw = words(p.example);
    double overlap = 0;
    for (const auto& w : iw) {
      if (is_filler_word(w) && w.size() < 4) continue;
      for (const auto& v : pw)
        if (w == v || (w.size() > 3 && v.size() > 3 && edit_distance(w, v) <= 2)) {
          overlap += 1;
          break;
        }
    }
    double score = overlap * 100.0 - static_cast<double>(edit_distance(instruction, p.example));
    scored.push_back({-score, p.example});
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && out.size() < count; ++i) out.push_back(scored[i].second);
  return out;
}

}  // namespace grove::reward::offline
