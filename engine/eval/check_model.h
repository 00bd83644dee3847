// What the skill checks and naturalness figures know of a model, and how they read a
// result trajectory ([frames x bodies x kBodyStateWidth] body states, engine/model/body_state.h).
//
// Everything is built once from a ModelSpec (make_check_model): the canonical parts
// (pelvis, head, hands, feet, ... resolved like the offline author's names), the defined
// (standing) pose, ground probes per body (points of its collision geoms with a radius, so
// "does this body touch the floor" can be answered from body states alone, without the
// simulator's contact list), and the joint frames for joint angles.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::eval {

using V3 = std::array<double, 3>;

// A sphere in a body's frame: the body touches the floor when a probe's lowest point is
// within contact_tolerance of it. Capsules give their two end spheres and the middle,
// boxes their 8 corners (radius 0), cylinders their end discs' rims approximately.
struct GroundProbe {
  V3 local{0, 0, 0};
  double radius = 0.0;
};

// One 1-dof joint of a body (hinge; ball joints become 3 hinges about x, y, z).
struct CheckDof {
  std::string name;
  V3 axis{0, 0, 1};
  double ref = 0.0;
  bool limited = false;
  double lo = 0.0, hi = 0.0;
};

struct BodyJoints {
  int parent = -1;
  model::Quat rest_rel = model::kIdentityQuat;  // the body's frame in its parent's at rest (w, x, y, z)
  std::vector<CheckDof> dofs;                    // applied in order after rest_rel
  bool has_slide = false;                        // slide joints are not read back (not counted)
};

struct SkillCheckModel {
  reward::RewardModelInfo info;
  double head_top_offset = 0.0;   // crown above the head body's origin (m), in the defined pose
  double floor_z = 0.0;           // height of the floor plane (0 when the model has none)
  double standing_head_z = 0.0;   // head body origin above the floor in the defined pose
  double standing_pelvis_z = 0.0;
  double standing_height = 0.0;   // top minus bottom of the geoms in the defined pose
  double total_mass = 0.0;        // kg
  double gravity = 9.81;          // |gravity z| of the model (m/s^2)
  double hip_width = 0.0;         // horizontal distance of the thigh origins at rest (m)
  double contact_tolerance = 0.02;  // a probe this close to the floor touches it (m)
  std::vector<std::vector<GroundProbe>> probes;  // per body
  std::vector<BodyJoints> joints;                // per body
  // Canonical parts (-1 when the model lacks one).
  int pelvis = -1, torso = -1, head = -1;
  int hand[2] = {-1, -1}, upper_arm[2] = {-1, -1}, lower_arm[2] = {-1, -1};  // [0] left, [1] right
  int thigh[2] = {-1, -1}, shin[2] = {-1, -1}, foot[2] = {-1, -1};
};

SkillCheckModel make_check_model(const model::ModelSpec& spec);

// 0 for "left", 1 for "right" (anything else: right).
inline int side_index(const std::string& side) { return side == "left" ? 0 : 1; }

struct TrajectoryView {
  const float* states = nullptr;  // [frames, bodies, kBodyStateWidth]
  int frames = 0;
  int bodies = 0;
  double dt = 1.0 / 30.0;
};

// Reads poses out of a trajectory.
class FrameReader {
 public:
  FrameReader(const SkillCheckModel& m, const TrajectoryView& t) : m_(m), t_(t) {}
  const SkillCheckModel& model() const { return m_; }
  const TrajectoryView& view() const { return t_; }
  int frames() const { return t_.frames; }
  double dt() const { return t_.dt; }

  V3 pos(int f, int b) const;
  model::Quat quat(int f, int b) const;  // w, x, y, z
  // A point given in a body's frame, in world coordinates.
  V3 point(int f, int b, const V3& local) const;
  // Height above the floor of the body's lowest probe point (+inf without probes).
  double lowest(int f, int b) const;
  bool touches_floor(int f, int b) const { return lowest(f, b) <= m_.contact_tolerance; }
  // Crown of the head: head_top_offset along the head's local z.
  V3 crown(int f) const;
  // The mouth: in front of the head sphere, in the head's frame.
  V3 mouth(int f) const;
  // Heading (yaw, radians) of the pelvis: the direction its local +x points in the floor plane.
  double heading(int f) const;
  // World vector expressed in the heading frame of frame f (x forward, y left, z up).
  V3 to_heading(int f, const V3& world) const;
  // Position of body b relative to body ref, in the heading frame of frame f.
  V3 rel(int f, int b, int ref) const;
  // Finite-difference velocity of a body origin (world, m/s) at frame f.
  V3 velocity(int f, int b) const;

 private:
  const SkillCheckModel& m_;
  const TrajectoryView& t_;
};

}  // namespace grove::eval
