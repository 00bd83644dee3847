#include "engine/eval/naturalness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/eval/joint_angles.h"

namespace grove::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double foot_slide(const SkillCheckModel& m, const FrameReader& r, double* contact_s) {
  double sum = 0;
  int n = 0, down = 0;
  for (int f = 0; f < r.frames(); ++f) {
    bool any = false;
    for (int s = 0; s < 2; ++s) {
      int b = m.foot[s];
      if (b < 0 || !r.touches_floor(f, b)) continue;
      any = true;
      if (f == 0 || !r.touches_floor(f - 1, b)) continue;
      V3 a = r.pos(f - 1, b), p = r.pos(f, b);
      sum += std::hypot(p[0] - a[0], p[1] - a[1]) / r.dt();
      ++n;
    }
    down += any ? 1 : 0;
  }
  *contact_s = down * r.dt();
  return n ? sum / n : kNaN;
}

void stance(const SkillCheckModel& m, const FrameReader& r, double* mean, double* max) {
  *mean = *max = kNaN;
  if (m.foot[0] < 0 || m.foot[1] < 0 || m.hip_width <= 0) return;
  double sum = 0, hi = 0;
  int n = 0;
  for (int f = 0; f < r.frames(); ++f) {
    if (!r.touches_floor(f, m.foot[0]) || !r.touches_floor(f, m.foot[1])) continue;
    V3 a = r.pos(f, m.foot[0]), b = r.pos(f, m.foot[1]);
    double w = std::hypot(a[0] - b[0], a[1] - b[1]) / m.hip_width;
    sum += w, hi = std::max(hi, w), ++n;
  }
  if (n) *mean = sum / n, *max = hi;
}

double limit_share(const SkillCheckModel& m, const TrajectoryView& t, int* counted) {
  DofTrack track = joint_angles(m, t);
  const size_t nd = track.dofs.size();
  long near = 0, total = 0;
  *counted = 0;
  for (size_t d = 0; d < nd; ++d) {
    const CheckDof& dof = *track.dofs[d];
    if (!dof.limited || dof.hi <= dof.lo) continue;
    ++*counted;
    double margin = std::min(5.0 * 3.14159265358979 / 180.0, 0.1 * (dof.hi - dof.lo));
    // A limit the defined pose rests on (a straight knee or elbow at 0) is where the joint
    // belongs when standing, not a strained one: only the other limits count.
    const bool lo_counts = dof.ref > dof.lo + margin, hi_counts = dof.ref < dof.hi - margin;
    for (int f = 0; f < t.frames; ++f) {
      double q = track.values[size_t(f) * nd + d];
      near += ((lo_counts && q <= dof.lo + margin) || (hi_counts && q >= dof.hi - margin)) ? 1 : 0;
      ++total;
    }
  }
  return total ? double(near) / total : kNaN;
}

double jerk(const FrameReader& r, int bodies) {
  if (r.frames() < 4) return kNaN;
  double sum = 0;
  long n = 0;
  const double dt3 = r.dt() * r.dt() * r.dt();
  for (int f = 0; f + 3 < r.frames(); ++f)
    for (int b = 0; b < bodies; ++b) {
      V3 p0 = r.pos(f, b), p1 = r.pos(f + 1, b), p2 = r.pos(f + 2, b), p3 = r.pos(f + 3, b);
      double j2 = 0;
      for (int k = 0; k < 3; ++k) {
        double j = (p3[size_t(k)] - 3 * p2[size_t(k)] + 3 * p1[size_t(k)] - p0[size_t(k)]) / dt3;
        j2 += j * j;
      }
      sum += std::sqrt(j2);
      ++n;
    }
  return n ? sum / n : kNaN;
}

double symmetry(const SkillCheckModel& m, const FrameReader& r) {
  if (m.pelvis < 0) return kNaN;
  const int* pairs[] = {m.hand, m.lower_arm, m.upper_arm, m.thigh, m.shin, m.foot};
  double sum = 0;
  long n = 0;
  for (int f = 0; f < r.frames(); ++f)
    for (const int* p : pairs) {
      if (p[0] < 0 || p[1] < 0) continue;
      V3 l = r.rel(f, p[0], m.pelvis), rr = r.rel(f, p[1], m.pelvis);
      sum += std::sqrt((l[0] - rr[0]) * (l[0] - rr[0]) + (l[1] + rr[1]) * (l[1] + rr[1]) + (l[2] - rr[2]) * (l[2] - rr[2]));
      ++n;
    }
  return n ? sum / n : kNaN;
}

}  // namespace

Naturalness naturalness(const SkillCheckModel& m, const TrajectoryView& t, const NaturalnessInputs& in) {
  Naturalness out;
  FrameReader r(m, t);
  out.foot_slide_mps = foot_slide(m, r, &out.foot_contact_s);
  stance(m, r, &out.stance_width_ratio, &out.stance_width_max_ratio);
  out.joint_limit_share = limit_share(m, t, &out.joint_dofs);
  out.mean_jerk = jerk(r, t.bodies);
  if (in.symmetric) {
    out.has_symmetry = true;
    out.symmetry_error_m = symmetry(m, r);
  }
  if (in.assist_torque && !in.assist_torque->empty()) {
    out.has_assist = true;
    const double scale = in.reference_nm > 0 ? in.reference_nm : m.total_mass * m.gravity * m.standing_height;
    double sum = 0, hi = 0;
    for (float v : *in.assist_torque) sum += std::abs(v), hi = std::max(hi, double(std::abs(v)));
    out.assist_mean_share = scale > 0 ? sum / in.assist_torque->size() / scale : kNaN;
    out.assist_max_share = scale > 0 ? hi / scale : kNaN;
  }
  return out;
}

bool symmetric_instruction(const std::string& instruction) {
  const auto p = reward::offline::parse_instruction(instruction);
  if (p.skills.empty()) return false;
  for (const auto& c : p.skills) {
    const std::string& s = c.skill;
    bool sym = ((s == "raise_arms" || s == "lower_arms" || s == "arms_forward") && c.side == "both") || s == "t_pose" ||
               (s == "bend" && (c.direction.empty() || c.direction == "forward" || c.direction == "backward")) ||
               s == "squat" || s == "jump" || s == "sit" || s == "lie" || s == "clap" || s == "letter" ||
               s == "jump_rope";
    if (!sym) return false;
  }
  return true;
}

std::vector<std::pair<std::string, double>> naturalness_values(const Naturalness& n) {
  std::vector<std::pair<std::string, double>> v = {{"foot_slide_mps", n.foot_slide_mps},
                                                   {"stance_width_ratio", n.stance_width_ratio},
                                                   {"stance_width_max_ratio", n.stance_width_max_ratio},
                                                   {"joint_limit_share", n.joint_limit_share},
                                                   {"mean_jerk_mps3", n.mean_jerk}};
  if (n.has_symmetry) v.emplace_back("symmetry_error_m", n.symmetry_error_m);
  if (n.has_assist) {
    v.emplace_back("assist_mean_share", n.assist_mean_share);
    v.emplace_back("assist_max_share", n.assist_max_share);
  }
  return v;
}

}  // namespace grove::eval
