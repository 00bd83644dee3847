// The hostile inputs of issue #21 against the built CLI: each gives a clear message and the
// documented exit code (3 invalid input file, 1 failure), never a signal or a hang.
#include <sys/stat.h>

#include <string>

#include "tests/app/cli_test_util.h"
#include "tests/temp_cleanup.h"

namespace grove::clitest {
namespace {

const std::string kBad = "tests/testdata/models/bad/";

TEST(CliHostile, DottedKeyOfHundredThousandPartsIsExit3) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  std::string key = "a";
  for (int i = 1; i < 100000; ++i) key += ".a";
  write_text(d / "P.toml", key + " = 1\n");
  CliResult r = run_grove("check '" + (d / "P.toml").string() + "'");
  EXPECT_EQ(r.code, 3) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("P.toml:1: TOML nests deeper"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 1000u);
}

TEST(CliHostile, SubnormalDampingIsExit3) {
  CliResult r = run_grove("sim " + kBad + "subnormal_damping.xml --steps 50");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("subnormal_damping.xml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("subnormal"), std::string::npos) << r.output;
}

TEST(CliHostile, HugeCollisionOriginIsExit3ForInfoAndSim) {
  for (const char* cmd : {"info ", "sim "}) {
    CliResult r = run_grove(std::string(cmd) + kBad + "urdf_huge_origin.urdf");
    EXPECT_EQ(r.code, 3) << cmd << r.output;
    EXPECT_NE(r.output.find("urdf_huge_origin.urdf:6"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("allowed range"), std::string::npos) << r.output;
  }
}

TEST(CliHostile, NonRegularFilesAreExit3NotAHang) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  const fs::path fifo = d / "fifo.xml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& args : {std::string("sim /dev/zero"), "info '" + fifo.string() + "'",
                                  std::string("check /dev/zero"), std::string("sim models/cartpole.xml --steps 10 --out /dev/null")}) {
    CliResult r = run_grove(args);  // hung before (FIFO) or filled the memory (/dev/zero)
    if (args.find("--out") != std::string::npos) {
      EXPECT_EQ(r.code, 0) << args << "\n" << r.output;  // writing to a device is fine
      continue;
    }
    EXPECT_EQ(r.code, 3) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(CliHostile, RewardProgramFromADeviceIsExit3) {
  CliResult r = run_grove("reward check /dev/zero");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
}

// The reward program: a 100,000-character string literal crashed the normaliser's
// std::regex in the grove process. Now refused by the source limits, like any program the
// sandbox rejects: an invalid input file, exit 3, with the line, for check and eval alike.
TEST(CliHostile, RewardProgramWithAHugeLiteralIsExit3) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  write_text(d / "long.py", "def compute_reward(body_pos: torch.Tensor):\n    name = '" + std::string(100000, 'a') +
                                "'\n    h = body_pos[:, 2, 2]\n    return h, {'h': h}\n");
  write_text(d / "syntax.py", "def compute_reward(body_pos: torch.Tensor):\n    h = (body_pos[:, 2, 2]\n    return h, {}\n");
  write_text(d / "states.csv", "");
  CliResult sim = run_grove("sim models/humanoid15.xml --steps 3 --out '" + (d / "states.csv").string() + "'");
  ASSERT_EQ(sim.code, 0) << sim.output;
  for (const char* name : {"long.py", "syntax.py"}) {
    const std::string f = name;
    const std::string path = (d / f).string();
    CliResult c = run_grove("reward check '" + path + "'");
    EXPECT_EQ(c.code, 3) << f << "\n" << c.output.substr(0, 2000);
    EXPECT_NE(c.output.find(path), std::string::npos) << c.output.substr(0, 2000);
    EXPECT_NE(c.output.find(f == "long.py" ? "line 2" : "line "), std::string::npos) << c.output.substr(0, 2000);
    EXPECT_LT(c.output.size(), 5000u) << f;
    CliResult e = run_grove("reward eval '" + path + "' --states '" + (d / "states.csv").string() + "'");
    EXPECT_EQ(e.code, 3) << f << "\n" << e.output.substr(0, 2000);
  }
}

TEST(CliHostile, InfoJsonWithInvalidUtf8NamesIsExit0) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  write_text(d / "m.xml", "<mujoco model=\"bad\xff\xfename\"><worldbody><body name=\"b\xc3\" pos=\"0 0 1\">"
                          "<freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>\n");
  CliResult r = run_grove("info --json '" + (d / "m.xml").string() + "'");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\xef\xbf\xbd"), std::string::npos) << r.output;  // U+FFFD
}

TEST(CliHostile, MeaninglessSettingsAreExit3WithTheLine) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  fs::path p = project_copy("quickstart", d);
  std::string text = read_text(p) + "\n[solver.ppo]\ngamma = 2.0\n";
  write_text(p, text);
  int line = 0;
  for (size_t i = 0, n = 1; i < text.size(); ++i) {
    if (text.compare(i, 5, "gamma") == 0 && (i == 0 || text[i - 1] == '\n')) line = (int)n;
    if (text[i] == '\n') ++n;
  }
  CliResult r = run_grove("check '" + p.string() + "'");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find(p.string() + ":" + std::to_string(line) + ": solver.ppo.gamma"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace grove::clitest
