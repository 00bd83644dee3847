#include "engine/track/reference.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/model/spatial.h"

namespace grove::track {

namespace fs = std::filesystem;

Vec3 to_local(const Quat& root, const Vec3& root_pos, const Vec3& p) {
  return model::qrotate(model::qconj(root), model::sub(p, root_pos));
}

double quat_angle(const Quat& a, const Quat& b) {
  const Quat d = model::qmul(model::qconj(model::qnormalized(a)), model::qnormalized(b));
  return 2.0 * std::acos(std::min(1.0, std::fabs(d[0])));
}

namespace {

// Angular velocity taking q0 to q1 in dt (world frame): the axis-angle of q1 q0^-1 over dt.
Vec3 angvel_between(const Quat& q0, const Quat& q1, double dt) {
  Quat d = model::qmul(model::qnormalized(q1), model::qconj(model::qnormalized(q0)));
  if (d[0] < 0) d = {-d[0], -d[1], -d[2], -d[3]};
  const double s = std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
  if (s < 1e-12) return {0, 0, 0};
  const double ang = 2.0 * std::atan2(s, d[0]);
  return model::scale({d[1] / s, d[2] / s, d[3] / s}, ang / dt);
}

}  // namespace

Reference make_reference(const robot::MotionClip& clip, const std::string& file, const std::vector<std::string>& joints,
                         const std::vector<double>& rig_kp, const std::vector<double>& rig_kd) {
  Reference r;
  r.file = file;
  r.name = fs::path(file).filename().string();
  if (r.name.size() > 10 && r.name.substr(r.name.size() - 10) == ".clip.json") r.name.resize(r.name.size() - 10);
  r.source = clip.source;
  r.descriptions = clip.descriptions;
  r.fps = clip.fps;
  r.targets_recorded = clip.targets_recorded;
  std::vector<int> col;
  for (const auto& j : joints) {
    auto it = std::find(clip.joint_names.begin(), clip.joint_names.end(), j);
    if (it == clip.joint_names.end()) throw robot::ClipError(file + ": 'joint_names' lacks the rig's joint '" + j + "'");
    col.push_back((int)(it - clip.joint_names.begin()));
  }
  if (clip.keypoint_names.size() != 4)
    throw robot::ClipError(file + ": 'keypoint_names' must be the 4 wrists and ankles, has " +
                           std::to_string(clip.keypoint_names.size()));
  const int n = clip.frames();
  const double dt = 1.0 / clip.fps;
  r.frames.resize(n);
  for (int f = 0; f < n; ++f) {
    RefFrame& o = r.frames[f];
    o.pos = {clip.root_pos[f][0], clip.root_pos[f][1], clip.root_pos[f][2]};
    o.quat = model::qnormalized({clip.root_quat[f][0], clip.root_quat[f][1], clip.root_quat[f][2], clip.root_quat[f][3]});
    for (int c : col) o.q.push_back(clip.q[f][c]), o.qd.push_back(clip.qd[f][c]), o.q_target.push_back(clip.q_target[f][c]);
    for (int k = 0; k < 4; ++k) {
      const auto& p = clip.keypoints[f][k];
      o.key_local[k] = to_local(o.quat, o.pos, {p[0], p[1], p[2]});
    }
  }
  // Recorded gains -> the rig's: the same torque at the period's mean state.
  const size_t nj = joints.size();
  if (clip.targets_recorded && clip.pd_kp.size() == clip.joint_names.size() && rig_kp.size() == nj && rig_kd.size() == nj) {
    for (size_t i = 0; i < nj; ++i) {
      const double kp = clip.pd_kp[col[i]], kd = clip.pd_kd[col[i]];
      if (std::fabs(kp - rig_kp[i]) < 1e-9 && std::fabs(kd - rig_kd[i]) < 1e-9) continue;
      r.targets_converted = true;
      for (int f = n - 1; f >= 0; --f) {
        const int a = std::max(0, f - 1);
        const double q = 0.5 * (clip.q[a][col[i]] + clip.q[f][col[i]]), qd = 0.5 * (clip.qd[a][col[i]] + clip.qd[f][col[i]]);
        const double tau = kp * (clip.q_target[f][col[i]] - q) - kd * qd;
        r.frames[f].q_target[i] = q + (tau + rig_kd[i] * qd) / rig_kp[i];
      }
    }
  }
  // Velocities by central differences (one-sided at the ends; zero for a one-frame clip).
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    if (a == b) continue;
    const double h = (b - a) * dt;
    RefFrame& o = r.frames[f];
    o.linvel = model::scale(model::sub(r.frames[b].pos, r.frames[a].pos), 1.0 / h);
    o.angvel = angvel_between(r.frames[a].quat, r.frames[b].quat, h);
    for (int k = 0; k < 4; ++k) {
      const auto& pa = clip.keypoints[a][k];
      const auto& pb = clip.keypoints[b][k];
      const Vec3 v{(pb[0] - pa[0]) / h, (pb[1] - pa[1]) / h, (pb[2] - pa[2]) / h};
      o.keyvel_local[k] = model::qrotate(model::qconj(o.quat), v);
    }
  }
  return r;
}

std::vector<Reference> load_references(const std::string& dir, const std::vector<std::string>& joints, double rate_hz,
                                       const std::vector<double>& rig_kp, const std::vector<double>& rig_kd) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw robot::ClipError(dir + ": motion library folder not found (make it with grove track library)");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const std::string p = e.path().string();
    if (e.is_regular_file() && p.size() > 10 && p.substr(p.size() - 10) == ".clip.json") files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw robot::ClipError(dir + ": no *.clip.json files in the motion library folder");
  std::vector<Reference> out;
  for (const auto& f : files) {
    robot::MotionClip c = robot::read_clip(f, (int)joints.size());
    if (std::fabs(c.fps - rate_hz) > 1e-6)
      throw robot::ClipError(f + ": 'fps' is " + std::to_string(c.fps) + ", the policy runs at " + std::to_string(rate_hz) + " Hz");
    if (c.frames() < 2) throw robot::ClipError(f + ": a clip to track needs at least 2 frames");
    out.push_back(make_reference(c, f, joints, rig_kp, rig_kd));
  }
  return out;
}

}  // namespace grove::track
