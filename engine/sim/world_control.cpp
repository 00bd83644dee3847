// Joint coordinates, PD servos / torques, passive springs, external torques, and the
// kinematic placement used by reset / set_dof_positions / set_root_pose.
#include <algorithm>
#include <cmath>

#include "engine/sim/world_impl.h"

namespace grove::sim {

using detail::Q;
using detail::V3;
using detail::Xform;

namespace {

Xform read_body(dBodyID body, const V3& com) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);
  Xform X;
  X.q = Q(q[0], q[1], q[2], q[3]);
  X.p = V3(p) - detail::rotate(X.q, com);
  return X;
}

// Rotation matrix (row-major) of a quaternion.
void to_matrix(const Q& q, double m[9]) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  m[0] = 1 - 2 * (y * y + z * z); m[1] = 2 * (x * y - w * z); m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z); m[4] = 1 - 2 * (x * x + z * z); m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y); m[7] = 2 * (y * z + w * x); m[8] = 1 - 2 * (x * x + y * y);
}

// Decompose the relative rotation R into angles about the group's axes (body frame),
// R = R(a1, t1) R(a2, t2) [R(a3, t3)].
void decompose(const JointGroup& g, const Q& rel, double* t) {
  const int n = (int)g.axes.size();
  if (n == 3 && g.orthonormal) {
    // In the basis B = [a1 a2 +-a3] the rotation is intrinsic x-y-z Euler.
    V3 b0 = g.axes[0], b1 = g.axes[1], b2 = g.flip_last ? -g.axes[2] : g.axes[2];
    double R[9];
    to_matrix(rel, R);
    auto Rv = [&](const V3& v) {
      return V3{R[0] * v.x + R[1] * v.y + R[2] * v.z, R[3] * v.x + R[4] * v.y + R[5] * v.z,
                R[6] * v.x + R[7] * v.y + R[8] * v.z};
    };
    const V3 c0 = Rv(b0), c1 = Rv(b1), c2 = Rv(b2);
    // M = B^T R B
    double M00 = detail::dot(b0, c0), M01 = detail::dot(b0, c1), M02 = detail::dot(b0, c2);
    double M12 = detail::dot(b1, c2), M22 = detail::dot(b2, c2);
    M02 = std::max(-1.0, std::min(1.0, M02));
    t[1] = std::asin(M02);
    t[0] = std::atan2(-M12, M22);
    t[2] = std::atan2(-M01, M00);
    if (g.flip_last) t[2] = -t[2];
    return;
  }
  // General axes: Gauss-Newton on the rotation error, from zero (history-free, so
  // snapshots need no solver state).
  for (int k = 0; k < n; ++k) t[k] = 0.0;
  for (int it = 0; it < 12; ++it) {
    Q cur;
    V3 e[3];
    for (int k = 0; k < n; ++k) {
      e[k] = detail::rotate(cur, g.axes[k]);
      cur = cur * detail::axis_angle(g.axes[k], t[k]);
    }
    // error rotation: rel * cur^-1, as a rotation vector (small-angle)
    Q err = rel * detail::conj(cur);
    if (err.w < 0) err = Q(-err.w, -err.x, -err.y, -err.z);
    V3 r{2 * err.x, 2 * err.y, 2 * err.z};
    // Solve (E^T E) dt = E^T r
    double A[3][3] = {}, bb[3] = {};
    for (int i = 0; i < n; ++i) {
      bb[i] = detail::dot(e[i], r);
      for (int j = 0; j < n; ++j) A[i][j] = detail::dot(e[i], e[j]);
    }
    double dt[3] = {0, 0, 0};
    if (n == 1) {
      dt[0] = bb[0] / std::max(A[0][0], 1e-12);
    } else if (n == 2) {
      double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
      if (std::fabs(det) < 1e-12) break;
      dt[0] = (bb[0] * A[1][1] - A[0][1] * bb[1]) / det;
      dt[1] = (A[0][0] * bb[1] - A[1][0] * bb[0]) / det;
    } else {
      V3 c0{A[0][0], A[1][0], A[2][0]}, c1{A[0][1], A[1][1], A[2][1]}, c2{A[0][2], A[1][2], A[2][2]};
      double det = detail::dot(c0, detail::cross(c1, c2));
      if (std::fabs(det) < 1e-12) break;
      V3 rb{bb[0], bb[1], bb[2]};
      dt[0] = detail::dot(rb, detail::cross(c1, c2)) / det;
      dt[1] = detail::dot(c0, detail::cross(rb, c2)) / det;
      dt[2] = detail::dot(c0, detail::cross(c1, rb)) / det;
    }
    for (int k = 0; k < n; ++k) t[k] += dt[k];
    if (std::fabs(dt[0]) + std::fabs(dt[1]) + std::fabs(dt[2]) < 1e-13) break;  // lint: not a body state
  }
}

// World-frame axes of an Euler group at angles t (P = parent rest frame in the world).
void euler_axes(const JointGroup& g, const Q& P, const double* t, V3* e) {
  Q cur = P;
  for (size_t k = 0; k < g.axes.size(); ++k) {
    e[k] = detail::rotate(cur, g.axes[k]);
    cur = cur * detail::axis_angle(g.axes[k], t[k]);
  }
}

// Dual basis of the axes (q_dot_i = d_i . w_rel); falls back to the axes near singularity.
void dual_axes(int n, const V3* e, V3* d) {
  if (n == 1) {
    d[0] = e[0];
    return;
  }
  if (n == 2) {
    double a = detail::dot(e[0], e[0]), b = detail::dot(e[0], e[1]), c = detail::dot(e[1], e[1]);
    double det = a * c - b * b;
    if (det < 1e-9) {
      d[0] = e[0];
      d[1] = e[1];
      return;
    }
    d[0] = (e[0] * c - e[1] * b) * (1.0 / det);
    d[1] = (e[1] * a - e[0] * b) * (1.0 / det);
    return;
  }
  double det = detail::dot(e[0], detail::cross(e[1], e[2]));
  if (std::fabs(det) < 1e-6) {
    for (int k = 0; k < 3; ++k) d[k] = e[k];
    return;
  }
  d[0] = detail::cross(e[1], e[2]) * (1.0 / det);
  d[1] = detail::cross(e[2], e[0]) * (1.0 / det);
  d[2] = detail::cross(e[0], e[1]) * (1.0 / det);
}

V3 ang_vel(dBodyID b) { return b ? V3(dBodyGetAngularVel(b)) : V3{}; }

}  // namespace

Xform World::Impl::body_frame(int b) const { return read_body(bodies[b], com[b]); }

Xform World::Impl::parent_frame(int b) const {
  int p = spec->bodies[b].parent;
  Xform P = p >= 0 ? body_frame(p) : Xform{};
  return P * rest_rel[b];
}

void World::Impl::group_state(const JointGroup& g, double* qo, double* qdo) const {
  switch (g.kind) {
    case GroupKind::Hinge:
      qo[0] = dofs[g.dofs[0]].ref + dJointGetHingeAngle(g.joint);
      qdo[0] = dJointGetHingeAngleRate(g.joint);
      return;
    case GroupKind::Universal:
      qo[0] = dofs[g.dofs[0]].ref + g.sign[0] * dJointGetUniversalAngle1(g.joint);
      qo[1] = dofs[g.dofs[1]].ref + g.sign[1] * dJointGetUniversalAngle2(g.joint);
      qdo[0] = g.sign[0] * dJointGetUniversalAngle1Rate(g.joint);
      qdo[1] = g.sign[1] * dJointGetUniversalAngle2Rate(g.joint);
      return;
    case GroupKind::Slider:
      qo[0] = dofs[g.dofs[0]].ref + dJointGetSliderPosition(g.joint);
      qdo[0] = dJointGetSliderPositionRate(g.joint);
      return;
    case GroupKind::Euler: {
      const int n = (int)g.axes.size();
      Xform P = parent_frame(g.body);
      Q child(dBodyGetQuaternion(bodies[g.body]));
      Q rel = detail::conj(P.q) * child;
      double t[3] = {0, 0, 0};
      decompose(g, rel, t);
      V3 e[3], d[3];
      euler_axes(g, P.q, t, e);
      dual_axes(n, e, d);
      V3 w = ang_vel(bodies[g.body]) - ang_vel(g.parent >= 0 ? bodies[g.parent] : nullptr);
      for (int k = 0; k < n; ++k) {
        qo[k] = dofs[g.dofs[k]].ref + t[k];
        qdo[k] = detail::dot(d[k], w);
      }
      return;
    }
    default:
      return;
  }
}

void World::Impl::joint_state(std::vector<double>& qo, std::vector<double>& qdo) const {
  qo.assign(dofs.size(), 0.0);
  qdo.assign(dofs.size(), 0.0);
  double tq[3], tqd[3];
  for (const JointGroup& g : groups) {
    if (g.dofs.empty()) continue;
    group_state(g, tq, tqd);
    for (size_t k = 0; k < g.dofs.size(); ++k) {
      qo[g.dofs[k]] = tq[k];
      qdo[g.dofs[k]] = tqd[k];
    }
  }
}

void World::Impl::prepare_motors() {
  for (const JointGroup& g : groups) {
    if (g.kind != GroupKind::Euler) continue;
    const int n = (int)g.axes.size();
    Xform P = parent_frame(g.body);
    Q rel = detail::conj(P.q) * Q(dBodyGetQuaternion(bodies[g.body]));
    double t[3] = {0, 0, 0};
    decompose(g, rel, t);
    V3 e[3], d[3];
    euler_axes(g, P.q, t, e);
    dual_axes(n, e, d);
    for (int k = 0; k < n; ++k) {
      V3 a = detail::normalized(d[k]);
      dJointSetAMotorAxis(g.amotor, k, 0, a.x, a.y, a.z);
      dJointSetAMotorAngle(g.amotor, k, t[k]);
      if (g.damper) dJointSetAMotorAxis(g.damper, k, 0, a.x, a.y, a.z);
    }
  }
}

void World::Impl::apply_forces() {
  const model::ModelSpec& s = *spec;
  joint_state(q, qd);
  // Generalised force per dof: actuators + passive springs (damping is implicit, in ODE).
  std::vector<double>& tau = scratch_tau;
  tau.assign(dofs.size(), 0.0);
  for (size_t a = 0; a < s.actuators.size(); ++a) {
    int d = actuator_dof[a];
    if (d < 0) {
      applied[a] = 0.0;
      continue;
    }
    const model::ActuatorSpec& as = s.actuators[a];
    double f;
    double limit = as.force_limit;
    if (mode == ControlMode::Position) {
      f = as.kp * (ctrl[a] - q[d]) - as.kd * qd[d];  // seed 002 eq. 8
    } else {
      f = as.gear * ctrl[a];
      if (!(limit > 0)) limit = std::fabs(as.gear) * std::max(std::fabs(as.ctrl_lo), std::fabs(as.ctrl_hi));
    }
    if (limit > 0) f = std::max(-limit, std::min(limit, f));
    if (!std::isfinite(f)) f = 0.0;
    applied[a] = f;
    tau[d] += f;
  }
  for (size_t d = 0; d < dofs.size(); ++d)
    if (dofs[d].stiffness != 0.0) tau[d] -= dofs[d].stiffness * (q[d] - dofs[d].ref);

  for (const JointGroup& g : groups) {
    if (g.dofs.empty()) continue;
    dBodyID child = bodies[g.body];
    dBodyID parent = g.parent >= 0 ? bodies[g.parent] : nullptr;
    if (g.kind == GroupKind::Slider) {
      double f = tau[g.dofs[0]];
      if (f != 0.0) dJointAddSliderForce(g.joint, f);
      continue;
    }
    V3 T;
    if (g.kind == GroupKind::Hinge) {
      T = detail::rotate(Q(dBodyGetQuaternion(child)), g.axes[0]) * tau[g.dofs[0]];
    } else if (g.kind == GroupKind::Universal) {
      // Axis 1 is fixed in the parent, axis 2 in the child.
      V3 a1 = detail::rotate(parent_frame(g.body).q, g.axes[0]);
      V3 a2 = detail::rotate(Q(dBodyGetQuaternion(child)), g.axes[1]);
      T = a1 * tau[g.dofs[0]] + a2 * tau[g.dofs[1]];
    } else if (g.kind == GroupKind::Euler) {
      // Each dof's torque acts about its own current axis (like a motor on that axis).
      const int n = (int)g.axes.size();
      Xform P = parent_frame(g.body);
      Q rel = detail::conj(P.q) * Q(dBodyGetQuaternion(child));
      double t[3] = {0, 0, 0};
      for (int k = 0; k < n; ++k) t[k] = q[g.dofs[k]] - dofs[g.dofs[k]].ref;
      (void)rel;
      V3 e[3];
      euler_axes(g, P.q, t, e);
      for (int k = 0; k < n; ++k) T = T + e[k] * tau[g.dofs[k]];
    }
    if (T.x == 0 && T.y == 0 && T.z == 0) continue;
    dBodyAddTorque(child, T.x, T.y, T.z);
    if (parent) dBodyAddTorque(parent, -T.x, -T.y, -T.z);
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    const V3& t = ext_torque[b];
    if (t.x != 0 || t.y != 0 || t.z != 0) dBodyAddTorque(bodies[b], t.x, t.y, t.z);
  }
}

void World::Impl::place_kinematic(const std::vector<double>& qin, const Xform& root) {
  const model::ModelSpec& s = *spec;
  const int nb = (int)s.bodies.size();
  std::vector<Xform> X(nb);
  for (int b = 0; b < nb; ++b) {
    const JointGroup& g = groups[b];
    int p = s.bodies[b].parent;
    Xform base;
    if (p >= 0)
      base = X[p] * rest_rel[b];
    else if (b == 0)
      base = root;
    else
      base = body_frame(b);  // other free roots stay where they are
    if (p < 0 && g.kind == GroupKind::None) {
      X[b] = base;
      continue;
    }
    if (p < 0) base = rest_rel[b];  // a root jointed to the world moves about its rest frame
    Xform J;
    if (g.kind == GroupKind::Slider) {
      const Dof& d = dofs[g.dofs[0]];
      J.p = g.axes[0] * (qin[g.dofs[0]] - d.ref);
    } else if (!g.dofs.empty()) {
      Q r;
      for (size_t k = 0; k < g.dofs.size(); ++k)
        r = r * detail::axis_angle(g.axes[k], qin[g.dofs[k]] - dofs[g.dofs[k]].ref);
      // Rotation about the anchor: x -> anchor + r (x - anchor)
      J.q = r;
      J.p = g.anchor - detail::rotate(r, g.anchor);
    }
    X[b] = base * J;
  }
  for (int b = 0; b < nb; ++b) {
    V3 pc = X[b].apply(com[b]);
    dBodySetPosition(bodies[b], pc.x, pc.y, pc.z);
    dQuaternion qq{X[b].q.w, X[b].q.x, X[b].q.y, X[b].q.z};
    dBodySetQuaternion(bodies[b], qq);
    dBodySetLinearVel(bodies[b], 0, 0, 0);
    dBodySetAngularVel(bodies[b], 0, 0, 0);
  }
  canonicalize();
}

}  // namespace grove::sim
