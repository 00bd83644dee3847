// The offline author's vocabulary: stop words, modifier words, body parts with
// synonyms, and the catalogue of supported phrasings (for refusals and the docs table,
// OFFLINE_VOCABULARY.md).
#pragma once

#include <string>
#include <vector>

#include "engine/reward/reward_inputs.h"

namespace grove::reward::offline {

// Words that carry no motion meaning ("the", "with", "humanoid", ...).
bool is_filler_word(const std::string& w);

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
// The `count` supported phrasings closest to `instruction` (word overlap, then edit distance).
std::vector<std::string> nearest_phrasings(const std::string& instruction, size_t count = 5);

}  // namespace grove::reward::offline
