#include "engine/plan/key_pose.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"
#include "engine/model/spatial.h"

namespace grove::plan {

namespace {
constexpr double kFloorGap = 0.002;      // the lowest point rests this far above z = 0
constexpr double kContactBand = 0.01;    // a body this close to the floor touches it
}  // namespace

void pose_batch(const model::ModelSpec& spec, const std::vector<int>& actuator_dofs,
                const std::vector<std::vector<double>>& targets, const std::vector<std::pair<double, double>>& tilts,
                double progress, env::StepBatch* out) {
  const int n = static_cast<int>(targets.size());
  const int bodies = static_cast<int>(spec.bodies.size());
  const std::vector<double> q0 = model::default_dof_positions(spec);
  const int dofs = static_cast<int>(q0.size());
  out->resize(n, bodies, dofs);
  const model::Vec3 root_rest = bodies > 0 ? spec.bodies[0].pos : model::Vec3{0, 0, 0};
  for (int k = 0; k < n; ++k) {
    std::vector<double> q = q0;
    for (size_t a = 0; a < actuator_dofs.size() && a < targets[k].size(); ++a)
      if (actuator_dofs[a] >= 0 && actuator_dofs[a] < dofs) q[static_cast<size_t>(actuator_dofs[a])] = targets[k][a];
    const auto [roll, pitch] = tilts[static_cast<size_t>(k)];
    const model::Quat tilt = model::qmul(model::qaxisangle({0, 1, 0}, pitch), model::qaxisangle({1, 0, 0}, roll));
    std::vector<model::BodyPose> poses = model::body_poses(spec, q, {root_rest[0], root_rest[1], 0.0}, tilt);
    const model::ZExtent all = model::geom_z_extent(spec, poses);
    const double lift = all.empty ? 0.0 : kFloorGap - all.lo;
    for (auto& p : poses) p.pos[2] += lift;
    const std::vector<model::ZExtent> ext = model::body_z_extents(spec, poses);
    float* s = out->body_states.data() + model::frame_offset(static_cast<size_t>(k), static_cast<size_t>(bodies));
    for (int b = 0; b < bodies; ++b) {
      const auto& p = poses[static_cast<size_t>(b)];
      float* r = s + model::body_index(static_cast<size_t>(b));
      for (int i = 0; i < 3; ++i) r[model::body_state::kPos + i] = static_cast<float>(p.pos[static_cast<size_t>(i)]);
      model::set_row_quat_wxyz(r, p.quat);
      for (int i = model::body_state::kLinVel; i < model::kBodyStateWidth; ++i) r[i] = 0.0f;
      const bool touch = b < static_cast<int>(ext.size()) && !ext[static_cast<size_t>(b)].empty &&
                         ext[static_cast<size_t>(b)].lo < kFloorGap + kContactBand;
      out->contacts[static_cast<size_t>(k) * bodies + b] = touch ? 1.0f : 0.0f;
    }
    for (int d = 0; d < dofs; ++d) {
      out->dof_pos[static_cast<size_t>(k) * dofs + d] = static_cast<float>(q[static_cast<size_t>(d)]);
      out->dof_vel[static_cast<size_t>(k) * dofs + d] = 0.0f;
    }
    out->progress[static_cast<size_t>(k)] = static_cast<float>(progress);
  }
}

KeyPose search_key_pose(const model::ModelSpec& spec, env::BatchReward& reward, const KeyObjective& objective,
                        const std::vector<int>& actuator_dofs, const std::vector<std::pair<double, double>>& ranges,
                        const std::vector<double>& home, double progress, const KeyPoseOptions& o) {
  const size_t na = ranges.size();
  if (home.size() != na || actuator_dofs.size() != na)
    throw std::invalid_argument("key pose: " + std::to_string(na) + " target ranges but " +
                                std::to_string(home.size()) + " home targets and " +
                                std::to_string(actuator_dofs.size()) + " actuator dofs");
  const int N = std::max(2, o.samples);
  const size_t E = static_cast<size_t>(std::clamp(o.elites, 1, N));
  const size_t dim = na + 2;  // targets, root roll, root pitch
  std::vector<double> lo(dim), hi(dim), half(dim), mean(dim), sigma(dim), rest(dim, 0.0);
  for (size_t a = 0; a < na; ++a) {
    lo[a] = ranges[a].first, hi[a] = ranges[a].second;
    half[a] = std::max(1e-6, 0.5 * (hi[a] - lo[a]));
    rest[a] = std::clamp(home[a], lo[a], hi[a]);
  }
  for (size_t i = na; i < dim; ++i) lo[i] = -o.root_tilt, hi[i] = o.root_tilt, half[i] = o.root_tilt;
  mean = rest;
  for (size_t i = 0; i < dim; ++i) sigma[i] = 0.35 * half[i];

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> x(static_cast<size_t>(N), std::vector<double>(dim));
  std::vector<std::vector<double>> targets(static_cast<size_t>(N));
  std::vector<std::pair<double, double>> tilts(static_cast<size_t>(N));
  std::vector<double> score(static_cast<size_t>(N));
  env::StepBatch batch;
  // The bodies the defined pose stands on, and their resting orientation (xyzw).
  std::vector<int> soles;
  std::vector<model::Quat> sole_rest;
  {
    const std::vector<double> q0 = model::default_dof_positions(spec);
    std::vector<double> defined(na, 0.0);
    for (size_t a = 0; a < na; ++a)
      if (actuator_dofs[a] >= 0 && actuator_dofs[a] < static_cast<int>(q0.size())) defined[a] = q0[static_cast<size_t>(actuator_dofs[a])];
    pose_batch(spec, actuator_dofs, {defined}, {{0.0, 0.0}}, progress, &batch);
    for (int b = 0; b < batch.bodies; ++b)
      if (batch.contacts[static_cast<size_t>(b)] > 0.5f) {
        const float* r = batch.body_states.data() + model::body_index(static_cast<size_t>(b));
        soles.push_back(b);
        sole_rest.push_back(model::row_quat_wxyz(r));
      }
  }
  auto unflat = [&](int k) {
    double c = 0.0;
    for (size_t i = 0; i < soles.size(); ++i) {
      const int b = soles[i];
      if (batch.contacts[static_cast<size_t>(k) * batch.bodies + b] < 0.5f) continue;
      const float* r = batch.body_states.data() + model::frame_offset(static_cast<size_t>(k), static_cast<size_t>(batch.bodies)) + model::body_index(static_cast<size_t>(b));
      // Tilt of the body's rest-frame z axis from vertical.
      const model::Quat rel = model::qmul(model::row_quat_wxyz(r), model::qconj(sole_rest[i]));
      const model::Vec3 z = model::qrotate(rel, {0, 0, 1});
      const double tilt = std::acos(std::clamp(z[2], -1.0, 1.0));
      c += tilt * tilt;
    }
    return o.flat_weight * c;
  };
  KeyPose best;
  best.score = -1e300;
  auto home_pull = [&](const std::vector<double>& v) {
    double d = 0.0;
    for (size_t i = 0; i < dim; ++i) d += std::pow((v[i] - rest[i]) / half[i], 2);
    return o.home_weight * d / static_cast<double>(dim);
  };
  const int per_round = std::max(1, o.iterations);
  for (int it = 0; it < per_round * (1 + std::max(0, o.restarts)); ++it) {
    if (it > 0 && it % per_round == 0 && !best.targets.empty()) {
      // A restart from the best pose so far with the spread widened again: cross-entropy
      // search narrows on whichever limb improved first (one hand on the hip, one arm up for
      // the letter I) and freezes the others; a second round around that pose moves them.
      for (size_t i = 0; i < dim; ++i) {
        mean[i] = i < na ? best.targets[i] : (i == na ? best.roll : best.pitch);
        sigma[i] = o.restart_spread * half[i];
      }
    }
    for (int k = 0; k < N; ++k) {
      auto& v = x[static_cast<size_t>(k)];
      // Row 0 is the current mean; on the first iteration row 1 is the defined pose.
      for (size_t i = 0; i < dim; ++i) {
        const double z = k == 0 || (it == 0 && k == 1) ? 0.0 : normal(rng);
        v[i] = std::clamp((it == 0 && k == 1 ? rest[i] : mean[i]) + sigma[i] * z, lo[i], hi[i]);
      }
      targets[static_cast<size_t>(k)].assign(v.begin(), v.begin() + static_cast<long>(na));
      tilts[static_cast<size_t>(k)] = {v[na], v[na + 1]};
    }
    pose_batch(spec, actuator_dofs, targets, tilts, progress, &batch);
    const env::RewardTerms terms = reward.evaluate(batch);
    const std::vector<double> s = objective(terms);
    if (static_cast<int>(s.size()) != N) throw std::runtime_error("key pose: the objective returned a wrong size");
    for (int k = 0; k < N; ++k) {
      const double v = std::isfinite(s[static_cast<size_t>(k)])
                           ? s[static_cast<size_t>(k)] - home_pull(x[static_cast<size_t>(k)]) - unflat(k)
                           : -1e300;
      score[static_cast<size_t>(k)] = v;
      if (it == 0 && k == 1) best.home_score = v;
      if (v > best.score) {
        best.score = v;
        best.targets = targets[static_cast<size_t>(k)];
        best.roll = tilts[static_cast<size_t>(k)].first;
        best.pitch = tilts[static_cast<size_t>(k)].second;
      }
    }
    std::vector<size_t> order(static_cast<size_t>(N));
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score[a] > score[b]; });
    for (size_t i = 0; i < dim; ++i) {
      double m = 0.0, var = 0.0;
      for (size_t e = 0; e < E; ++e) m += x[order[e]][i] / static_cast<double>(E);
      for (size_t e = 0; e < E; ++e) var += std::pow(x[order[e]][i] - m, 2) / static_cast<double>(E);
      mean[i] = 0.3 * mean[i] + 0.7 * m;
      sigma[i] = std::max(0.02 * half[i], 0.3 * sigma[i] + 0.7 * std::sqrt(var));
    }
  }
  return best;
}

SkillKeyPoses search_skill_key_poses(const model::ModelSpec& spec, env::BatchReward& reward,
                                     const env::ComponentWeights& weights, const std::vector<int>& dofs,
                                     const std::vector<std::pair<double, double>>& ranges,
                                     const std::vector<double>& home, const std::vector<double>& points,
                                     const KeyPoseOptions& o) {
  const KeyObjective full = [&weights](const env::RewardTerms& t) {
    const std::vector<float> r = env::weighted_total(t, weights);
    return std::vector<double>(r.begin(), r.end());
  };
  // Balance alone: the posture layer's total while its gate is open (no posture layer, no key).
  const KeyObjective balance = [](const env::RewardTerms& t) {
    const std::vector<float>* total = nullptr;
    const std::vector<float>* up = nullptr;
    for (size_t i = 0; i < t.names.size(); ++i) {
      if (t.names[i] == "posture") total = &t.values[i];
      if (t.names[i] == "posture/up") up = &t.values[i];
    }
    std::vector<double> s(t.total.size(), 0.0);
    if (!total || !up) return s;
    for (size_t k = 0; k < s.size(); ++k) s[k] = (*total)[k] * (*up)[k];
    return s;
  };
  SkillKeyPoses out;
  out.balance = search_key_pose(spec, reward, balance, dofs, ranges, home, 0.0, o);
  if (!(out.balance.score > out.balance.home_score + 1e-3)) out.balance.targets.clear();
  const std::vector<double>& start = out.balance.targets.empty() ? home : out.balance.targets;
  for (double p : points) {
    if (!out.skill.empty() && !out.skill.back().second.targets.empty()) {
      // A reward that does not read progress (anything but a sequence) scores the previous
      // key the same here: reuse it instead of searching again (each search is ~10^4 poses).
      const KeyPose& prev = out.skill.back().second;
      env::StepBatch then, now;
      pose_batch(spec, dofs, {prev.targets, start}, {{prev.roll, prev.pitch}, {0.0, 0.0}}, out.skill.back().first, &then);
      pose_batch(spec, dofs, {prev.targets, start}, {{prev.roll, prev.pitch}, {0.0, 0.0}}, p, &now);
      if (full(reward.evaluate(then)) == full(reward.evaluate(now))) {
        out.skill.emplace_back(p, prev);
        continue;
      }
    }
    KeyPose kp = search_key_pose(spec, reward, full, dofs, ranges, start, p, o);
    if (!(kp.score > kp.home_score + 1e-3)) kp.targets.clear();
    out.skill.emplace_back(p, std::move(kp));
  }
  return out;
}

}  // namespace grove::plan
