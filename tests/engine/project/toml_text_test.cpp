// Saved projects read as written (issue 18): shortest round-trip floats, no empty default
// strings, and the file still loads to the same values.
#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/project/project_file.h"
#include "engine/project/toml_text.h"

using namespace grove::project;

TEST(TomlText, FloatsAreShortestAndRoundTrip) {
  const std::string in =
      "a = 0.69999999999999996\nb = [0.10000000000000001, 2.5, 3]\nc = \"0.69999999999999996\"\n"
      "d = 1e-05\n# 0.30000000000000004 in a comment\nn = 12\nf = 1.0\ng = -0.30000000000000004\n"
      "h = [\n  0.20000000000000001,\n  7\n]\n";
  const std::string out = shortest_floats(in);
  EXPECT_NE(out.find("a = 0.7\n"), std::string::npos) << out;
  EXPECT_NE(out.find("b = [0.1, 2.5, 3]"), std::string::npos) << out;
  EXPECT_NE(out.find("c = \"0.69999999999999996\""), std::string::npos) << out;  // strings untouched
  EXPECT_NE(out.find("d = 1e-05"), std::string::npos) << out;
  EXPECT_NE(out.find("# 0.30000000000000004 in a comment"), std::string::npos) << out;
  EXPECT_NE(out.find("n = 12\n"), std::string::npos) << out;
  EXPECT_NE(out.find("f = 1.0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("g = -0.30000000000000004"), std::string::npos) << out;  // its shortest form
  EXPECT_NE(out.find("  0.2,\n"), std::string::npos) << out;
}

TEST(TomlText, SavedProjectHasNoFloatNoiseNorEmptyProgram) {
  Project p;
  p.name = "noise";
  p.reward.w_language = 0.7;
  p.solver.ppo.learning_rate = 0.0003;
  p.reward.program.clear();
  const std::string text = to_toml(p);
  EXPECT_EQ(text.find("0.69999999999999996"), std::string::npos) << text;
  EXPECT_EQ(text.find("00000000"), std::string::npos) << text;
  EXPECT_EQ(text.find("program = ''"), std::string::npos) << text;
  EXPECT_EQ(text.find("program = \"\""), std::string::npos) << text;
  EXPECT_NE(text.find("0.7"), std::string::npos) << text;
  // It loads back to the same bits.
  const Project q = parse_project(text, "noise.toml");
  EXPECT_EQ(q.reward.w_language, 0.7);
  EXPECT_EQ(q.solver.ppo.learning_rate, 0.0003);
  EXPECT_EQ(q.reward.program, "");
  EXPECT_EQ(to_toml(q), text);
}
