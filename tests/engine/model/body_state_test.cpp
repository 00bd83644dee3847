// The body-state format has one owner (engine/model/body_state.h): its fields tile the width,
// the view reads what forward kinematics writes, and no other file in engine/, render/ or
// app/ spells the width or an offset (scripts/lint_body_state.sh), which would catch the reads
// by offset it replaced.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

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

// The row helpers read and write model::Quat order (w x y z) over the xyzw storage.
TEST(BodyState, RowQuaternionRoundTrips) {
  std::vector<float> row(kBodyStateWidth, 0.0f);
  set_row_quat_wxyz(row.data(), {0.5, 0.1, 0.2, 0.3});
  EXPECT_FLOAT_EQ(row[body_state::kQuatW], 0.5f);
  EXPECT_FLOAT_EQ(row[body_state::kQuat], 0.1f);
  const auto q = row_quat_wxyz(row.data());
  EXPECT_FLOAT_EQ(float(q[0]), 0.5f);
  EXPECT_FLOAT_EQ(float(q[3]), 0.3f);
  row[body_state::kAngVel + 2] = 4.0f;
  EXPECT_EQ(row_vec3(row.data(), body_state::kAngVel)[2], 4.0);
  const BodyStateView v(row.data(), 1);
  EXPECT_EQ(v.quat_wxyz(0), q);
}

// The lint flags each kind of spelling it exists for, in a file of a fixture tree.
TEST(BodyState, LintCatchesOffsetReadsAliasesAndStrides) {
  namespace fs = std::filesystem;
  const std::string lint = std::string(GROVE_SOURCE_DIR) + "/scripts/lint_body_state.sh";
  const fs::path root = fs::temp_directory_path() / ("grove_lint_body_state_" + std::to_string(::getpid()));
  const auto flags = [&](const std::string& line) {
    fs::remove_all(root);
    fs::create_directories(root / "engine" / "x");
    std::ofstream(root / "engine" / "x" / "a.cpp") << "// reads body_states\n" << line << "\n";
    return std::system((lint + " " + root.string() + " > /dev/null 2>&1").c_str()) != 0;
  };
  EXPECT_TRUE(flags("const float w = s[6];"));
  EXPECT_TRUE(flags("const float vx = bi[7];"));
  EXPECT_TRUE(flags("float* r = s + b * 13;"));
  EXPECT_TRUE(flags("constexpr int W = model::kBodyStateWidth;"));
  EXPECT_TRUE(flags("x = s[b * kBodyStateWidth + 2];"));
  EXPECT_FALSE(flags("const float w = s[model::body_state::kQuatW];"));
  EXPECT_FALSE(flags("const float r = R[7];  // lint: not a body state"));
  EXPECT_FALSE(flags("// issue #13"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace grove::model
