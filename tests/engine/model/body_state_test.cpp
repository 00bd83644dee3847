// The body-state format has one owner (engine/model/body_state.h): its fields tile the width,
// the view reads what forward kinematics writes, and no other file in engine/, render/ or
// app/ spells the width or an offset (scripts/lint_body_state.sh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"

namespace grove::model {
namespace {

TEST(BodyState, FieldsTileTheWidth) {
  namespace bs = body_state;
  EXPECT_EQ(bs::kPos, 0);
  EXPECT_EQ(bs::kQuat, bs::kPos + 3);
  EXPECT_EQ(bs::kLinVel, bs::kQuat + 4);
  EXPECT_EQ(bs::kAngVel, bs::kLinVel + 3);
  EXPECT_EQ(bs::kWidth, bs::kAngVel + 3);
  EXPECT_EQ(bs::kQuatW, bs::kQuat + 3);
  EXPECT_EQ(body_index(2, bs::kLinVel), size_t(2 * kBodyStateWidth + 7));
  EXPECT_EQ(frame_offset(3, 5), size_t(3 * 5 * kBodyStateWidth));
  EXPECT_EQ(state_floats(5, 3), frame_offset(3, 5));
}

// Forward kinematics of the humanoid writes unit quaternions (w last) and positions the
// view reads back: the root at its defined height, the head above it.
TEST(BodyState, ViewReadsForwardKinematics) {
  const ModelSpec spec = load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  const std::vector<float> s = forward_kinematics(spec, default_dof_positions(spec));
  const int n = static_cast<int>(spec.bodies.size());
  ASSERT_EQ(s.size(), state_floats(spec.bodies.size()));
  const BodyStateView v(s.data(), n);
  int head = -1;
  for (int b = 0; b < n; ++b) {
    double q2 = 0;
    for (int k = 0; k < 4; ++k) q2 += double(v.quat(b, k)) * v.quat(b, k);
    EXPECT_NEAR(q2, 1.0, 1e-5) << spec.bodies[b].name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v.lin_vel(b, k), 0.0f);
    if (spec.bodies[b].name.find("head") != std::string::npos) head = b;
  }
  ASSERT_GE(head, 0);
  EXPECT_GT(v.pos(head, 2), v.pos(0, 2));
  EXPECT_EQ(v.body(head), s.data() + body_index(static_cast<size_t>(head)));
}

TEST(BodyState, NoWidthOrOffsetOutsideTheHeader) {
  const std::string cmd = std::string(GROVE_SOURCE_DIR) + "/scripts/lint_body_state.sh > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "run scripts/lint_body_state.sh for the offending lines";
}

}  // namespace
}  // namespace grove::model
