// Framing (issue 18): the track camera keeps the whole body in the image, with raised arms
// and a kicking leg, at the aspect ratios the studio, run videos and batches use. Every body
// geom's bounding sphere is projected through the camera the renderer gets
// (resolve_camera, shared by the viewport, trajectory videos, frame sources and batches)
// and must lie inside the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "render/camera.h"
#include "render/scene.h"

using namespace grove;
using namespace grove::render;

namespace {

const std::string kHumanoid = std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml";

// The largest |NDC| coordinate any body geom reaches (<= 1: inside the image).
float worst_ndc(const Scene& scene, const CameraPose& cam, float aspect) {
  const Mat4f vp = cam.projection(aspect, 0.05f, 100.0f) * cam.view();
  const Vec3f f = (cam.target - cam.eye).normalized();
  const Vec3f s = f.cross(Vec3f(0, 0, 1)).normalized();
  const Vec3f u = s.cross(f);
  float worst = 0.0f;
  for (const auto& it : scene.items) {
    if (it.body < 0) continue;
    const Vec3f c = it.transform.block<3, 1>(0, 3);
    float r = it.size[0];
    if (it.type == model::GeomType::Capsule) r = it.size[0] + it.size[1];
    if (it.type == model::GeomType::Box) r = it.size.norm();
    for (const Vec3f& d : {s, Vec3f(-s), u, Vec3f(-u)}) {
      const Vec3f p = c + r * d;
      const Eigen::Vector4f q = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
      EXPECT_GT(q.w(), 0.0f) << "a body behind the camera";
      worst = std::max({worst, std::abs(q.x() / q.w()), std::abs(q.y() / q.w())});
    }
  }
  return worst;
}

// The dof values (at a joint limit) that put `body` furthest along `axis` (0 x, 2 z), one
// joint at a time over the given joints, from the defined pose.
std::vector<double> extreme_pose(const model::ModelSpec& spec, const std::vector<std::string>& joints, int body,
                                 int axis) {
  std::vector<double> q = model::default_dof_positions(spec);
  for (const auto& name : joints) {
    const int d = model::dof_index(spec, name);
    if (d < 0) continue;
    const auto* js = &spec.joints[0];
    for (const auto& j : spec.joints)
      if (j.name == name) js = &j;
    double best_v = q[d], best = -1e9;
    for (double v : {js->range_lo, js->range_hi, q[d]}) {
      q[d] = v;
      const auto poses = model::body_poses(spec, q);
      if (poses[body].pos[axis] > best) {
        best = poses[body].pos[axis];
        best_v = v;
      }
    }
    q[d] = best_v;
  }
  return q;
}

int body_named(const model::ModelSpec& spec, const std::string& part) {
  for (size_t i = 0; i < spec.bodies.size(); ++i)
    if (spec.bodies[i].name.find(part) != std::string::npos) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(CameraFraming, TrackKeepsRaisedArmsAndAKickInFrame) {
  const model::ModelSpec spec = model::load_model(kHumanoid);
  const int hand = body_named(spec, "right_hand");
  const int foot = body_named(spec, "right_foot");
  ASSERT_GE(hand, 0);
  ASSERT_GE(foot, 0);
  // Both arms up as far as the shoulders go; the right leg kicked forward and up.
  const auto arms_up = extreme_pose(spec, {"right_shoulder_x", "right_shoulder_y", "left_shoulder_x",
                                           "left_shoulder_y", "right_elbow", "left_elbow"},
                                    hand, 2);
  const auto kick = extreme_pose(spec, {"right_hip_x", "right_hip_y", "right_hip_z", "right_knee"}, foot, 0);
  const auto rest = model::default_dof_positions(spec);
  // The poses are extreme: the hand well above the head, the foot well in front of the hip.
  EXPECT_GT(model::body_poses(spec, arms_up)[hand].pos[2], model::body_poses(spec, rest)[hand].pos[2] + 0.5);
  EXPECT_GT(model::body_poses(spec, kick)[foot].pos[0], model::body_poses(spec, rest)[foot].pos[0] + 0.4);
  // Lying on the floor (a preview that fell): low and long, which the old fixed distance from the
  // figure's height framed too tightly in square and tall images (|NDC| 0.98 at 1:1, 1.3 at 3:4).
  const double s = std::sqrt(0.5);
  const std::vector<float> lying =
      model::forward_kinematics(spec, rest, model::Vec3{0, 0, 0.12}, model::Quat{s, 0, s, 0});
  std::vector<std::vector<float>> poses{model::forward_kinematics(spec, arms_up), model::forward_kinematics(spec, kick),
                                        model::forward_kinematics(spec, rest), lying};
  for (const auto& states : poses) {
    const Scene scene = build_scene(spec, states);
    for (float aspect : {16.0f / 9.0f, 4.0f / 3.0f, 1.0f, 0.75f}) {
      const CameraPose track = resolve_camera("track", 0, spec, scene, aspect);
      EXPECT_LE(worst_ndc(scene, track, aspect), 1.0f) << "track, aspect " << aspect;
      const CameraPose free = resolve_camera("free", 0, spec, scene, aspect);
      EXPECT_LE(worst_ndc(scene, free, aspect), 1.0f) << "free, aspect " << aspect;
      for (int v = 0; v < 5; ++v) {
        const CameraPose ring = resolve_camera("ring:5", v, spec, scene, aspect);
        EXPECT_LE(worst_ndc(scene, ring, aspect), 1.0f) << "ring view " << v << ", aspect " << aspect;
      }
    }
  }
}

// The standing figure keeps the usual size (the camera steps back only when it must).
TEST(CameraFraming, TrackDistanceIsSteadyForAStandingFigure) {
  const model::ModelSpec spec = model::load_model(kHumanoid);
  const Scene scene = build_scene(spec, model::forward_kinematics(spec, model::default_dof_positions(spec)));
  const CameraPose a = track_camera(scene, 16.0f / 9.0f);
  const CameraPose b = track_camera(scene, 4.0f / 3.0f);
  EXPECT_NEAR((a.eye - a.target).norm(), (b.eye - b.target).norm(), 1e-4);
  // A tall narrow image needs more distance than a wide one for the same pose.
  const CameraPose tall = track_camera(scene, 0.15f);
  EXPECT_GT((tall.eye - tall.target).norm(), (a.eye - a.target).norm());
}
