// Small rigid-body math on ModelSpec's Vec3 / Quat (w, x, y, z). Header-only, no Eigen.
#pragma once

#include <array>
#include <cmath>

#include "engine/model/model_spec.h"

namespace grove::model {

using Mat3 = std::array<double, 9>;  // row-major

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) {
  double n = norm(a);
  return n > 0 ? scale(a, 1.0 / n) : a;
}

inline double qnorm(const Quat& q) {
  return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}
inline Quat qnormalized(const Quat& q) {
  double n = qnorm(q);
  if (!(n > 0)) return kIdentityQuat;
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}
inline Quat qmul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
inline Quat qconj(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }
inline Vec3 qrotate(const Quat& q, const Vec3& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v)
  Vec3 u{q[1], q[2], q[3]};
  Vec3 t = scale(cross(u, v), 2.0);
  return add(add(v, scale(t, q[0])), cross(u, t));
}
// Rotation of `angle` radians about `axis` (any non-zero length).
inline Quat qaxisangle(const Vec3& axis, double angle) {
  Vec3 a = normalized(axis);
  double s = std::sin(angle / 2);
  return {std::cos(angle / 2), a[0] * s, a[1] * s, a[2] * s};
}
inline Mat3 qtomat(const Quat& qin) {
  Quat q = qnormalized(qin);
  double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}
// Rotation matrix (row-major, orthonormal) -> unit quaternion.
inline Quat mattoq(const Mat3& m) {
  double tr = m[0] + m[4] + m[8];
  Quat q;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    q = {0.25 * s, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] > m[4] && m[0] > m[8]) {
    double s = std::sqrt(1.0 + m[0] - m[4] - m[8]) * 2;
    q = {(m[7] - m[5]) / s, 0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] > m[8]) {
    double s = std::sqrt(1.0 + m[4] - m[0] - m[8]) * 2;
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s};
  } else {
    double s = std::sqrt(1.0 + m[8] - m[0] - m[4]) * 2;
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s};
  }
  if (q[0] < 0) q = {-q[0], -q[1], -q[2], -q[3]};
  return qnormalized(q);
}
// The minimal rotation taking +z onto `zaxis` (MJCF zaxis / fromto semantics).
inline Quat qfromz(const Vec3& zaxis) {
  Vec3 z = normalized(zaxis);
  Vec3 ez{0, 0, 1};
  double c = dot(ez, z);
  if (c > 1.0 - 1e-14) return kIdentityQuat;
  if (c < -1.0 + 1e-14) return {0.0, 1.0, 0.0, 0.0};  // 180 degrees about x
  Vec3 ax = cross(ez, z);
  return qaxisangle(ax, std::acos(std::fmax(-1.0, std::fmin(1.0, c))));
}
// Pose composition: parent (p, q) * child (pc, qc).
inline void compose(const Vec3& p, const Quat& q, const Vec3& pc, const Quat& qc, Vec3* po, Quat* qo) {
  *po = add(p, qrotate(q, pc));
  *qo = qnormalized(qmul(q, qc));
}

}  // namespace grove::model
