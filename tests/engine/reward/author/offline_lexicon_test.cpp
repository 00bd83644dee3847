// The offline parser's lexicon (WordNet from Debian's wordnet-base, or the shipped list)
// and its word accounting: every word used, filler, reported or a negation.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/reward/author/instruction_parser.h"
#include "engine/reward/author/lexicon.h"
#include "engine/reward/author/offline_author.h"
#include "engine/reward/author/offline_vocabulary.h"

using namespace grove::reward;
using namespace grove::reward::offline;

TEST(OfflineLexicon, WordNetMapsUnseenVerbsAndBodyNouns) {
  // scripts/deps.txt installs wordnet-base; without it this test is meaningless.
  ASSERT_TRUE(std::filesystem::exists(Lexicon::default_dir() + "/data.verb"))
      << "WordNet is missing in " << Lexicon::default_dir() << ": run scripts/setup.sh (Debian package wordnet-base)";
  const Lexicon& lex = default_lexicon();
  ASSERT_TRUE(lex.has_wordnet()) << lex.description();
  std::string source;
  EXPECT_EQ(lex.canonical("hoist", &source), "lift");
  EXPECT_EQ(source, "WordNet");
  EXPECT_EQ(lex.canonical("hoisting"), "lift");   // morphology: -ing
  EXPECT_EQ(lex.canonical("elevate"), "raise");
  EXPECT_EQ(lex.canonical("hunker"), "squat");
  EXPECT_EQ(lex.canonical("strolled"), "walk");   // a hypernym, past tense
  EXPECT_EQ(lex.canonical("stride"), "walk");
  EXPECT_EQ(lex.canonical("fist"), "hand");       // a noun.body hypernym
  EXPECT_EQ(lex.canonical("palms", nullptr, true), "hand");  // as a noun: part of a hand, plural
  EXPECT_EQ(lex.canonical("palm"), "touch");                 // as a verb: to touch with the palm
  EXPECT_EQ(lex.canonical("noggin"), "head");
  EXPECT_EQ(lex.canonical("raise"), "raise");     // already a vocabulary word
  // Nothing for words outside the body and the vocabulary's motions.
  EXPECT_EQ(lex.canonical("cake"), "");
  EXPECT_EQ(lex.canonical("tango"), "");
  EXPECT_EQ(lex.canonical("dance"), "");
}

TEST(OfflineLexicon, WithoutWordNetTheShippedListAndAClearNote) {
  Lexicon lex("/nonexistent/wordnet", lexicon_verbs(), lexicon_nouns());
  EXPECT_FALSE(lex.has_wordnet());
  EXPECT_NE(lex.description().find("wordnet-base"), std::string::npos) << lex.description();
  EXPECT_NE(lex.description().find("/nonexistent/wordnet"), std::string::npos);
  std::string source;
  EXPECT_EQ(lex.canonical("hoist", &source), "lift");
  EXPECT_EQ(source, "shipped list");
  EXPECT_EQ(lex.canonical("strolling"), "walk");
  EXPECT_EQ(lex.canonical("cake"), "");
}

TEST(OfflineLexicon, SynonymsAreReportedInTheProvenance) {
  OfflineAuthor author({}, false);
  auto r = author.author("hoist your left arm", humanoid15_info());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.provenance.find("raise_arms(left"), std::string::npos) << r.provenance;
  EXPECT_NE(r.provenance.find("hoist -> lift (WordNet)"), std::string::npos) << r.provenance;
}

TEST(OfflineParser, EveryWordIsUsedFillerReportedOrANegation) {
  auto p = parse_instruction("Please wave with the left hand gracefully while standing on one leg");
  EXPECT_EQ(p.unknown_words, std::vector<std::string>{"gracefully"});
  for (const char* w : {"wave", "left", "hand", "while", "standing", "one", "leg"})
    EXPECT_NE(std::find(p.used_words.begin(), p.used_words.end(), w), p.used_words.end()) << w;
  for (const char* w : {"please", "with", "the"})
    EXPECT_NE(std::find(p.filler_words.begin(), p.filler_words.end(), w), p.filler_words.end()) << w;
  // Sides and directions are never filler: one that fits no skill is reported.
  auto q = parse_instruction("clap your hands to the left");
  EXPECT_NE(std::find(q.unknown_words.begin(), q.unknown_words.end(), "left"), q.unknown_words.end());
}

TEST(OfflineParser, NegationsAreRefusedNotIgnored) {
  OfflineAuthor author({}, false);
  for (const char* s : {"do not raise your arms", "don't wave", "never kick", "walk without swinging your arms"}) {
    SCOPED_TRACE(s);
    auto p = parse_instruction(s);
    EXPECT_FALSE(p.negation_words.empty());
    auto r = author.author(s, humanoid15_info());
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("negation"), std::string::npos) << r.message;
  }
}

TEST(OfflineParser, RefusalsSuggestByMeaning) {
  OfflineAuthor author({}, false);
  // The request without the word it did not understand comes first.
  auto r = author.author("wave the left hand gracefully", humanoid15_info());
  ASSERT_FALSE(r.ok);
  ASSERT_FALSE(r.suggestions.empty());
  EXPECT_EQ(r.suggestions[0], "wave the left hand");
  // A compound whose second clause was all unknown: no "and" left dangling.
  auto c = author.author("put your left hand on your head and wiggle", humanoid15_info());
  ASSERT_FALSE(c.ok);
  ASSERT_FALSE(c.suggestions.empty());
  EXPECT_EQ(c.suggestions[0], "put your left hand on your head");
  // Then phrasings that share its skills or body parts, not its letters.
  auto t = author.author("raise your tail", humanoid15_info());
  ASSERT_FALSE(t.ok);
  ASSERT_FALSE(t.suggestions.empty());
  for (const auto& s : t.suggestions) {
    auto p = parse_instruction(s);
    bool raises = false;
    for (const auto& c : p.skills) raises |= c.skill == "raise_arms" || c.skill == "lift_leg";
    EXPECT_TRUE(raises) << s;
  }
  auto knee = author.author("wiggle your left knee", humanoid15_info());
  ASSERT_FALSE(knee.suggestions.empty());
  bool mentions_knee = false;
  for (const auto& s : knee.suggestions) mentions_knee |= s.find("knee") != std::string::npos;
  EXPECT_TRUE(mentions_knee);
  auto empty = author.author("   ", humanoid15_info());
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.message.find("empty"), std::string::npos) << empty.message;
}

TEST(OfflineParser, PronounsEllipsisAndConflicts) {
  auto p = parse_instruction("raise your arms then lower them");
  ASSERT_EQ(p.skills.size(), 2u);
  EXPECT_EQ(p.steps, 2);
  EXPECT_EQ(p.skills[1].skill, "lower_arms");
  EXPECT_EQ(p.skills[1].step, 1);
  // "and your right knee" repeats the verb of the clause before it.
  auto q = parse_instruction("raise your left hand and your right knee");
  ASSERT_EQ(q.skills.size(), 2u);
  EXPECT_EQ(q.skills[1].skill, "lift_leg");
  EXPECT_EQ(q.skills[1].side, "right");
  EXPECT_TRUE(q.unknown_words.empty());
  // Two speeds in one step cannot both be met: refused, with the way out.
  OfflineAuthor author({}, false);
  auto r = author.author("walk forward while jogging forward", humanoid15_info());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("target_speed"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("then"), std::string::npos) << r.message;
  auto s = author.author("walk forward then jog forward", humanoid15_info());
  EXPECT_TRUE(s.ok) << s.message;
  EXPECT_NE(s.source.find("step1_target_speed = 1.0"), std::string::npos) << s.source;
  EXPECT_NE(s.source.find("step2_target_speed = 2.0"), std::string::npos) << s.source;
}
