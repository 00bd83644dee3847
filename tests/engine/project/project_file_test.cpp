#include "engine/project/project_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using grove::project::Project;
using grove::project::ProjectError;

namespace {
std::string error_of(const std::string& path) {
  try {
    grove::project::load_project(path);
  } catch (const ProjectError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ProjectFile, QuickstartLoadsAndChecksClean) {
  Project p = grove::project::load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  EXPECT_EQ(p.name, "quickstart");
  EXPECT_EQ(p.task.name, "skill");
  EXPECT_EQ(p.task.instruction, "raise both arms above your head");
  EXPECT_TRUE(fs::exists(p.resolve(p.model.path))) << p.resolve(p.model.path);
  EXPECT_TRUE(grove::project::check_project(p).empty());
}

TEST(ProjectFile, MinimalFileKeepsEveryDefault) {
  Project p = grove::project::parse_project("schema = 1\n", "mem.toml");
  Project d;
  EXPECT_EQ(grove::project::to_toml(p), grove::project::to_toml(d));
  EXPECT_EQ(p.sim.seed, d.sim.seed);
  EXPECT_EQ(p.sim.physics_hz, 120.0);
  EXPECT_EQ(p.sim.control_hz, 30.0);
}

TEST(ProjectFile, SaveLoadRoundTripsEveryField) {
  Project p;
  p.name = "round trip";
  p.description = "quotes \" and \\ backslashes";
  p.task.name = "hold";
  p.task.episode_seconds = 2.5;
  p.sim.seed = 123456789012LL;
  p.sim.workers = 2;
  p.assist.upright = false;
  p.output.styles = {"studio"};
  p.reward.component_weights = {{"arms_up", 2.0}, {"upright", 0.25}};
  fs::path dir = fs::temp_directory_path() / "grove_project_roundtrip";
  fs::create_directories(dir);
  std::string path = (dir / "p.toml").string();
  grove::project::save_project(p, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  Project q = grove::project::load_project(path);
  EXPECT_EQ(grove::project::to_toml(p), grove::project::to_toml(q));
  EXPECT_EQ(q.sim.seed, 123456789012LL);
  EXPECT_EQ(q.task.name, "hold");
  EXPECT_EQ(q.output.styles, std::vector<std::string>{"studio"});
  EXPECT_FALSE(q.assist.upright);
  EXPECT_EQ(q.reward.component_weights, p.reward.component_weights);
  fs::remove_all(dir);
}

TEST(ProjectFile, ChangingADefaultChangesTheOutput) {
  // Guards the round-trip test above against a writer that ignores values.
  Project a, b;
  b.sim.seed = a.sim.seed + 1;
  EXPECT_NE(grove::project::to_toml(a), grove::project::to_toml(b));
}

TEST(ProjectFile, ComponentWeightsAreATableAndBounded) {
  Project p = grove::project::parse_project(
      "schema = 1\n[reward.component_weights]\narms_up = 3\nupright = 5000.0\n", "w.toml");
  EXPECT_EQ(p.reward.component_weights.at("arms_up"), 3.0);  // integers read as numbers
  auto problems = grove::project::check_project(p);
  bool found = false;
  for (const auto& s : problems) found = found || s.find("reward.component_weights.upright") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(ProjectFile, SemanticChecksNameTheKey) {
  Project p = grove::project::parse_project("schema = 1\n[sim]\ncontrol_hz = 50.0\nphysics_hz = 120.0\n", "x.toml");
  auto problems = grove::project::check_project(p);
  bool found = false;
  for (const auto& s : problems) found = found || s.find("sim.physics_hz") != std::string::npos;
  EXPECT_TRUE(found);
}

// Every malformed project in testdata gives its expected error with file and line; none crashes.
TEST(ProjectFile, MalformedFilesGiveClearErrors) {
  fs::path dir = fs::path(GROVE_TESTDATA_DIR) / "projects" / "bad";
  std::map<std::string, std::string> expected;
  std::ifstream table(dir / "EXPECTED.txt");
  std::string line;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto bar = line.find(" | ");
    ASSERT_NE(bar, std::string::npos) << line;
    expected[line.substr(0, bar)] = line.substr(bar + 3);
  }
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".toml") continue;
    ++seen;
    ASSERT_TRUE(expected.count(name)) << name << " is not listed in EXPECTED.txt";
    std::string err = error_of(entry.path().string());
    EXPECT_NE(err.find(name), std::string::npos) << name << ": " << err;
    EXPECT_NE(err.find(expected[name]), std::string::npos) << name << ": got '" << err << "', want '" << expected[name] << "'";
  }
  EXPECT_EQ(seen, static_cast<int>(expected.size()));
  EXPECT_GE(seen, 15);
}

TEST(ProjectFile, MissingFileAndDirectoryAreClear) {
  EXPECT_NE(error_of("/nonexistent/p.toml").find("not found"), std::string::npos);
  EXPECT_NE(error_of(GROVE_TESTDATA_DIR).find("directory"), std::string::npos);
}
