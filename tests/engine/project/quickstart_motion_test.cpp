// The quickstart as a user runs it (assist off, the project's own settings): the humanoid
// raises both hands above its head while standing, and the same checks fail when that
// very trajectory is laid on the floor (the fall that issue 12 saw reported as a PASS).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "engine/eval/skill_checks.h"
#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"
#include "engine/project/project_file.h"
#include "engine/project/run_pipeline.h"
#include "tests/engine/project/find_check.h"
#include "tests/temp_cleanup.h"
#include "engine/model/body_state.h"

namespace grove::project {
namespace {

namespace fs = std::filesystem;

using testing::find_check;

// The trajectory rotated -90 degrees about y around the start's pelvis and lowered to the
// floor: every joint angle as it was, the body on its back.
std::vector<float> laid_on_its_back(const std::vector<float>& traj, int bodies) {
  const model::Quat r{std::cos(-M_PI / 4), 0, std::sin(-M_PI / 4), 0};  // w x y z
  const model::Vec3 pivot{traj[0], traj[1], traj[2]};
  std::vector<float> out(traj.size(), 0.0f);
  const size_t frames = traj.size() / (static_cast<size_t>(bodies) * model::kBodyStateWidth);
  for (size_t f = 0; f < frames; ++f) {
    for (int b = 0; b < bodies; ++b) {
      const float* s = &traj[(f * bodies + b) * model::kBodyStateWidth];
      float* o = &out[(f * bodies + b) * model::kBodyStateWidth];
      const model::Vec3 p = model::qrotate(r, {s[0] - pivot[0], s[1] - pivot[1], s[2] - pivot[2]});
      o[0] = static_cast<float>(p[0] + pivot[0]);
      o[1] = static_cast<float>(p[1] + pivot[1]);
      o[2] = static_cast<float>(p[2] + 0.15);  // the pelvis axis just above the floor
      model::set_row_quat_wxyz(o, model::qmul(r, model::row_quat_wxyz(s)));
    }
  }
  return out;
}

TEST(QuickstartMotion, RaisesBothHandsWhileStandingAndTheFallenTrajectoryFails) {
  const Project p = load_project(std::string(GROVE_SOURCE_DIR) + "/projects/quickstart.toml");
  ASSERT_FALSE(p.assist.upright) << "the quickstart runs without the upright assist";
  RunOptions o;
  const fs::path root = fs::temp_directory_path() / ("grove_quickstart_motion_" + std::to_string(::getpid()));
  grove::test::TempCleanup::remove_at_exit(root);
  o.runs_root = root.string();
  const RunResult r = run_project(p, o);
  const eval::SkillCheck* no_fall = find_check(r.checks, "no_fall");
  const eval::SkillCheck* hands = find_check(r.checks, "hands_above_head");
  ASSERT_NE(no_fall, nullptr);
  ASSERT_NE(hands, nullptr);
  EXPECT_TRUE(no_fall->passed) << no_fall->detail;
  EXPECT_TRUE(hands->passed) << hands->detail;
  EXPECT_TRUE(eval::all_passed(r.checks));

  const auto spec = model::load_model(p.resolve(p.model.path));
  const int bodies = static_cast<int>(spec.bodies.size());
  const std::vector<float> lying = laid_on_its_back(r.trajectory, bodies);
  const eval::TrajectoryView view{lying.data(), r.frames, bodies, r.frame_dt};
  const auto fallen = eval::run_skill_checks(p.task.instruction, p.task.name, skill_check_model(spec), view);
  const eval::SkillCheck* nf = find_check(fallen, "no_fall");
  const eval::SkillCheck* fh = find_check(fallen, "hands_above_head");
  ASSERT_NE(nf, nullptr);
  ASSERT_NE(fh, nullptr);
  EXPECT_FALSE(nf->passed) << nf->detail;
  EXPECT_FALSE(fh->passed) << fh->detail;
  EXPECT_FALSE(eval::all_passed(fallen));
}

}  // namespace
}  // namespace grove::project
