// The front ends keep only presentation (issue 14): no trainer, author or play-loop assembly
// in app/ and no external program run by the studio (scripts/lint_front_ends.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

TEST(FrontEnds, NoEngineAssemblyAndNoExternalPrograms) {
  const std::string cmd = std::string(GROVE_SOURCE_DIR) + "/scripts/lint_front_ends.sh > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "run scripts/lint_front_ends.sh for the offending lines";
}
