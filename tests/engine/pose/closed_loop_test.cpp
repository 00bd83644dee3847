// The closed loop of issue 15: humanoid15 drawn in the studio style in 24 known poses from
// varied cameras -> MoveNet -> retarget -> recovered vs drawn joint values.
#include "engine/model/model_loader.h"
#include "engine/pose/closed_loop.h"
#include "render/frame_source_gl.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

TEST(ClosedLoop, Humanoid15StudioRendersRecoverTheirJointAngles) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  std::unique_ptr<render::GlFrameSource> frames;
  try {
    frames = std::make_unique<render::GlFrameSource>();
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no off-screen GL: " << e.what();
  }
  const model::ModelSpec spec = model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  const std::vector<LoopCase> cases = humanoid15_loop_cases();
  ASSERT_GE(cases.size(), 20u);
  auto det = make_detector("movenet-lightning");
  LoopReport r = run_closed_loop(spec, cases, *frames, *det);
  std::cout << loop_report_json(r).substr(0, 0);
  EXPECT_EQ(r.failed_cases, 0);
  EXPECT_GE(r.comparisons, 80);
  for (const JointError& e : r.joints) {
    std::cout << "[ loop    ] " << e.logical << ": " << e.scored << " scored, mean " << e.mean_abs_deg << " deg, max "
              << e.max_abs_deg << "\n";
    EXPECT_GE(e.scored, 4) << e.logical;
    EXPECT_LE(e.mean_abs_deg, 15.0) << e.logical;
  }
  EXPECT_LE(r.mean_abs_deg, 10.0);
  // The mirror allowance is for the faceless mannequin, not a blanket pass.
  EXPECT_LE(r.mirrored_cases, 8);
}

}  // namespace
}  // namespace grove::pose
