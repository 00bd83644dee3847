// Key-by-key differences between a checkpoint's project settings and the current project.
#include <gtest/gtest.h>

#include "engine/project/settings_diff.h"

using grove::project::settings_differences;

TEST(SettingsDiff, NamesChangedLeafKeysWithBothValues) {
  const std::string a = "schema = 1\n[sim]\nseed = 1\ncontrol_hz = 30.0\n[solver.ppo]\nhidden = [400, 200]\n";
  const std::string b = "schema = 1\n[sim]\nseed = 2\ncontrol_hz = 30.0\n[solver.ppo]\nhidden = [400, 100]\n";
  const auto d = settings_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "sim.seed: 1 -> 2");
  EXPECT_NE(d[1].find("solver.ppo.hidden"), std::string::npos) << d[1];
  EXPECT_TRUE(settings_differences(a, a).empty());
}

TEST(SettingsDiff, AddedOrRemovedKeysAreNotDifferences) {
  const std::string old_schema = "[sim]\nseed = 1\n";
  const std::string new_schema = "[sim]\nseed = 1\nworkers = 2\n[assist]\nupright = true\n";
  EXPECT_TRUE(settings_differences(old_schema, new_schema).empty());
  EXPECT_TRUE(settings_differences(new_schema, old_schema).empty());
}

TEST(SettingsDiff, UnparsableStoredSettingsAreOneClearDifference) {
  const auto d = settings_differences("[sim\nseed = ", "[sim]\nseed = 1\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("do not parse"), std::string::npos) << d[0];
}
