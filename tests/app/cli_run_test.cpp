// grove run / check / info end to end through the binary (GROVE_CLI).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "render/video_writer.h"
#include "tests/app/cli_test_util.h"

using namespace grove::clitest;

TEST(CliRun, QuickstartWritesReportStatesVideosAndPlots) {
  fs::path out = temp_dir("run");
  CliResult r = run_grove("run projects/quickstart.toml --seconds 3 -q --out '" + out.string() + "'");
  // Exit 1 = a check failed (the humanoid fell: issue 12); the run and its report are complete either way.
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  EXPECT_EQ(r.code == 1, r.output.find(" FAIL ") != std::string::npos) << r.output;
  fs::path run = only_run(out);
  for (const char* f : {"report.json", "report.md", "result/states.csv", "project.toml", "metrics.csv"})
    EXPECT_TRUE(fs::exists(run / f)) << f << "\n" << r.output;
  EXPECT_GT(fs::file_size(run / "result/states.csv"), 100u);
  auto report = nlohmann::json::parse(read_text(run / "report.json"));
  int videos = 0, plots = 0;
  for (const auto& m : report.at("media")) {
    std::string kind = m.at("kind"), path = m.at("path");
    fs::path file = run / path;
    ASSERT_TRUE(fs::exists(file)) << path;
    EXPECT_GT(fs::file_size(file), 0u) << path;
    if (kind.rfind("video", 0) == 0) {
      grove::render::VideoInfo v = grove::render::probe_video(file.string());
      EXPECT_GT(v.frames, 10) << path;
      EXPECT_GT(v.width, 0);
      ++videos;
    }
    if (kind.rfind("plot", 0) == 0) ++plots;
  }
  EXPECT_EQ(videos, 2) << "one video per style (sim, studio)\n" << report.at("media").dump();
  EXPECT_GE(plots, 1);
  // The summary names the check and the run folder.
  EXPECT_NE(r.output.find("hands_above_head"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no_fall"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("foot_slide_mps"), std::string::npos) << r.output;
  EXPECT_EQ(report.at("passed").get<bool>(), r.code == 0);
  EXPECT_NE(r.output.find(run.filename().string()), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST(CliCheck, GoodProjectsPassBadOnesNameTheLine) {
  for (const char* p : {"quickstart", "bow", "ant_forward", "cartpole_dqn", "cartpole_sac"}) {
    CliResult r = run_grove(std::string("check projects/") + p + ".toml");
    EXPECT_EQ(r.code, 0) << p << ": " << r.output;
    EXPECT_NE(r.output.find("ok"), std::string::npos) << r.output;
  }
  fs::path dir = temp_dir("check");
  write_text(dir / "unknown.toml", "schema = 1\nname = \"bad\"\n[model]\npath = \"" +
                                       (source_root() / "models/humanoid15.xml").string() +
                                       "\"\n[sim]\nbogus_key = 3\n");
  CliResult a = run_grove("check '" + (dir / "unknown.toml").string() + "'");
  EXPECT_EQ(a.code, 3) << a.output;
  EXPECT_NE(a.output.find("unknown.toml:6"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("bogus_key"), std::string::npos) << a.output;

  write_text(dir / "type.toml", "schema = 1\nname = \"bad\"\n[sim]\nseed = \"x\"\n");
  CliResult b = run_grove("check '" + (dir / "type.toml").string() + "'");
  EXPECT_EQ(b.code, 3) << b.output;
  EXPECT_NE(b.output.find("type.toml:4"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("sim.seed"), std::string::npos) << b.output;

  write_text(dir / "syntax.toml", "schema = 1\nname = \"bad\n");
  CliResult c = run_grove("check '" + (dir / "syntax.toml").string() + "'");
  EXPECT_EQ(c.code, 3) << c.output;
  EXPECT_NE(c.output.find("syntax.toml:2"), std::string::npos) << c.output;
  fs::remove_all(dir);
}

TEST(CliInfo, Humanoid15HasFifteenBodiesInSmplOrderAnd28Dof) {
  CliResult r = run_grove("info models/humanoid15.xml --json");
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  std::vector<std::string> names;
  for (const auto& b : j.at("bodies")) names.push_back(b.is_string() ? b.get<std::string>() : b.at("name").get<std::string>());
  const std::vector<std::string> smpl15 = {"pelvis",         "torso",          "head",       "right_upper_arm",
                                           "right_lower_arm", "right_hand",    "left_upper_arm", "left_lower_arm",
                                           "left_hand",      "right_thigh",    "right_shin", "right_foot",
                                           "left_thigh",     "left_shin",      "left_foot"};
  EXPECT_EQ(names, smpl15);
  EXPECT_EQ(j.at("dof_count").get<int>(), 28);
  EXPECT_EQ(j.at("actuator_count").get<int>(), 28);
  CliResult t = run_grove("info models/humanoid15.xml");
  ASSERT_EQ(t.code, 0);
  EXPECT_NE(t.output.find("bodies (15)"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("dofs: 28"), std::string::npos) << t.output;
}

// bench physics --only mujoco: just that part, and its iteration sweep trades speed for joint
// drift (3 QuickStep iterations leave far more than 40). Needs MuJoCo's humanoid.xml.
TEST(CliBench, PhysicsSweepShowsDriftFallingWithIterations) {
  const fs::path file = "/usr/share/mujoco/model/humanoid/humanoid.xml";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent (apt-get install libmujoco-samples)";
  CliResult r = run_grove("bench physics --only mujoco --steps 600 --repeats 1 --sweep 3,40");
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_FALSE(j.contains("humanoid15"));
  EXPECT_FALSE(j.contains("vecenv_scaling"));
  const auto& mj = j.at("mujoco_humanoid");
  EXPECT_FALSE(mj.at("ode").at("diverged").get<bool>());
  const auto& sweep = mj.at("ode_iteration_sweep");
  ASSERT_EQ(sweep.size(), 2u);
  EXPECT_EQ(sweep[0].at("solver_iterations").get<int>(), 3);
  EXPECT_EQ(sweep[1].at("solver_iterations").get<int>(), 40);
  const double coarse = sweep[0].at("joint_anchor_error_mean_m").get<double>();
  const double fine = sweep[1].at("joint_anchor_error_mean_m").get<double>();
  EXPECT_GT(coarse, 5 * fine) << r.output;
  if (mj.at("mujoco").value("available", false)) {
    EXPECT_GT(mj.at("ratio_ode_over_mujoco").get<double>(), 0.0);
    EXPECT_TRUE(sweep[0].contains("ratio_ode_over_mujoco_cpu"));
  }
  CliResult bad = run_grove("bench physics --only everything");
  EXPECT_EQ(bad.code, 2) << bad.output;
}
