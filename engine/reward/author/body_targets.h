// The body-part target family: "<part> on/at/to/above/below/in front of/behind <part or
// ground>" ("hands on the hips", "touch your toes", "knee to the chest", "right hand to
// the left shoulder"). One skill for all of them, parameterised by SkillCall.part,
// .side, .target, .target_side and .spatial; the reward reads the model's bodies for the
// named parts (offline_vocabulary.h resolve_part), so most such instructions need no new
// skill. Targets at the knees, feet or the ground are "part_target_low" (the body
// lowers: PostureMode::Lower), the others "part_target" (PostureMode::Stand).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/instruction_rules.h"

namespace grove::reward::offline {

// The rules of the family, tried by the parser before the arm and leg rules.
std::vector<SkillRule> body_target_rules();

// The concrete (moving body, target body) pairs of a call, as canonical part names
// ("left_hand", "left_thigh"); the target is "ground" for the floor.
std::vector<std::pair<std::string, std::string>> target_pairs(const SkillCall& call);

// Words the family understands as moving parts and as targets (for suggestions).
const std::vector<std::string>& body_part_words();

}  // namespace grove::reward::offline
