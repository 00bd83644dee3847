#include "engine/reward/program/state_batches.h"

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"

#include <cmath>
#include <random>

namespace grove::reward {

namespace {
using V3 = std::array<double, 3>;
using Q4 = std::array<double, 4>;  // w x y z
// Quaternion helpers shared with the model importers (engine/model/spatial.h).
Q4 qmul(const Q4& a, const Q4& b) { return model::qmul(a, b); }
V3 qrot(const Q4& q, const V3& v) { return model::qrotate(q, v); }
Q4 from_rotvec(const V3& v) {
  double a = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (a < 1e-12) return {1, 0, 0, 0};
  double s = std::sin(a / 2) / a;
  return {std::cos(a / 2), v[0] * s, v[1] * s, v[2] * s};
}
// Angular velocity taking q0 to q1 in dt (world frame).
V3 ang_vel(const Q4& q0, const Q4& q1, double dt) {
  Q4 d = qmul(q1, {q0[0], -q0[1], -q0[2], -q0[3]});
  if (d[0] < 0) d = {-d[0], -d[1], -d[2], -d[3]};
  double s = std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
  if (s < 1e-12) return {0, 0, 0};
  double ang = 2 * std::atan2(s, d[0]);
  return {d[1] / s * ang / dt, d[2] / s * ang / dt, d[3] / s * ang / dt};
}

void world_pose(const RewardModelInfo& info, const Pose& p, std::vector<V3>* pos, std::vector<Q4>* rot) {
  const size_t B = info.body_names.size();
  pos->assign(B, {0, 0, 0});
  rot->assign(B, {1, 0, 0, 0});
  for (size_t i = 0; i < B; ++i) {
    Q4 local = i < p.local.size() ? from_rotvec(p.local[i]) : Q4{1, 0, 0, 0};
    int par = info.body_parents[i];
    if (par < 0) {
      Q4 root = from_rotvec(p.root_rotvec);
      (*rot)[i] = qmul(root, local);
      const V3& r = info.rest_pos[i];
      (*pos)[i] = {r[0] + p.root_pos[0], r[1] + p.root_pos[1], r[2] + p.root_pos[2]};
    } else {
      V3 off{info.rest_pos[i][0] - info.rest_pos[par][0], info.rest_pos[i][1] - info.rest_pos[par][1],
             info.rest_pos[i][2] - info.rest_pos[par][2]};
      V3 w = qrot((*rot)[par], off);
      (*pos)[i] = {(*pos)[par][0] + w[0], (*pos)[par][1] + w[1], (*pos)[par][2] + w[2]};
      (*rot)[i] = qmul((*rot)[par], local);
    }
  }
}
}  // namespace

std::vector<float> pose_states(const RewardModelInfo& info, const Pose& pose, const Pose* next, double dt) {
  std::vector<V3> p0, p1;
  std::vector<Q4> r0, r1;
  world_pose(info, pose, &p0, &r0);
  if (next) world_pose(info, *next, &p1, &r1);
  const size_t B = info.body_names.size();
  std::vector<float> out(B * model::kBodyStateWidth, 0.0f);
  for (size_t i = 0; i < B; ++i) {
    namespace bs = model::body_state;
    float* o = &out[model::body_index(i)];
    for (int k = 0; k < 3; ++k) o[bs::kPos + k] = static_cast<float>(p0[i][k]);
    for (int k = 0; k < 3; ++k) o[bs::kQuat + k] = static_cast<float>(r0[i][1 + k]);  // w x y z -> x y z w
    o[bs::kQuatW] = static_cast<float>(r0[i][0]);
    if (next) {
      for (int k = 0; k < 3; ++k) o[bs::kLinVel + k] = static_cast<float>((p1[i][k] - p0[i][k]) / dt);
      V3 w = ang_vel(r0[i], r1[i], dt);
      for (int k = 0; k < 3; ++k) o[bs::kAngVel + k] = static_cast<float>(w[k]);
    }
  }
  return out;
}

void size_batch(env::StepBatch& b, int n, int bodies, int dofs) {
  b.n = n;
  b.bodies = bodies;
  b.dofs = dofs;
  b.body_states.assign(static_cast<size_t>(n) * bodies * model::kBodyStateWidth, 0.0f);
  b.dof_pos.assign(static_cast<size_t>(n) * dofs, 0.0f);
  b.dof_vel.assign(static_cast<size_t>(n) * dofs, 0.0f);
  b.contacts.assign(static_cast<size_t>(n) * bodies, 0.0f);
  b.progress.assign(static_cast<size_t>(n), 0.0f);
}

void set_batch_row(env::StepBatch& b, int row, const std::vector<float>& states, float progress) {
  const size_t w = static_cast<size_t>(b.bodies) * model::kBodyStateWidth;
  std::copy(states.begin(), states.begin() + static_cast<long>(std::min(w, states.size())),
            b.body_states.begin() + static_cast<long>(row * w));
  b.progress[row] = progress;
  // Contacts: bodies within 5 cm of the ground.
  for (int i = 0; i < b.bodies; ++i)
    b.contacts[static_cast<size_t>(row) * b.bodies + i] = states[model::body_index(i, model::body_state::kPos + 2)] < 0.12f ? 1.0f : 0.0f;
}

env::StepBatch dry_batch(const RewardModelInfo& info, int n, uint64_t seed) {
  env::StepBatch b;
  const int B = static_cast<int>(info.body_names.size()), D = static_cast<int>(info.dof_names.size());
  size_batch(b, n, B, D);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  for (int r = 0; r < n; ++r) {
    Pose p, q;
    p.local.resize(B);
    q.local.resize(B);
    p.root_pos = {0.3 * u(rng), 0.3 * u(rng), -0.1 * u01(rng)};
    p.root_rotvec = {0.1 * u(rng), 0.1 * u(rng), M_PI * u(rng)};
    q.root_pos = {p.root_pos[0] + 0.05 * u(rng), p.root_pos[1] + 0.05 * u(rng), p.root_pos[2] + 0.02 * u(rng)};
    q.root_rotvec = p.root_rotvec;
    for (int i = 0; i < B; ++i) {
      for (int k = 0; k < 3; ++k) {
        p.local[i][k] = (i == 0 ? 0.0 : 0.6 * u(rng));
        q.local[i][k] = p.local[i][k] + (i == 0 ? 0.0 : 0.05 * u(rng));
      }
    }
    set_batch_row(b, r, pose_states(info, p, &q), static_cast<float>(u01(rng)));
    for (int d = 0; d < D; ++d) {
      b.dof_pos[static_cast<size_t>(r) * D + d] = static_cast<float>(0.6 * u(rng));
      b.dof_vel[static_cast<size_t>(r) * D + d] = static_cast<float>(1.0 * u(rng));
    }
  }
  return b;
}

}  // namespace grove::reward
