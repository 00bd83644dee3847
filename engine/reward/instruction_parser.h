// The offline author's instruction parser: text -> skills with parameters.
//
// Rules are phrase patterns tried longest-first; each match consumes its words. Numbers
// ("by 30 degrees", "a right angle", "at 2 m/s"), sides ("right hand", "two arms"),
// directions and speed words ("slowly", "fast") become parameters. Words no rule
// consumed and that are not filler are reported as unknown: the author refuses then.
#pragma once

#include <string>
#include <vector>

namespace grove::reward::offline {

struct SkillCall {
  std::string skill;          // "raise_arms", "bend", "locomotion", ... (see term_templates.h)
  std::string side = "both";  // "left" | "right" | "both"
  std::string direction;      // "forward" | "backward" | "left" | "right" | "up" | ...
  std::string relation;       // "head" | "shoulders" for raise
  double degrees = 0.0;       // 0 = default of the skill
  double speed = 0.0;         // m/s, 0 = default of the skill
  char letter = 0;            // for "letter"
  std::string phrase;         // the words it came from
};

struct ParsedInstruction {
  std::string normalized;               // lower case, punctuation removed
  std::vector<SkillCall> skills;
  std::vector<std::string> unknown_words;
  double speed_factor = 1.0;            // "slowly" 0.5, "fast" 1.5
};

ParsedInstruction parse_instruction(const std::string& instruction);

}  // namespace grove::reward::offline
