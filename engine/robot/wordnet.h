// WordNet paraphrases for the motion library's descriptions (issue 16 item 3): synonyms read
// directly from the WordNet 3.0 database files Debian's `wordnet-base` installs
// (/usr/share/wordnet/index.{verb,adv,adj} and data.*), so that held-out test descriptions can
// differ in wording from the templated training ones.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace grove::robot {

class WordNet {
 public:
  // Throws std::runtime_error naming the folder when the index/data files are missing.
  explicit WordNet(const std::string& dir = "/usr/share/wordnet");
  // Lemmas of the word's first `senses` synsets of part of speech pos ('v', 'r' adverb, 'a'),
  // the word itself and multi-word or capitalised lemmas excluded, underscores as spaces.
  std::vector<std::string> synonyms(const std::string& word, char pos, int senses = 2) const;
  // Up to `count` rewordings of text: one content word at a time replaced by a synonym
  // (verbs first, then adverbs, then adjectives), the choice fixed by seed. Fewer when the
  // text has no word with synonyms.
  std::vector<std::string> paraphrase(const std::string& text, int count, uint64_t seed) const;

 private:
  std::string dir_;
  std::map<char, std::map<std::string, std::vector<long>>> index_;  // pos -> lemma -> offsets
};

}  // namespace grove::robot
