// grove walk check | eval and grove pose --library: the seed's checks pass on the neutral pose,
// bad libraries and folders get exit 3 with the file and key named, the zero-action baseline
// prints its per-start table.
#include "tests/app/cli_test_util.h"

namespace grove::clitest {
namespace {

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

TEST(CliWalk, CheckPassesOnTheNeutralPoseAndWritesTheHold) {
  fs::path d = temp_dir("walk");
  CliResult r = run_grove("walk check --pose neutral --hold-steps 60 --out '" + d.string() + "'");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("t= 0  right_knee"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS  zero_step"), std::string::npos);
  EXPECT_NE(r.output.find("PASS  hold: stable for 60 steps"), std::string::npos);
  EXPECT_NE(r.output.find("PASS  joint left_shoulder_roll"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "hold_neutral.csv"));
  EXPECT_TRUE(fs::exists(d / "check.json"));
}

TEST(CliWalk, BadLibrariesAndFoldersExit3) {
  fs::path d = temp_dir("walk");
  write(d / "short.json",
        "{\"format\":\"grove.pose_library\",\"version\":1,\"joint_map\":[\"right_knee\"],\"poses\":[{\"theta\":[1,2]}]}");
  CliResult r = run_grove("walk check --library '" + (d / "short.json").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("poses[0].theta"), std::string::npos) << r.output;
  r = run_grove("walk check --library '" + (d / "missing.json").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  r = run_grove("walk check --pose seven");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run_grove("pose --library '" + (d / "short.json").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("folder of images"), std::string::npos) << r.output;
  r = run_grove("walk eval projects/quickstart.toml zero");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("task.name"), std::string::npos) << r.output;
}

TEST(CliWalk, ZeroActionBaselineTable) {
  CliResult r = run_grove("walk eval projects/walk_ppo.toml zero --seconds 1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("photo_cameraman.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("summary: 0 of 16 starts"), std::string::npos) << r.output;  // nobody walks 1 m standing still
}

}  // namespace
}  // namespace grove::clitest
