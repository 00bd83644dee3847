// report.json / report.md carry the no-fall check, each skill check, the verdict and the
// naturalness figures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/project/run_report.h"

using namespace grove;

namespace {
project::RunResult result() {
  project::RunResult r;
  r.project_name = "t";
  r.instruction = "raise both arms above your head";
  r.task = "skill";
  r.solver = "mpc";
  r.checks = {{"no_fall", false, "stand mode: head >= 90% of standing; floor contact: torso 8.80 s from t = 1.20 s", 0.07},
              {"hands_above_head", false, "both hands above the top of the head, held >= 0.5 s: never", 0.0}};
  r.has_naturalness = true;
  r.naturalness.foot_slide_mps = 0.25;
  r.naturalness.stance_width_ratio = 1.8;
  r.naturalness.stance_width_max_ratio = 2.5;
  r.naturalness.joint_limit_share = 0.2;
  r.naturalness.joint_dofs = 28;
  r.naturalness.mean_jerk = 150;
  r.naturalness.has_symmetry = true;
  r.naturalness.symmetry_error_m = 0.4;
  r.naturalness.has_assist = true;
  r.naturalness.assist_mean_share = 0.12;
  r.naturalness.assist_max_share = 0.3;
  return r;
}
}  // namespace

TEST(RunReport, ChecksVerdictAndFigures) {
  project::Project p;
  project::RunResult r = result();
  auto j = nlohmann::json::parse(project::report_json(p, r));
  EXPECT_FALSE(j.at("passed").get<bool>());
  ASSERT_EQ(j.at("checks").size(), 2u);
  EXPECT_EQ(j.at("checks")[0].at("name"), "no_fall");
  EXPECT_DOUBLE_EQ(j.at("naturalness").at("foot_slide_mps").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j.at("naturalness").at("assist_mean_share").get<double>(), 0.12);
  EXPECT_DOUBLE_EQ(j.at("naturalness").at("symmetry_error_m").get<double>(), 0.4);
  EXPECT_EQ(j.at("naturalness").at("joint_dofs").get<int>(), 28);
  std::string md = project::report_markdown(p, r);
  EXPECT_NE(md.find("## Checks: FAIL"), std::string::npos) << md;
  EXPECT_NE(md.find("| no_fall | FAIL |"), std::string::npos) << md;
  EXPECT_NE(md.find("| stance_width_ratio | 1.8 |"), std::string::npos) << md;
  EXPECT_NE(md.find("assist_max_share"), std::string::npos) << md;

  for (auto& c : r.checks) c.passed = true;
  r.has_naturalness = false;
  j = nlohmann::json::parse(project::report_json(p, r));
  EXPECT_TRUE(j.at("passed").get<bool>());
  EXPECT_TRUE(j.at("naturalness").is_null());
  EXPECT_NE(project::report_markdown(p, r).find("## Checks: PASS"), std::string::npos);
}
