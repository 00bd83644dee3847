// The offline author's reward terms: each skill becomes one or more components, each an
// error expression >= 0 turned into exp(-error / temperature) with its own named
// temperature (seed 000 B.1 tips 1-2). Expressions use `<part>_pos`, `<part>_vel`
// variables the code writer extracts from the inputs.
//
// A temperature is of the scale of the distance its term must cover from standing (hands
// to the mouth ~0.9 m: 0.4; hips down to a squat ~0.4 m: 0.2): a term that is ~0 while
// the character stands (exp(-6) at 0.15) gives a sampling planner nothing to climb, and it
// stands still (the gallery's flute, squat, kick and knee lift did).
#pragma once

#include <string>
#include <vector>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::reward::offline {

struct Term {
  std::string name;                 // component name, e.g. "right_hand_height_reward"
  std::vector<std::string> parts;   // canonical body parts it reads
  std::vector<std::string> setup;   // lines computing intermediates (no indentation)
  std::string error;                // expression of the error (>= 0), shape [N]
  std::string temp_name;            // e.g. "hand_height_temp"
  double temperature = 0.1;
  std::string comment;              // what it rewards, one line
  int step = 0;                     // sequence step it belongs to (SkillCall.step)
};

struct TermSet {
  std::vector<Term> terms;
  std::vector<std::string> constants;  // "standing_pelvis_height = 0.95"
  std::vector<int> constant_steps;     // the step of each constant (a sequence renames them per step)
  int steps = 1;                       // sequence steps: terms of step k count while k/steps <= progress < (k+1)/steps
  std::vector<std::string> missing_parts;  // parts the model does not have
  std::string error;                   // a skill/parameter outside the vocabulary
};

// Terms of one skill call for a model. Appends to `out`.
void terms_for(const SkillCall& call, const RewardModelInfo& info, TermSet* out);
// Skills known to terms_for (for documentation and tests).
const std::vector<std::string>& known_skills();

}  // namespace grove::reward::offline
