// The offline author's instruction parser: text -> skills with parameters.
//
// The instruction is split into clauses at "while", "and", commas and "then" ("X then Y"
// starts a new step of a sequence). In each clause, skill rules (instruction_rules.h) are
// phrase patterns tried in order; each match consumes its words. Words left in a clause
// bind to the clause's skills: sides and limbs ("with the left hand" -> the wave of that
// clause, never a skill of another clause), directions, manners ("slowly"), counts
// ("three times") and durations ("for 5 seconds"). Words still left are looked up in the
// lexicon (lexicon.h: WordNet synonyms, "hoist" -> "lift") and the clause is parsed again.
// What remains is reported: every word of the instruction ends up in exactly one of
// used_words, filler_words (articles, pronouns, "please": no motion meaning),
// unknown_words or negation_words. Negations ("do not", "never", "without") are recorded
// so that the author can refuse them instead of ignoring the "not".
#pragma once

#include <string>
#include <vector>

namespace grove::reward::offline {

struct SkillCall {
  std::string skill;          // "raise_arms", "bend", "locomotion", ... (see term_templates.h)
  std::string side = "both";  // "left" | "right" | "both"
  std::string direction;      // "forward" | "backward" | "left" | "right" | "up" | ...; lie: "back" | "front"
  std::string relation;       // "head" | "shoulders" for raise
  double degrees = 0.0;       // 0 = default of the skill
  double speed = 0.0;         // m/s, 0 = default of the skill
  char letter = 0;            // for "letter"
  std::string phrase;         // the words it came from
  // Added for the body-part family ("part_target", "part_target_low") and sequences.
  std::string part;           // moving part: "hand" | "foot" | "shin" (knee) | "lower_arm" (elbow) | "head"
  std::string target;         // "thigh" (hip) | "head" | "upper_arm" (shoulder) | "torso" | "pelvis" | "foot" | "shin" | "ground"
  std::string target_side;    // "same" (each part to its own side) | "left" | "right" | "" (unpaired target)
  std::string spatial;        // "on" | "above" | "below" | "in_front" | "behind"
  int count = 0;              // "three times": 0 = not given
  double duration = 0.0;      // "for 5 seconds": 0 = not given
  int step = 0;               // sequence step (0-based): "X then Y" puts Y at step 1
};

struct ParsedInstruction {
  std::string normalized;               // lower case, punctuation removed
  std::vector<SkillCall> skills;
  std::vector<std::string> unknown_words;
  double speed_factor = 1.0;            // "slowly" 0.5, "fast" 1.5
  int steps = 1;                        // sequence steps ("X then Y" = 2)
  std::vector<std::string> used_words;      // consumed by a skill or bound as its parameter
  std::vector<std::string> filler_words;    // no motion meaning (articles, pronouns, "please")
  std::vector<std::string> negation_words;  // "not", "never", "without", ...: the author refuses
  std::vector<std::string> synonyms;        // lexicon substitutions, "hoist -> lift (WordNet)"
};

ParsedInstruction parse_instruction(const std::string& instruction);

// A turn's target in degrees (> 0, its direction is call.direction): the degrees given, 180 for
// "around", else 90. One rule for the reward's heading target, the planner's gait and the check.
double turn_target_degrees(const SkillCall& call);
// A one-word clause break ("and", "then", "while", ...): a suggestion must not end in one.
bool is_clause_word(const std::string& w);

}  // namespace grove::reward::offline
