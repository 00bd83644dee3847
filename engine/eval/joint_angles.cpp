#include "engine/eval/joint_angles.h"

#include <cmath>

#include "engine/model/spatial.h"

namespace grove::eval {

namespace {

using model::Quat;

V3 rotvec(const Quat& q_in) {
  Quat q = q_in[0] < 0 ? Quat{-q_in[0], -q_in[1], -q_in[2], -q_in[3]} : q_in;
  double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (s < 1e-12) return {2 * q[1], 2 * q[2], 2 * q[3]};
  double a = 2 * std::atan2(s, q[0]);
  return {q[1] / s * a, q[2] / s * a, q[3] / s * a};
}

Quat chain(const std::vector<CheckDof>& dofs, const std::vector<double>& q) {
  Quat r = model::kIdentityQuat;
  for (size_t i = 0; i < dofs.size(); ++i)
    r = model::qmul(r, model::qaxisangle({dofs[i].axis[0], dofs[i].axis[1], dofs[i].axis[2]}, q[i]));
  return r;
}

V3 residual(const std::vector<CheckDof>& dofs, const std::vector<double>& q, const Quat& target) {
  return rotvec(model::qmul(model::qconj(chain(dofs, q)), target));
}

// Solves (A) x = b for a small symmetric positive definite n x n A (n <= 6), in place.
void solve(std::vector<double>& a, std::vector<double>& b, int n) {
  for (int i = 0; i < n; ++i) {
    int p = i;
    for (int r = i + 1; r < n; ++r)
      if (std::abs(a[size_t(r * n + i)]) > std::abs(a[size_t(p * n + i)])) p = r;
    if (p != i) {
      for (int c = 0; c < n; ++c) std::swap(a[size_t(i * n + c)], a[size_t(p * n + c)]);
      std::swap(b[size_t(i)], b[size_t(p)]);
    }
    double d = a[size_t(i * n + i)];
    if (std::abs(d) < 1e-15) continue;
    for (int r = i + 1; r < n; ++r) {
      double k = a[size_t(r * n + i)] / d;
      for (int c = i; c < n; ++c) a[size_t(r * n + c)] -= k * a[size_t(i * n + c)];
      b[size_t(r)] -= k * b[size_t(i)];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[size_t(i)];
    for (int c = i + 1; c < n; ++c) s -= a[size_t(i * n + c)] * b[size_t(c)];
    double d = a[size_t(i * n + i)];
    b[size_t(i)] = std::abs(d) < 1e-15 ? 0.0 : s / d;
  }
}

// Angles (without ref) of a hinge chain reproducing `target`, from the guess in q.
void fit(const std::vector<CheckDof>& dofs, const Quat& target, std::vector<double>& q) {
  const int n = static_cast<int>(dofs.size());
  if (n == 1) {
    const V3& a = dofs[0].axis;
    double s = target[1] * a[0] + target[2] * a[1] + target[3] * a[2];
    double ang = 2 * std::atan2(s, target[0]);
    while (ang > 3.14159265358979) ang -= 2 * 3.14159265358979;
    while (ang < -3.14159265358979) ang += 2 * 3.14159265358979;
    q[0] = ang;
    return;
  }
  const double eps = 1e-6;
  for (int it = 0; it < 12; ++it) {
    V3 r = residual(dofs, q, target);
    if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < 1e-14) break;
    std::vector<double> J(static_cast<size_t>(3 * n));
    for (int j = 0; j < n; ++j) {
      std::vector<double> qp = q;
      qp[size_t(j)] += eps;
      V3 rp = residual(dofs, qp, target);
      for (int k = 0; k < 3; ++k) J[size_t(k * n + j)] = (rp[size_t(k)] - r[size_t(k)]) / eps;
    }
    std::vector<double> A(static_cast<size_t>(n * n)), b(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += J[size_t(k * n + i)] * J[size_t(k * n + j)];
        A[size_t(i * n + j)] = s + (i == j ? 1e-6 : 0.0);
      }
      double s = 0;
      for (int k = 0; k < 3; ++k) s += J[size_t(k * n + i)] * r[size_t(k)];
      b[size_t(i)] = -s;
    }
    solve(A, b, n);
    for (int i = 0; i < n; ++i) q[size_t(i)] += std::fmax(-0.5, std::fmin(0.5, b[size_t(i)]));
  }
}

}  // namespace

DofTrack joint_angles(const SkillCheckModel& m, const TrajectoryView& t) {
  DofTrack out;
  std::vector<int> first;  // index of each body's first dof in out.dofs
  for (const BodyJoints& bj : m.joints) {
    first.push_back(static_cast<int>(out.dofs.size()));
    out.skipped_slides += bj.has_slide ? 1 : 0;
    for (const CheckDof& d : bj.dofs) out.dofs.push_back(&d);
  }
  const size_t nd = out.dofs.size();
  out.values.assign(size_t(std::max(0, t.frames)) * nd, 0.0);
  if (t.bodies != static_cast<int>(m.joints.size())) return out;
  FrameReader r(m, t);
  std::vector<std::vector<double>> guess(m.joints.size());
  for (size_t b = 0; b < m.joints.size(); ++b) guess[b].assign(m.joints[b].dofs.size(), 0.0);
  for (int f = 0; f < t.frames; ++f) {
    for (size_t b = 0; b < m.joints.size(); ++b) {
      const BodyJoints& bj = m.joints[b];
      if (bj.dofs.empty() || bj.parent < 0) continue;
      Quat rel = model::qmul(model::qconj(r.quat(f, bj.parent)), r.quat(f, static_cast<int>(b)));
      Quat target = model::qnormalized(model::qmul(model::qconj(bj.rest_rel), rel));
      fit(bj.dofs, target, guess[b]);
      for (size_t k = 0; k < bj.dofs.size(); ++k)
        out.values[size_t(f) * nd + size_t(first[b]) + k] = guess[b][k] + bj.dofs[k].ref;
    }
  }
  return out;
}

}  // namespace grove::eval
