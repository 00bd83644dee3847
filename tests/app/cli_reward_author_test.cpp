// grove reward author --author offline: exit codes and messages (issue #13).
#include <gtest/gtest.h>

#include "tests/app/cli_test_util.h"

using grove::clitest::run_grove;

TEST(CliRewardAuthor, EmptyInstructionIsAUsageError) {
  auto r = run_grove("reward author '' --author offline");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("instruction is empty"), std::string::npos) << r.output;
}

TEST(CliRewardAuthor, SidesBindAndNoRewritesAreMentioned) {
  auto r = run_grove("reward author 'wave with the left hand while standing on one leg' --author offline");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wave(left"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("one_leg(left"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left_hand_wave_reward"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rewrite"), std::string::npos) << r.output;
}

TEST(CliRewardAuthor, RefusalsNameTheWordsAndSuggestByMeaning) {
  auto r = run_grove("reward author 'wave the left hand gracefully' --author offline");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("\"gracefully\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  - wave the left hand"), std::string::npos) << r.output;
  auto n = run_grove("reward author 'do not raise your arms' --author offline");
  EXPECT_EQ(n.code, 1) << n.output;
  EXPECT_NE(n.output.find("negation"), std::string::npos) << n.output;
}
