// The hostile inputs of issue #21 against the built CLI: each gives a clear message and the
// documented exit code (3 invalid input file, 1 failure), never a signal or a hang.
#include <sys/stat.h>

#include <algorithm>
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

// As --states or reward.program (which grove check accepted) a device grew the memory to 4.4 GB.
TEST(CliHostile, StatesAndProjectRewardProgramFromADeviceAreExit3) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  write_text(d / "ok.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    return h, {'h': h}\n");
  CliResult e = run_grove("reward eval '" + (d / "ok.py").string() + "' --states /dev/zero");
  EXPECT_EQ(e.code, 3) << e.output;
  EXPECT_NE(e.output.find("/dev/zero: is not a regular file"), std::string::npos) << e.output;

  const fs::path fifo = d / "program.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& program : {std::string("/dev/zero"), fifo.string()}) {
    fs::path p = project_copy("quickstart", d);
    std::string text = read_text(p) + "\n[reward]\nprogram = \"" + program + "\"\n";
    write_text(p, text);
    const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));  // the last line
    CliResult c = run_grove("check '" + p.string() + "'");
    EXPECT_EQ(c.code, 3) << c.output;
    EXPECT_NE(c.output.find(p.string() + ":" + std::to_string(line) + ": reward.program: not a regular file: " + program),
              std::string::npos)
        << c.output;
  }
}

// The reward program: a 100,000-character string literal crashed the normaliser's
// std::regex in the grove process. Now refused by the source limits, like any program the
// sandbox rejects: an invalid input file, exit 3, with the line, for check and eval alike.
TEST(CliHostile, RewardProgramWithAHugeLiteralIsExit3) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  write_text(d / "long.py", "def compute_reward(body_pos: torch.Tensor):\n    name = '" + std::string(100000, 'a') +
                                "'\n    h = body_pos[:, 2, 2]\n    return h, {'h': h}\n");
  // The other two places for the literal: a comment and a component name.
  write_text(d / "comment.py", "def compute_reward(body_pos: torch.Tensor):\n    # " + std::string(100000, 'c') +
                                   "\n    h = body_pos[:, 2, 2]\n    return h, {'h': h}\n");
  write_text(d / "component.py", "def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    return h, {'" +
                                     std::string(100000, 'n') + "': h}\n");
  write_text(d / "syntax.py", "def compute_reward(body_pos: torch.Tensor):\n    h = (body_pos[:, 2, 2]\n    return h, {}\n");
  write_text(d / "states.csv", "");
  CliResult sim = run_grove("sim models/humanoid15.xml --steps 3 --out '" + (d / "states.csv").string() + "'");
  ASSERT_EQ(sim.code, 0) << sim.output;
  const std::pair<const char*, const char*> files[] = {
      {"long.py", "line 2"}, {"comment.py", "line 2"}, {"component.py", "line 3"}, {"syntax.py", "line "}};
  for (const auto& [name, line] : files) {
    const std::string f = name;
    const std::string path = (d / f).string();
    CliResult c = run_grove("reward check '" + path + "'");
    EXPECT_EQ(c.code, 3) << f << "\n" << c.output.substr(0, 2000);
    EXPECT_NE(c.output.find(path), std::string::npos) << c.output.substr(0, 2000);
    EXPECT_NE(c.output.find(line), std::string::npos) << c.output.substr(0, 2000);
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

// `grove render` exited 2 (usage) for invalid input files. Each kind of bad file is exit 3 with
// a message naming the file; bad option values stay usage errors (exit 2).
TEST(CliHostile, RenderInvalidInputFilesAreExit3) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  const std::string dir = d.string() + "/";
  const std::string h15 = "models/humanoid15.xml";
  CliResult sim = run_grove("sim " + h15 + " --steps 3 --out '" + dir + "ok.csv'");
  ASSERT_EQ(sim.code, 0) << sim.output;
  const std::string csv = read_text(d / "ok.csv");
  const size_t row2 = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1);  // comment, header, row 1
  write_text(d / "badcell.csv", csv.substr(0, row2 + 1) + "1,0.1,nan\n");
  write_text(d / "header.csv", "x,y\n1,2\n");
  write_text(d / "bad.xml", "<mujoco><worldbody><body><geom size=\"-1\"/></body></worldbody></mujoco>\n");
  write_text(d / "bad.toml", "schema = 1\nname = [\n");
  write_text(d / "garbage.json", "{not json");
  write_text(d / "unknown.json", "{\"joints\": {\"no_such_joint\": 1}}");
  write_text(d / "batch_syntax.toml", "model = [\n");
  write_text(d / "batch_key.toml", "model = \"" + (source_root() / h15).string() + "\"\n[[job]]\nx = 1\n");
  write_text(d / "batch_pose.toml",
             "model = \"" + (source_root() / h15).string() + "\"\n[[pose]]\nname = \"p\"\nfile = \"garbage.json\"\n");
  const fs::path fifo = d / "fifo.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string args, names;
    int code;
  } cases[] = {
      {"/nonexistent/m.xml", "/nonexistent/m.xml", 3},
      {"'" + dir + "bad.xml'", dir + "bad.xml:1", 3},
      {"'" + dir + "bad.toml'", dir + "bad.toml:2", 3},
      {h15 + " --pose '" + dir + "garbage.json'", dir + "garbage.json", 3},
      {h15 + " --pose '" + dir + "unknown.json'", "no_such_joint", 3},
      {h15 + " --pose /dev/zero", "/dev/zero: is not a regular file", 3},
      {h15 + " --pose '" + dir + "missing.json'", dir + "missing.json", 3},
      {h15 + " --states '" + dir + "header.csv'", dir + "header.csv:1", 3},
      {h15 + " --states '" + dir + "badcell.csv'", dir + "badcell.csv:", 3},
      {"models/cartpole.xml --states '" + dir + "ok.csv'", dir + "ok.csv: 15 bodies", 3},
      {h15 + " --states '" + fifo.string() + "'", fifo.string() + ": is not a regular file", 3},
      {"--batch '" + dir + "batch_syntax.toml'", dir + "batch_syntax.toml:1", 3},
      {"--batch '" + dir + "batch_key.toml'", dir + "batch_key.toml", 3},
      {"--batch '" + dir + "batch_pose.toml'", dir + "garbage.json", 3},
      {"--batch /dev/zero", "/dev/zero: is not a regular file", 3},
      {h15 + " --size 7", "frame size 7x7", 2},
      {h15 + " --camera no_such_camera", "unknown camera", 2},
      {h15 + " --style no_such_style", "unknown style", 2},
  };
  for (const Case& c : cases) {
    CliResult r = run_grove("render " + c.args + " --out '" + dir + "out'");
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find("grove: error: "), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.names), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_LT(r.output.size(), 1000u) << c.args;
  }
}

// A 50 MB pose key gave a 52 MB error message. The pose file limit (16 MiB) refuses it before
// reading; a 15 MB key inside the limit is quoted a few hundred characters into the message.
TEST(CliHostile, HugePoseKeyGivesAShortMessage) {
  fs::path d = temp_dir("hostile");
  grove::test::TempCleanup::remove_at_exit(d);
  for (size_t key_bytes : {size_t(50) << 20, size_t(15) << 20}) {
    write_text(d / "key.json", "{\"joints\": {\"" + std::string(key_bytes, 'k') + "\": 1}}");
    CliResult r = run_grove("render models/humanoid15.xml --pose '" + (d / "key.json").string() + "' --out '" +
                            (d / "out").string() + "'");
    EXPECT_EQ(r.code, 3) << r.output.substr(0, 1000);
    EXPECT_NE(r.output.find((d / "key.json").string()), std::string::npos) << r.output.substr(0, 1000);
    EXPECT_NE(r.output.find(key_bytes > (16u << 20) ? "too large" : "unknown joint"), std::string::npos)
        << r.output.substr(0, 1000);
    EXPECT_LT(r.output.size(), 1000u) << key_bytes;
  }
}

}  // namespace
}  // namespace grove::clitest
