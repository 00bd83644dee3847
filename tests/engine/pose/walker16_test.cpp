// walker16 (models/walker16.xml): the seed's 16 joints with anatomical signs, so the retarget maps
// 16 of 16 with sign +1; forward kinematics confirms each sign.
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/pose/closed_loop.h"
#include "engine/pose/joint_angles.h"
#include "engine/pose/retarget.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

model::ModelSpec walker16() { return model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/walker16.xml"); }

// World position of a body's origin with one joint set (degrees).
model::Vec3 body_at(const model::ModelSpec& spec, const std::string& body, const std::string& joint, double deg) {
  std::vector<double> q = model::default_dof_positions(spec);
  if (!joint.empty()) q[model::dof_index(spec, joint)] = deg * M_PI / 180;
  const auto poses = model::body_poses(spec, q);
  for (size_t b = 0; b < spec.bodies.size(); ++b)
    if (spec.bodies[b].name == body) return poses[b].pos;
  ADD_FAILURE() << body;
  return {};
}

TEST(Walker16, HasTheSeedsSixteenJointsAndNamedFeet) {
  const model::ModelSpec spec = walker16();
  const std::vector<std::string> dofs = model::dof_names(spec);
  ASSERT_EQ(dofs.size(), 16u);
  for (const std::string& n : seed_joint_order()) {
    std::string joint = n;
    if (n.size() > 4 && n.compare(n.size() - 4, 4, "_abd") == 0) joint = n.substr(0, n.size() - 4) + "_roll";
    EXPECT_GE(model::dof_index(spec, joint), 0) << joint;
  }
  EXPECT_EQ(spec.actuators.size(), 16u);
  for (const model::JointSpec& j : spec.joints) {
    if (j.type == model::JointType::Hinge) {
      EXPECT_TRUE(j.limited) << j.name;
    }
  }
  int feet = 0;
  for (const model::BodySpec& b : spec.bodies) feet += b.name == "right_foot" || b.name == "left_foot";
  EXPECT_EQ(feet, 2);
}

TEST(Walker16, RetargetMapsAllSixteenWithAnatomicalSigns) {
  const model::ModelSpec spec = walker16();
  JointAngles a;
  for (const std::string& n : seed_joint_order()) a.radians[n] = 0.3;
  Retarget r = retarget(a, &spec);
  EXPECT_EQ(r.mapped, 16);
  for (const RetargetEntry& e : r.entries) {
    EXPECT_EQ(e.sign, 1.0) << e.logical;
    EXPECT_NEAR(e.model_value, 0.3, 1e-9) << e.logical;
  }
  // Positive = anatomical direction, seen in forward kinematics (x forward, y left, z up).
  const model::Vec3 foot0 = body_at(spec, "right_foot", "", 0);
  EXPECT_GT(body_at(spec, "right_foot", "right_hip_pitch", 40)[0], foot0[0] + 0.3);   // thigh forward
  EXPECT_LT(body_at(spec, "right_foot", "right_hip_roll", 30)[1], foot0[1] - 0.2);    // right leg outward (-y)
  EXPECT_GT(body_at(spec, "left_foot", "left_hip_roll", 30)[1], body_at(spec, "left_foot", "", 0)[1] + 0.2);
  EXPECT_LT(body_at(spec, "right_foot", "right_knee", 60)[0], foot0[0] - 0.2);        // shin backward
  EXPECT_GT(body_at(spec, "right_hand", "right_shoulder_pitch", 90)[0], 0.4);          // arm forward
  EXPECT_LT(body_at(spec, "right_hand", "right_shoulder_roll", 90)[1], -0.6);          // right arm out
  EXPECT_GT(body_at(spec, "left_hand", "left_elbow", 90)[0], 0.2);                     // forearm forward
}

TEST(Walker16, ClosedLoopCasesConvertFromHumanoid15) {
  const model::ModelSpec spec = walker16();
  std::vector<LoopCase> cases = loop_cases_for(spec);
  ASSERT_EQ(cases.size(), humanoid15_loop_cases().size());
  for (const LoopCase& c : cases)
    for (const auto& [joint, deg] : c.joints_deg) EXPECT_GE(model::dof_index(spec, joint), 0) << c.name << " " << joint;
  EXPECT_DOUBLE_EQ(cases[0].joints_deg.at("right_hip_pitch"), 30.0);  // humanoid15 right_hip_y -30
  EXPECT_DOUBLE_EQ(cases[12].joints_deg.at("right_shoulder_roll"), 90.0);  // t_pose: right_shoulder_x -90
}

}  // namespace
}  // namespace grove::pose
