// The body-state format: the one place that knows how a body's state is laid out in the
// arrays every stage shares (World::body_states, StepBatch::body_states, trajectories, the
// reward programs' state_embeds, states CSV files, render scenes).
//
//   body_states   (bodies x kBodyStateWidth)            one frame, ModelSpec body order
//   batch         (n x bodies x kBodyStateWidth)        StepBatch rows
//   trajectory    (frames x bodies x kBodyStateWidth)   RunResult, TrajectoryView
//
// Per body, world frame, SI units:
//   [kPos,    kPos + 3)     position x y z (m)
//   [kQuat,   kQuat + 4)    orientation quaternion x y z w (kQuatW is w)
//   [kLinVel, kLinVel + 3)  linear velocity (m/s)
//   [kAngVel, kAngVel + 3)  angular velocity (rad/s)
// scripts/lint_body_state.sh (run by tests/engine/model/body_state_test.cpp) keeps the width
// and the offsets from being spelled anywhere else in engine/, render/ and app/.
#pragma once

#include <array>
#include <cstddef>

namespace grove::model {

namespace body_state {
inline constexpr int kPos = 0;
inline constexpr int kQuat = 3;
inline constexpr int kQuatW = kQuat + 3;
inline constexpr int kLinVel = 7;
inline constexpr int kAngVel = 10;
inline constexpr int kWidth = 13;
static_assert(kAngVel + 3 == kWidth, "the fields fill the width");
}  // namespace body_state

inline constexpr int kBodyStateWidth = body_state::kWidth;

// Index of body b's field `field` in a frame; frame f of a trajectory starts at
// frame_offset(f, bodies).
constexpr size_t body_index(size_t b, int field = 0) { return b * body_state::kWidth + static_cast<size_t>(field); }
constexpr size_t frame_offset(size_t f, size_t bodies) { return f * bodies * body_state::kWidth; }
constexpr size_t state_floats(size_t bodies, size_t frames = 1) { return frames * bodies * body_state::kWidth; }

// One body's row (kWidth values, float or double): the quaternion in model::Quat order
// (w, x, y, z: the order of model/kinematics and ODE) and the velocities, read and written by
// field name, so no caller spells the xyzw storage order or an offset.
template <class T>
std::array<double, 4> row_quat_wxyz(const T* row) {
  const T* q = row + body_state::kQuat;
  return {double(row[body_state::kQuatW]), double(q[0]), double(q[1]), double(q[2])};
}
template <class T>
void set_row_quat_wxyz(T* row, const std::array<double, 4>& wxyz) {
  T* q = row + body_state::kQuat;
  q[0] = T(wxyz[1]), q[1] = T(wxyz[2]), q[2] = T(wxyz[3]);
  row[body_state::kQuatW] = T(wxyz[0]);
}
template <class T>
std::array<double, 3> row_vec3(const T* row, int field) {
  return {double(row[field]), double(row[field + 1]), double(row[field + 2])};
}

// A read-only view over one frame (bodies x kBodyStateWidth floats).
class BodyStateView {
 public:
  BodyStateView(const float* data, int bodies) : data_(data), bodies_(bodies) {}
  int bodies() const { return bodies_; }
  const float* body(int b) const { return data_ + body_index(static_cast<size_t>(b)); }
  float pos(int b, int axis) const { return body(b)[body_state::kPos + axis]; }
  float quat(int b, int k) const { return body(b)[body_state::kQuat + k]; }  // k: 0..3 = x y z w
  float lin_vel(int b, int axis) const { return body(b)[body_state::kLinVel + axis]; }
  float ang_vel(int b, int axis) const { return body(b)[body_state::kAngVel + axis]; }
  std::array<double, 4> quat_wxyz(int b) const { return row_quat_wxyz(body(b)); }

 private:
  const float* data_;
  int bodies_;
};

}  // namespace grove::model
