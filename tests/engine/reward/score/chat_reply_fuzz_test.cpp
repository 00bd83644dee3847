// Issue #21, LLM replies to the chat scorer: seeded mutations of rating answers (JSON, prose,
// fences; forged numbers, deep nesting, long runs, invalid UTF-8) through parse_chat_rating.
// Each gives a rating inside [0, 10] or says that none was found: never a throw, a crash or a
// value outside the scale.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "engine/reward/score/chat_scorer.h"

using namespace grove::reward::score;

TEST(ChatReplyFuzz, MutatedAnswersParseOrSayNoRating) {
  const std::vector<std::string> answers = {
      "{\"task_completion\": 8, \"motion_naturalness\": 6.5, \"physics\": \"9/10\", \"reason\": \"ok\"}",
      "Sure! ```json\n{\"ratings\": {\"Task Completion\": 7, \"naturalness\": 5}}\n```",
      "Task completion: 6/10. Motion naturalness: 4. Physics: 8.",
      "I'm sorry, I cannot rate this image."};
  static const std::vector<std::string> pieces = {
      "{", "}", "[", "]", "\"", ":", ",", "1e309", "-1e309", "NaN", "Infinity", "-5", "11", "1e-320", "null",
      "\"task_completion\": ", "\\u0000", "\xff\xfe", "```", std::string(1, '\0'), "99999999999999999999999"};
  std::mt19937 rng(2121);
  int tried = 0, rated = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 4000; ++i) {
    std::string s = answers[i % answers.size()];
    for (int k = 0, n = 1 + int(rng() % 6); k < n; ++k) {
      const size_t at = rng() % (s.size() + 1);
      switch (rng() % 4) {
        case 0: s.insert(at, pieces[rng() % pieces.size()]); break;
        case 1: s.erase(at, 1 + rng() % 20); break;
        case 2: if (at < s.size()) s[at] = static_cast<char>(rng()); break;
        default: s.insert(at, std::string(1 + rng() % 20000, "{[\"9 "[rng() % 5])); break;  // deep nesting, long runs
      }
    }
    ++tried;
    ChatRating r;
    ASSERT_NO_THROW(r = parse_chat_rating(s)) << "mutation " << i;
    if (r.valid) {
      ++rated;
      for (double v : {r.task, r.naturalness, r.physics}) {
        if (!std::isnan(v)) {
          EXPECT_TRUE(v >= 0.0 && v <= 10.0) << "mutation " << i << ": " << v;
        }
      }
    } else {
      EXPECT_FALSE(r.error.empty()) << "mutation " << i;
    }
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(rated, 0);
  EXPECT_LT(rated, tried);
  std::cout << "[ chat reply mutations ] " << tried << " tried, " << rated << " rated, " << (tried - rated)
            << " without a rating (said so), " << sec << " s\n";
}

// Two answers the mutation test found slow or deep: 200,000 opening braces (each tried to the
// end before: minutes) and a rating nested 100,000 deep (copies of it recursed that far).
TEST(ChatReplyFuzz, ManyBracesAndDeepNestingAreBounded) {
  const auto t0 = std::chrono::steady_clock::now();
  ChatRating a = parse_chat_rating(std::string(200000, '{') + "{\"task_completion\": 7}");
  std::string deep = "{\"task_completion\": ";
  for (int i = 0; i < 100000; ++i) deep += "{\"score\": ";
  deep += "7" + std::string(100000, '}') + "}";
  ChatRating b = parse_chat_rating(deep);
  ChatRating c = parse_chat_rating("{\"task_completion\": {\"score\": {\"score\": 6}}}");  // shallow: read
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(sec, 5.0);
  EXPECT_FALSE(b.valid && !(b.task >= 0 && b.task <= 10));
  ASSERT_TRUE(c.valid) << c.error;
  EXPECT_DOUBLE_EQ(c.task, 6.0);
  (void)a;
}
