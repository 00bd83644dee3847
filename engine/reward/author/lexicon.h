// Synonyms for the offline parser: maps a word the skill rules do not know onto one they
// do ("hoist" -> "lift", "hunker" -> "squat", "stroll" -> "walk", "fist" -> "hand").
//
// The source is WordNet 3.0 as Debian's `wordnet-base` installs it (/usr/share/wordnet,
// or $GROVE_WORDNET_DIR), read at run time: the word is reduced to its base form (the
// .exc exception lists, then WordNet's suffix rules), its first senses as a verb and as
// a body-part noun (lexicographer file noun.body) are read from index.* / data.*, and
// the first vocabulary word found among each sense's lemmas, then its direct hypernyms
// (a stroll is a kind of walk), then, for nouns, the whole it is part of (a palm is part
// of a hand) is the answer. A shipped list of common synonyms fills WordNet's gaps
// ("dash" is a kind of "rush" there, not of "run") and stands in for WordNet when it is
// not installed; description() then says so and how to install it.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace grove::reward::offline {

class Lexicon {
 public:
  // verbs / nouns: the vocabulary's head words, in order of preference.
  Lexicon(std::string wordnet_dir, std::vector<std::string> verbs, std::vector<std::string> nouns);
  ~Lexicon();
  Lexicon(const Lexicon&) = delete;
  Lexicon& operator=(const Lexicon&) = delete;

  // The vocabulary word `word` (lower case) stands for, "" when none; the word itself
  // when it already is one. `source` gets "WordNet" or "shipped list". Verbs are tried
  // first unless `noun_first` (the word follows "your", "the", "left"...: "your palms").
  std::string canonical(const std::string& word, std::string* source = nullptr, bool noun_first = false) const;
  bool has_wordnet() const;
  // "WordNet 3.0 (/usr/share/wordnet)" or "shipped synonym list (WordNet not found in ...)".
  const std::string& description() const;

  // $GROVE_WORDNET_DIR, else /usr/share/wordnet.
  static std::string default_dir();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The process's lexicon over the offline vocabulary (default_dir()), built on first use.
const Lexicon& default_lexicon();

}  // namespace grove::reward::offline
