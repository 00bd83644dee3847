// Naturalness figures of a result trajectory: numbers that make a split stance, a
// sliding foot, a flailing arm or a hidden crutch visible. None is a verdict by itself
// (eval/assist_check.h turns the assist share into a check).
//
//   foot_slide_mps       mean horizontal speed of a foot origin over consecutive frames in
//                        which that foot touches the floor (m/s); NaN when no foot ever does
//   stance_width_ratio   mean horizontal distance of the two foot origins over the hip width
//                        (thigh origins at rest), over frames with both feet on the floor;
//                        stance_width_max_ratio its maximum; NaN without such frames
//   joint_limit_share    share of (frame, limited dof) pairs within margin of a limit
//                        (margin = min(5 deg, 10% of the range)); a limit the defined pose
//                        rests on (straight knees and elbows) does not count; dof positions
//                        are recovered from body states (eval/joint_angles.h)
//   mean_jerk            mean norm of the third finite difference of body origins (m/s^3)
//   symmetry_error_m     symmetric instructions only: mean distance between each left part
//                        (hands, arms, thighs, shins, feet, relative to the pelvis in its
//                        heading frame) and the mirrored right one (m)
//   assist_mean_share / assist_max_share   when an assist torque series is given: torque
//                        (N m) / (body weight m g x standing height), mean and max
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/eval/check_model.h"
#include "engine/eval/skill_checks.h"

namespace grove::eval {

struct NaturalnessInputs {
  // Upright-assist torque magnitude per frame (N m, RunResult::assist_torque); null or
  // empty = no assist data.
  const std::vector<float>* assist_torque = nullptr;
  // The torque it is measured against; 0 = body weight x standing height of the model.
  double reference_nm = 0.0;
  bool symmetric = false;  // the instruction asks for a left/right symmetric motion
};

struct Naturalness {
  double foot_slide_mps = 0.0;
  double foot_contact_s = 0.0;  // time with at least one foot down
  double stance_width_ratio = 0.0;
  double stance_width_max_ratio = 0.0;
  double joint_limit_share = 0.0;
  int joint_dofs = 0;           // limited dofs counted
  double mean_jerk = 0.0;
  bool has_symmetry = false;
  double symmetry_error_m = 0.0;
  bool has_assist = false;
  double assist_mean_share = 0.0;
  double assist_max_share = 0.0;
  std::string dof_source = "recovered from body states";
};

Naturalness naturalness(const SkillCheckModel& m, const TrajectoryView& t, const NaturalnessInputs& in = {});

// Whether every skill of the instruction's offline parse is left/right symmetric (both
// arms up, T-pose, squat, bow, jump in place, ...); false when nothing is recognised.
bool symmetric_instruction(const std::string& instruction);

// (name, value) pairs in a fixed order for reports; unavailable figures are NaN and
// symmetry / assist are left out when they do not apply.
std::vector<std::pair<std::string, double>> naturalness_values(const Naturalness& n);

}  // namespace grove::eval
