// Reference motions for the tracking policy: motion clips (engine/robot/motion_clip.h) turned
// into per-frame targets m_ref = [x, r, q, qd, p] of seed 002 eq. 9, with the wrist/ankle
// keypoints p in the root's local frame and the velocities the Table 8 reward needs.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/robot/motion_clip.h"

namespace grove::track {

using Vec3 = model::Vec3;
using Quat = model::Quat;

struct RefFrame {
  Vec3 pos{0, 0, 0};
  Quat quat = model::kIdentityQuat;  // w x y z, world from root
  Vec3 linvel{0, 0, 0}, angvel{0, 0, 0};  // root, world frame (finite differences)
  std::vector<double> q, qd;          // in the rig's joint order
  // The PD target under which the robot reached this frame (held over the period before it),
  // re-expressed for the rig's gains (see make_reference); q itself for version 1 clips.
  std::vector<double> q_target;
  std::array<Vec3, 4> key_local{};    // wrists and ankles in the root frame
  std::array<Vec3, 4> keyvel_local{}; // their world velocities expressed in the root frame
};

struct Reference {
  std::string name;   // file stem
  std::string file;
  std::string source;
  std::vector<std::string> descriptions;
  double fps = 50.0;
  bool targets_recorded = false;      // false: a version 1 clip, q_target = q
  bool targets_converted = false;     // the clip's gains differ from the rig's (see make_reference)
  std::vector<RefFrame> frames;
};

// Reorders the clip's joints into `joints` (by name; every joint must be in the clip) and
// derives velocities. Throws robot::ClipError naming the file and the missing joint.
// rig_kp / rig_kd (per `joints`, or empty): the gains of the rig that will track the clip. Where
// a joint's recorded gains differ (the walker runs Unitree's ankle pitch 40 / 2, the tracking rig
// 800 / 10), its target is re-expressed as the one giving the same PD torque at the recorded
// state (the mean of the period's two frames): t' = q + (kp (t - q) - kd qd + kd' qd) / kp'.
Reference make_reference(const robot::MotionClip& clip, const std::string& file, const std::vector<std::string>& joints,
                         const std::vector<double>& rig_kp = {}, const std::vector<double>& rig_kd = {});

// Every *.clip.json under `dir` (recursively, sorted by path). Throws robot::ClipError for a bad
// clip or an empty folder. rate_hz: the policy rate every clip must have.
std::vector<Reference> load_references(const std::string& dir, const std::vector<std::string>& joints, double rate_hz,
                                       const std::vector<double>& rig_kp = {}, const std::vector<double>& rig_kd = {});

// Root-frame helpers shared by the env and the evaluation.
Vec3 to_local(const Quat& root, const Vec3& root_pos, const Vec3& p);
double quat_angle(const Quat& a, const Quat& b);  // rotation angle between two orientations, rad

}  // namespace grove::track
