// The offline author's vocabulary: filler words, the words the rules already know, the
// lexicon's head words, body parts with the model bodies they resolve to, and the
// catalogue of supported phrasings (for refusals and the docs table, OFFLINE_VOCABULARY.md).
#pragma once

#include <string>
#include <vector>

#include "engine/reward/program/reward_inputs.h"

namespace grove::reward::offline {

// Words with no motion meaning: articles, pronouns, "please", "humanoid", prepositions.
// Sides, limbs, directions and manners are not filler: they must bind to a skill or be
// reported.
bool is_filler_word(const std::string& w);
// Sides, directions, limbs and numbers: known words the lexicon is never asked about.
bool is_vocabulary_word(const std::string& w);

// The lexicon's targets (lexicon.h): verbs and body nouns the rules understand, in order
// of preference when one synonym set holds several.
const std::vector<std::string>& lexicon_verbs();
const std::vector<std::string>& lexicon_nouns();

// Canonical body parts the templates use, and the model body they resolve to.
// humanoid15 names first, then common alternatives (MJCF humanoid, SMPL).
struct PartNames {
  const char* part;
  std::vector<const char*> candidates;
};
const std::vector<PartNames>& part_table();
// Model body index of a canonical part, -1 when the model has none.
int resolve_part(const RewardModelInfo& info, const std::string& part);

// Supported phrasings, one example each, for suggestions and documentation.
struct Phrasing {
  const char* skill;
  const char* example;
};
const std::vector<Phrasing>& phrasings();

// What an instruction is about, for suggestions by meaning: its skills ("skill:wave"),
// the body parts it names ("part:hand"), its sides ("side:left"), and the vocabulary
// verbs its words stand for through the lexicon ("verb:raise").
std::vector<std::string> concepts_of(const std::string& instruction);
// The `count` supported phrasings sharing the most with `instruction` (skills weigh 3,
// verbs 2, body parts and sides 1); only phrasings that share something. Empty when
// nothing in the vocabulary shares a skill, verb or body part with it.
std::vector<std::string> nearest_phrasings(const std::string& instruction, size_t count = 5);

}  // namespace grove::reward::offline
