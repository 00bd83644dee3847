// Small frame helpers shared by the leg controllers (plan/gait_controller.h,
// plan/stance_controller.h, plan/jump_controller.h): a body's rotation from its state row, its
// lean, tilt and heading, floor-plane vectors in the heading frame, a sole's centre, the centre
// of mass of a body-state array, and the smooth ramp of their poses.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "engine/model/body_state.h"

namespace grove::plan::frames {

// Rotation matrix rows of a body's orientation (world from body).
using Mat3 = std::array<std::array<double, 3>, 3>;
inline Mat3 rotation(const float* row) {
  const auto q = model::row_quat_wxyz(row);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
// Forward lean (the body's x axis below the horizon, + = nose down: a positive rotation about y),
// sideways tilt (the y axis above it, + = a positive rotation about x) and heading.
inline double pitch_of(const Mat3& r) { return -std::asin(std::clamp(r[2][0], -1.0, 1.0)); }
inline double roll_of(const Mat3& r) { return std::asin(std::clamp(r[2][1], -1.0, 1.0)); }
inline double yaw_of(const Mat3& r) { return std::atan2(r[1][0], r[0][0]); }
inline double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// A floor-plane vector (x, y) in the heading frame of a yaw with cosine ch and sine sh:
// forward and to the left.
struct Planar {
  double fwd, lat;
};
inline Planar to_heading(double ch, double sh, double x, double y) { return {ch * x + sh * y, -sh * x + ch * y}; }

// The centre of a sole in the floor plane (x, y): the foot's origin (the ankle) plus `ahead`
// metres along the foot.
inline std::array<double, 2> sole_centre(const float* foot_row, double ahead) {
  const Mat3 r = rotation(foot_row);
  return {foot_row[model::body_state::kPos] + r[0][0] * ahead, foot_row[model::body_state::kPos + 1] + r[1][0] * ahead};
}

// 0 -> 1 over x in [0, 1] with zero slope at both ends.
inline double smooth_ramp(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The centre of mass and its velocity (body origins, mass-weighted) of a body-state array.
struct Com {
  double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0};
};
inline Com centre_of_mass(const float* states, const std::vector<double>& mass) {
  Com c;
  double m = 0;
  for (size_t b = 0; b < mass.size(); ++b) {
    const float* r = states + model::body_index(b);
    m += mass[b];
    for (int i = 0; i < 3; ++i) {
      c.pos[i] += mass[b] * r[model::body_state::kPos + i];
      c.vel[i] += mass[b] * r[model::body_state::kLinVel + i];
    }
  }
  if (m > 0)
    for (int i = 0; i < 3; ++i) c.pos[i] /= m, c.vel[i] /= m;
  return c;
}

}  // namespace grove::plan::frames
