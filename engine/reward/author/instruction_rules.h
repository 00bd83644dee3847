// The offline parser's skill rules (internal to instruction_parser.cpp): phrase patterns
// over one clause's text (" w1 w2 ... ", lower case, single spaces) that each produce
// skill calls. Tried in order; each match consumes its words. The body-part family
// ("hands on the hips", "touch your toes", "knee to the chest") lives in body_targets.h.
#pragma once

#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "engine/reward/author/instruction_parser.h"

namespace grove::reward::offline {

// Parameters of one clause found before the rules run ("by 30 degrees", "at 2 m/s", "slowly").
struct ClauseParams {
  double degrees = 0.0;
  double speed = 0.0;
  double speed_factor = 1.0;
};

// A produced call and whether the rule itself named its side (a later "with the left
// hand" may then not override it).
struct RuleCall {
  SkillCall call;
  bool side_explicit = false;
};

struct SkillRule {
  std::regex re;
  std::function<void(const std::smatch&, const ClauseParams&, std::vector<RuleCall>*)> make;
};

const std::vector<SkillRule>& skill_rules();

// Skills whose SkillCall.side means something (a hand, a leg).
bool takes_side(const std::string& skill);
// "left" | "right" | "both" | "" from the side words in a span (" left", " both", " two", ...).
std::string side_of(const std::string& span);

}  // namespace grove::reward::offline
