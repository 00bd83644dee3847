// Small rigid-body math for the World (internal to sim/): vectors, quaternions (w x y z),
// rigid transforms. Double precision, no allocation.
#pragma once

#include <cmath>

#include "engine/model/model_spec.h"

namespace grove::sim::detail {

struct V3 {
  double x = 0, y = 0, z = 0;
  V3() = default;
  V3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  explicit V3(const model::Vec3& v) : x(v[0]), y(v[1]), z(v[2]) {}
  explicit V3(const double* p) : x(p[0]), y(p[1]), z(p[2]) {}
  V3 operator+(const V3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  V3 operator*(double s) const { return {x * s, y * s, z * s}; }
  V3 operator-() const { return {-x, -y, -z}; }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const V3& a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(const V3& a) {
  double n = norm(a);
  return n > 0 ? a * (1.0 / n) : V3{0, 0, 1};
}

struct Q {
  double w = 1, x = 0, y = 0, z = 0;
  Q() = default;
  Q(double w_, double x_, double y_, double z_) : w(w_), x(x_), y(y_), z(z_) {}
  explicit Q(const model::Quat& q) : w(q[0]), x(q[1]), y(q[2]), z(q[3]) {}
  explicit Q(const double* p) : w(p[0]), x(p[1]), y(p[2]), z(p[3]) {}
};
inline Q operator*(const Q& a, const Q& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Q conj(const Q& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Q qnormalized(const Q& q) {
  double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(n > 0)) return {};
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
inline V3 rotate(const Q& q, const V3& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  V3 u{q.x, q.y, q.z};
  V3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}
inline Q axis_angle(const V3& axis, double angle) {
  double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s};
}

struct Xform {
  V3 p;
  Q q;
  V3 apply(const V3& v) const { return p + rotate(q, v); }
};
inline Xform operator*(const Xform& a, const Xform& b) { return {a.apply(b.p), a.q * b.q}; }

inline bool finite3(const double* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace grove::sim::detail
