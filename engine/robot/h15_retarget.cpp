#include "engine/robot/h15_retarget.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"
#include "engine/sim/world.h"

namespace grove::robot {

using model::Mat3;
using model::Quat;
using model::Vec3;

H15Trajectory read_states_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RobotError(path + ": states file not found");
  H15Trajectory t;
  t.file = path;
  std::string line;
  int ln = 0;
  std::vector<std::string> cols;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    if (cols.empty()) {
      cols = f;
      if (cols.size() < 2 || cols[0] != "step" || cols[1] != "time" || (cols.size() - 2) % model::kBodyStateWidth != 0)
        throw RobotError(path + ":" + std::to_string(ln) + ": header must be step,time,<body>_px..<body>_wz (the body-state columns of each body)");
      for (size_t k = 2; k < cols.size(); k += model::kBodyStateWidth) t.bodies.push_back(cols[k].substr(0, cols[k].size() - 3));
      continue;
    }
    if (f.size() != cols.size())
      throw RobotError(path + ":" + std::to_string(ln) + ": " + std::to_string(f.size()) + " values, the header has " +
                       std::to_string(cols.size()));
    std::vector<double> v(f.size());
    for (size_t k = 0; k < f.size(); ++k) {
      char* end = nullptr;
      v[k] = std::strtod(f[k].c_str(), &end);
      if (end == f[k].c_str() || !std::isfinite(v[k]))
        throw RobotError(path + ":" + std::to_string(ln) + ": column '" + cols[k] + "' is not a finite number");
    }
    t.time.push_back(v[1]);
    std::vector<Vec3> p;
    std::vector<Quat> q;
    for (size_t b = 0; b < t.bodies.size(); ++b) {
      const double* x = v.data() + 2 + model::body_index(b);
      using namespace model::body_state;
      p.push_back({x[kPos], x[kPos + 1], x[kPos + 2]});
      q.push_back(model::qnormalized({x[kQuatW], x[kQuat], x[kQuat + 1], x[kQuat + 2]}));
    }
    t.pos.push_back(p);
    t.quat.push_back(q);
  }
  if (t.time.size() < 2) throw RobotError(path + ": fewer than 2 frames");
  return t;
}

namespace {

Mat3 rel(const Quat& parent, const Quat& child) { return model::qtomat(model::qmul(model::qconj(parent), child)); }
// R = Ry(a) Rx(b) Rz(c): pitch, roll, yaw.
void yxz(const Mat3& m, double* a, double* b, double* c) {
  *b = std::asin(std::max(-1.0, std::min(1.0, -m[5])));
  *a = std::atan2(m[2], m[8]);  // lint: not a body state (rotation matrix)
  *c = std::atan2(m[3], m[4]);
}
// R = Rz(a) Rx(b) Ry(c): yaw, roll, pitch.
void zxy(const Mat3& m, double* a, double* b, double* c) {
  *b = std::asin(std::max(-1.0, std::min(1.0, m[7])));  // lint: not a body state
  *a = std::atan2(-m[1], m[4]);
  *c = std::atan2(-m[6], m[8]);  // lint: not a body state
}

Quat nlerp(Quat a, Quat b, double s) {
  if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0) b = {-b[0], -b[1], -b[2], -b[3]};
  return model::qnormalized({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), a[3] + s * (b[3] - a[3])});
}

struct Limb {
  std::string side;
  bool arm;
  std::vector<int> joints;  // indices into r.joints: pitch, roll, yaw, knee/elbow
  int base_body, end_body, frame_body;  // G1: shoulder/hip link, wrist/ankle link, torso/pelvis
  int h_base, h_mid, h_end, h_frame;    // humanoid15 bodies
  double scale = 1;
};

// A kinematic G1: joint values in, body states out (root fixed at the origin, upright).
struct Kin {
  sim::World world;
  const ResolvedRobot& r;
  std::vector<double> dofs;
  Kin(std::shared_ptr<const model::ModelSpec> s, const ResolvedRobot& rr) : world(std::move(s)), r(rr) {
    dofs = world.dof_positions();
  }
  std::vector<float> states(const std::vector<double>& q) {
    for (size_t i = 0; i < r.dof.size(); ++i) dofs[r.dof[i]] = q[i];
    world.set_dof_positions(dofs);
    world.set_root_pose({0, 0, 1}, model::kIdentityQuat);
    return world.body_states();
  }
};

Vec3 pos_of(const std::vector<float>& st, int b) {
  const float* p = st.data() + model::body_index((size_t)b) + model::body_state::kPos;
  return {p[0], p[1], p[2]};
}
Quat quat_of(const std::vector<float>& st, int b) {
  const float* p = st.data() + model::body_index((size_t)b) + model::body_state::kQuat;
  return model::qnormalized({p[3], p[0], p[1], p[2]});
}
// The end keypoint relative to the limb base, in the frame body's frame.
Vec3 local_end(const std::vector<float>& st, const Limb& l) {
  return model::qrotate(model::qconj(quat_of(st, l.frame_body)), model::sub(pos_of(st, l.end_body), pos_of(st, l.base_body)));
}

}  // namespace

std::vector<std::vector<double>> retarget_h15(const H15Trajectory& t, const ResolvedRobot& r, const model::ModelSpec& spec,
                                              double rate_hz, RetargetReport* rep, bool ik) {
  auto hb = [&](const std::string& n) {
    auto it = std::find(t.bodies.begin(), t.bodies.end(), n);
    if (it == t.bodies.end()) throw RobotError(t.file + ": no humanoid15 body '" + n + "' in the header");
    return (int)(it - t.bodies.begin());
  };
  auto gb = [&](const std::string& n) {
    const int b = spec.body_index(n);
    if (b < 0) throw RobotError("retarget: the G1 model has no link '" + n + "'");
    return b;
  };
  auto gj = [&](const std::string& n) {
    auto it = std::find(r.joints.begin(), r.joints.end(), n);
    if (it == r.joints.end()) throw RobotError("retarget: robot.joints lacks '" + n + "'");
    return (int)(it - r.joints.begin());
  };
  std::vector<Limb> limbs;
  for (const std::string s : {"left", "right"}) {
    limbs.push_back({s, true,
                     {gj(s + "_shoulder_pitch_joint"), gj(s + "_shoulder_roll_joint"), gj(s + "_shoulder_yaw_joint"), gj(s + "_elbow_joint")},
                     gb(s + "_shoulder_pitch_link"), gb(s + "_wrist_yaw_link"), gb("torso_link"),
                     hb(s + "_upper_arm"), hb(s + "_lower_arm"), hb(s + "_hand"), hb("torso")});
    limbs.push_back({s, false,
                     {gj(s + "_hip_pitch_joint"), gj(s + "_hip_roll_joint"), gj(s + "_hip_yaw_joint"), gj(s + "_knee_joint")},
                     gb(s + "_hip_pitch_link"), gb(s + "_ankle_roll_link"), 0,
                     hb(s + "_thigh"), hb(s + "_shin"), hb(s + "_foot"), hb("pelvis")});
  }
  Kin kin(std::make_shared<model::ModelSpec>(spec), r);
  std::vector<double> lo(r.joints.size(), -1e9), hi(r.joints.size(), 1e9);
  for (size_t i = 0; i < r.joints.size(); ++i) {
    const auto& js = spec.joints[spec.joint_index(r.joints[i])];
    if (js.limited) lo[i] = js.range_lo, hi[i] = js.range_hi;
  }
  // Limb-length ratios at the G1's zero pose and the humanoid15's first frame.
  {
    std::vector<float> st = kin.states(std::vector<double>(r.joints.size(), 0.0));
    for (Limb& l : limbs) {
      const double g = model::norm(model::sub(pos_of(st, l.end_body), pos_of(st, l.base_body)));
      const auto& p = t.pos[0];
      const double h = model::norm(model::sub(p[l.h_mid], p[l.h_base])) + model::norm(model::sub(p[l.h_end], p[l.h_mid]));
      l.scale = h > 1e-6 ? g / h : 1.0;
    }
  }
  const int pel = hb("pelvis"), tor = hb("torso");
  const double t0 = t.time.front(), t1 = t.time.back();
  const int n = std::max(2, (int)std::floor((t1 - t0) * rate_hz) + 1);
  std::vector<std::vector<double>> out;
  RetargetReport R;
  double sum_map = 0, sum_ik = 0;
  int cnt = 0;
  std::vector<double> prev;
  size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double tk = t0 + k / rate_hz;
    while (seg + 2 < t.time.size() && t.time[seg + 1] < tk) ++seg;
    const double span = t.time[seg + 1] - t.time[seg];
    const double s = span > 0 ? std::max(0.0, std::min(1.0, (tk - t.time[seg]) / span)) : 0.0;
    std::vector<Vec3> P(t.bodies.size());
    std::vector<Quat> Q(t.bodies.size());
    for (size_t b = 0; b < t.bodies.size(); ++b) {
      const Vec3& a = t.pos[seg][b];
      const Vec3& c = t.pos[seg + 1][b];
      P[b] = {a[0] + s * (c[0] - a[0]), a[1] + s * (c[1] - a[1]), a[2] + s * (c[2] - a[2])};
      Q[b] = nlerp(t.quat[seg][b], t.quat[seg + 1][b], s);
    }
    // 1. Joint-angle mapping.
    std::vector<double> q = r.q_bar;
    double wy, wr, wp;
    zxy(rel(Q[pel], Q[tor]), &wy, &wr, &wp);
    q[gj("waist_yaw_joint")] = wy, q[gj("waist_roll_joint")] = wr, q[gj("waist_pitch_joint")] = wp;
    for (const Limb& l : limbs) {
      double a, b, c;
      yxz(rel(Q[l.h_frame == pel ? pel : tor], Q[l.h_base]), &a, &b, &c);
      double bend, d1, d2;
      yxz(rel(Q[l.h_base], Q[l.h_mid]), &bend, &d1, &d2);
      q[l.joints[0]] = a, q[l.joints[1]] = b, q[l.joints[2]] = c;
      q[l.joints[3]] = l.arm ? std::fabs(bend) : std::fabs(bend);
    }
    for (size_t i = 0; i < q.size(); ++i) q[i] = std::max(lo[i], std::min(hi[i], q[i]));
    if (ik && !prev.empty() && k > 0) {
      // Warm start of the IK: the previous frame's limb solution.
      for (const Limb& l : limbs)
        for (int j : l.joints) q[j] = prev[j];
    }
    // Targets of the end points.
    std::vector<Vec3> target;
    for (const Limb& l : limbs) {
      const Quat fq = Q[l.h_frame];
      target.push_back(model::scale(model::qrotate(model::qconj(fq), model::sub(P[l.h_end], P[l.h_base])), l.scale));
    }
    {
      std::vector<double> qm = r.q_bar;
      // The error of the pure mapping (without warm start) for the report.
      std::vector<double> q0 = q;
      if (k > 0) {
        for (const Limb& l : limbs) {
          double a, b, c, bend, d1, d2;
          yxz(rel(Q[l.h_frame], Q[l.h_base]), &a, &b, &c);
          yxz(rel(Q[l.h_base], Q[l.h_mid]), &bend, &d1, &d2);
          q0[l.joints[0]] = a, q0[l.joints[1]] = b, q0[l.joints[2]] = c, q0[l.joints[3]] = std::fabs(bend);
        }
      }
      std::vector<float> st = kin.states(q0);
      for (size_t li = 0; li < limbs.size(); ++li) sum_map += model::norm(model::sub(local_end(st, limbs[li]), target[li]));
      (void)qm;
    }
    // 2. Keypoint IK per limb: damped least squares, finite-difference Jacobian.
    for (size_t li = 0; li < limbs.size() && ik; ++li) {
      const Limb& l = limbs[li];
      for (int it = 0; it < 12; ++it) {
        std::vector<float> st = kin.states(q);
        const Vec3 e = model::sub(target[li], local_end(st, l));
        if (model::norm(e) < 2e-3) break;
        double J[3][4];
        for (int c = 0; c < 4; ++c) {
          std::vector<double> qq = q;
          qq[l.joints[c]] += 1e-3;
          const Vec3 d = model::sub(local_end(kin.states(qq), l), local_end(st, l));
          for (int rr = 0; rr < 3; ++rr) J[rr][c] = d[rr] / 1e-3;
        }
        // dq = J^T (J J^T + lambda^2 I)^-1 e
        double A[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            A[i][j] = (i == j) ? 0.0025 : 0.0;
            for (int c = 0; c < 4; ++c) A[i][j] += J[i][c] * J[j][c];
          }
        const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
        if (std::fabs(det) < 1e-15) break;
        double inv[3][3];
        inv[0][0] = (A[1][1] * A[2][2] - A[1][2] * A[2][1]) / det;
        inv[0][1] = (A[0][2] * A[2][1] - A[0][1] * A[2][2]) / det;
        inv[0][2] = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) / det;
        inv[1][0] = (A[1][2] * A[2][0] - A[1][0] * A[2][2]) / det;
        inv[1][1] = (A[0][0] * A[2][2] - A[0][2] * A[2][0]) / det;
        inv[1][2] = (A[0][2] * A[1][0] - A[0][0] * A[1][2]) / det;
        inv[2][0] = (A[1][0] * A[2][1] - A[1][1] * A[2][0]) / det;
        inv[2][1] = (A[0][1] * A[2][0] - A[0][0] * A[2][1]) / det;
        inv[2][2] = (A[0][0] * A[1][1] - A[0][1] * A[1][0]) / det;
        double y[3];
        for (int i = 0; i < 3; ++i) y[i] = inv[i][0] * e[0] + inv[i][1] * e[1] + inv[i][2] * e[2];
        for (int c = 0; c < 4; ++c) {
          double dq = J[0][c] * y[0] + J[1][c] * y[1] + J[2][c] * y[2];
          dq = std::max(-0.3, std::min(0.3, dq));
          const int j = l.joints[c];
          q[j] = std::max(lo[j], std::min(hi[j], q[j] + dq));
        }
      }
    }
    // 3. Ankles: the humanoid15 foot orientation relative to the pelvis, through the G1 shin.
    std::vector<float> st = kin.states(q);
    for (const Limb& l : limbs) {
      if (l.arm) continue;
      const Quat foot_pel = model::qmul(model::qconj(Q[pel]), Q[l.h_end]);
      const Quat shin = model::qmul(model::qconj(quat_of(st, 0)), quat_of(st, gb(l.side + "_knee_link")));
      double a, b, c;
      yxz(model::qtomat(model::qmul(model::qconj(shin), foot_pel)), &a, &b, &c);
      const int jp = gj(l.side + "_ankle_pitch_joint"), jr = gj(l.side + "_ankle_roll_joint");
      q[jp] = std::max(lo[jp], std::min(hi[jp], a));
      q[jr] = std::max(lo[jr], std::min(hi[jr], b));
    }
    // The IK's error, before the lower-body rule overrides the legs.
    st = kin.states(q);
    for (size_t li = 0; li < limbs.size(); ++li) {
      const double e = model::norm(model::sub(local_end(st, limbs[li]), target[li]));
      sum_ik += e;
      R.max_ik_keypoint_m = std::max(R.max_ik_keypoint_m, e);
    }
    // 4. Lower body: the humanoid15 balances with its own feet and pelvis, which the G1 standing
    // under PD cannot copy (with the full leg mapping every clip fell, even "lower the arms").
    // Keep its knee flexion only, shared by hip and ankle pitch so the feet stay flat under the
    // hips (the proportions of the default pose); hip roll/yaw and ankle roll at rest.
    for (const Limb& l : limbs) {
      if (l.arm) continue;
      const double knee = std::max(0.3, q[l.joints[3]]);
      q[l.joints[3]] = knee;
      q[l.joints[0]] = -0.4 * knee;
      q[l.joints[1]] = 0.0, q[l.joints[2]] = 0.0;
      q[gj(l.side + "_ankle_pitch_joint")] = -0.6 * knee;
      q[gj(l.side + "_ankle_roll_joint")] = 0.0;
    }
    for (size_t i = 0; i < q.size(); ++i) R.clamped += (q[i] <= lo[i] + 1e-9 || q[i] >= hi[i] - 1e-9) && lo[i] > -1e8;
    cnt += (int)limbs.size();
    prev = q;
    out.push_back(q);
  }
  R.frames = n;
  R.mapped_keypoint_m = sum_map / std::max(1, cnt);
  R.ik_keypoint_m = sum_ik / std::max(1, cnt);
  if (rep) *rep = R;
  return out;
}

}  // namespace grove::robot
