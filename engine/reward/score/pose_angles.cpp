#include "engine/reward/score/pose_angles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "engine/model/body_state.h"

namespace grove::reward::score {

const char* const kSmplJointNames[kSmplJoints] = {
    "pelvis",     "left_hip",       "right_hip",      "spine1",      "left_knee",  "right_knee",
    "spine2",     "left_ankle",     "right_ankle",    "spine3",      "left_foot",  "right_foot",
    "neck",       "left_collar",    "right_collar",   "head",        "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow",    "left_wrist",     "right_wrist", "left_hand",  "right_hand"};

namespace {

using Quat = std::array<double, 4>;  // x y z w

Quat qmul(const Quat& a, const Quat& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}
Quat qconj(const Quat& q) { return {-q[0], -q[1], -q[2], q[3]}; }
Quat qnorm(Quat q) {
  double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0) || !std::isfinite(n)) return {0, 0, 0, 1};
  for (double& v : q) v /= n;
  return q;
}
Quat state_quat(const float* s) {
  const float* q = s + model::body_state::kQuat;  // stored x y z w, the order of Quat here
  return qnorm({q[0], q[1], q[2], q[3]});
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::array<double, 3> quat_to_euler_xyz(double x, double y, double z, double w) {
  Quat q = qnorm({x, y, z, w});
  x = q[0]; y = q[1]; z = q[2]; w = q[3];
  // Rotation matrix entries needed for R = Rx Ry Rz.
  double r00 = 1 - 2 * (y * y + z * z);
  double r01 = 2 * (x * y - z * w);
  double r02 = 2 * (x * z + y * w);
  double r12 = 2 * (y * z - x * w);
  double r22 = 1 - 2 * (x * x + y * y);
  double r10 = 2 * (x * y + z * w);
  double r11 = 1 - 2 * (x * x + z * z);
  double sy = std::clamp(r02, -1.0, 1.0);
  double ay = std::asin(sy);
  double ax, az;
  if (std::abs(sy) < 1.0 - 1e-9) {
    ax = std::atan2(-r12, r22);
    az = std::atan2(-r01, r00);
  } else {
    // Gimbal lock: only ax +- az is defined; put it all in ax.
    az = 0.0;
    ax = std::atan2(r10, r11);
  }
  return {ax, ay, az};
}

std::array<double, 4> euler_xyz_to_quat(double ax, double ay, double az) {
  Quat qx{std::sin(ax / 2), 0, 0, std::cos(ax / 2)};
  Quat qy{0, std::sin(ay / 2), 0, std::cos(ay / 2)};
  Quat qz{0, 0, std::sin(az / 2), std::cos(az / 2)};
  return qmul(qmul(qx, qy), qz);
}

std::vector<float> body_euler_angles(const model::ModelSpec& spec, const float* s) {
  const int nb = static_cast<int>(spec.bodies.size());
  std::vector<float> out(static_cast<size_t>(nb) * 3);
  for (int b = 0; b < nb; ++b) {
    Quat q = state_quat(s + b * model::kBodyStateWidth);
    int p = spec.bodies[b].parent;
    if (p >= 0) q = qmul(qconj(state_quat(s + p * model::kBodyStateWidth)), q);
    auto e = quat_to_euler_xyz(q[0], q[1], q[2], q[3]);
    for (int k = 0; k < 3; ++k) out[b * 3 + k] = static_cast<float>(e[k]);
  }
  return out;
}

int smpl_joint_for_body(const std::string& body_name) {
  // A body's local rotation is the rotation at its proximal joint: thigh -> hip,
  // shin -> knee, foot -> ankle, upper arm -> shoulder, hand -> wrist, head -> neck.
  std::string n = lower(body_name);
  int side = 0;  // 1 left, 2 right
  if (n.rfind("left", 0) == 0 || n.rfind("l_", 0) == 0) side = 1;
  if (n.rfind("right", 0) == 0 || n.rfind("r_", 0) == 0) side = 2;
  auto has = [&](const char* k) { return n.find(k) != std::string::npos; };
  if (side == 0) {
    if (has("pelvis") || n == "root" || has("hips")) return 0;
    if (has("torso") || has("chest") || has("abdomen") || has("spine") || has("waist")) return 3;
    if (has("neck") || has("head")) return 12;
    return -1;
  }
  const int l = side == 1 ? 0 : 1;  // offset within the left/right pairs
  if (has("thigh") || has("hip") || has("upper_leg")) return 1 + l;
  if (has("shin") || has("knee") || has("lower_leg") || has("calf")) return 4 + l;
  if (has("foot") || has("ankle")) return 7 + l;
  if (has("toe")) return 10 + l;
  if (has("clavicle") || has("collar")) return 13 + l;  // lint: not a body state
  if (has("upper_arm") || has("shoulder")) return 16 + l;
  if (has("lower_arm") || has("forearm") || has("elbow")) return 18 + l;
  if (has("hand") || has("wrist")) return 20 + l;
  return -1;
}

std::vector<float> smpl_pose_input(const model::ModelSpec& spec, const float* s) {
  std::vector<float> angles = body_euler_angles(spec, s);
  std::vector<float> out(kSmplJoints * 3 + 1, 0.0f);
  for (size_t b = 0; b < spec.bodies.size(); ++b) {
    int j = smpl_joint_for_body(spec.bodies[b].name);
    if (j < 0) continue;
    for (int k = 0; k < 3; ++k) out[j * 3 + k] = angles[b * 3 + k];
  }
  out[kSmplJoints * 3] = spec.bodies.empty() ? 0.0f : s[2];  // root height
  return out;
}

std::vector<float> pose2clip_input(const std::string& variant, const model::ModelSpec& spec, const float* s) {
  if (variant == "pose2clip") return body_euler_angles(spec, s);
  if (variant == "pose2clip-m") return smpl_pose_input(spec, s);
  throw std::invalid_argument("unknown Pose2CLIP variant '" + variant + "' (pose2clip | pose2clip-m)");
}

int pose2clip_input_dim(const std::string& variant, const model::ModelSpec& spec) {
  if (variant == "pose2clip") return static_cast<int>(spec.bodies.size()) * 3;
  if (variant == "pose2clip-m") return kSmplJoints * 3 + 1;
  throw std::invalid_argument("unknown Pose2CLIP variant '" + variant + "' (pose2clip | pose2clip-m)");
}

}  // namespace grove::reward::score
