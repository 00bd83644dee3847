#include "engine/plan/predictive_sampler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/plan/key_pose.h"
#include "engine/plan/rollout_pool.h"
#include "engine/sim/state_csv.h"

namespace grove::plan {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Added to the cost of a rollout whose World diverged, so it ranks last.
constexpr double kDivergedPenalty = 1.0e9;

void size_batch(env::StepBatch& b, int n, int bodies, int dofs) {
  b.n = n;
  b.bodies = bodies;
  b.dofs = dofs;
  b.body_states.assign(static_cast<size_t>(n) * bodies * sim::kBodyStateWidth, 0.0f);
  b.dof_pos.assign(static_cast<size_t>(n) * dofs, 0.0f);
  b.dof_vel.assign(static_cast<size_t>(n) * dofs, 0.0f);
  b.contacts.assign(static_cast<size_t>(n) * bodies, 0.0f);
  b.progress.assign(static_cast<size_t>(n), 0.0f);
}

}  // namespace

std::vector<std::pair<double, double>> position_target_ranges(const model::ModelSpec& spec) {
  std::vector<std::pair<double, double>> r;
  r.reserve(spec.actuators.size());
  for (const auto& a : spec.actuators) {
    const model::JointSpec* j =
        a.joint >= 0 && a.joint < static_cast<int>(spec.joints.size()) ? &spec.joints[a.joint] : nullptr;
    if (j && j->limited && j->range_lo < j->range_hi)
      r.emplace_back(j->range_lo, j->range_hi);
    else
      r.emplace_back(std::min(a.ctrl_lo, a.ctrl_hi), std::max(a.ctrl_lo, a.ctrl_hi));
  }
  return r;
}

std::vector<int> actuator_dof_indices(const model::ModelSpec& spec) {
  // World dof order: hinge/slide 1, ball 3, free/fixed 0, in joint order.
  std::vector<int> first(spec.joints.size(), -1);
  int dof = 0;
  for (size_t j = 0; j < spec.joints.size(); ++j) {
    first[j] = dof;
    switch (spec.joints[j].type) {
      case model::JointType::Hinge:
      case model::JointType::Slide: dof += 1; break;
      case model::JointType::Ball: dof += 3; break;
      case model::JointType::Free:
      case model::JointType::Fixed: break;
    }
  }
  std::vector<int> out;
  out.reserve(spec.actuators.size());
  for (const auto& a : spec.actuators)
    out.push_back(a.joint >= 0 && a.joint < static_cast<int>(first.size()) ? first[a.joint] : -1);
  return out;
}

PredictiveSampler::PredictiveSampler(std::shared_ptr<const model::ModelSpec> spec, PlannerConfig config,
                                     double control_dt, sim::WorldOptions world_options)
    : spec_(std::move(spec)), config_(std::move(config)), control_dt_(control_dt) {
  if (!spec_) throw std::invalid_argument("planner: no model");
  validate(config_);
  if (!std::isfinite(control_dt) || control_dt <= 0.0)
    throw std::invalid_argument("planner: control period must be a finite number of seconds > 0");
  const double h = spec_->option.timestep;
  if (!std::isfinite(h) || h <= 0.0) throw std::invalid_argument("planner: model timestep must be > 0");
  substeps_ = std::max(1, static_cast<int>(std::lround(control_dt / h)));
  horizon_steps_ = std::max(1, static_cast<int>(std::ceil(config_.horizon / control_dt - 1e-9)));
  ranges_ = position_target_ranges(*spec_);
  sigma_.resize(ranges_.size());
  for (size_t a = 0; a < ranges_.size(); ++a)
    sigma_[a] = config_.noise * 0.5 * (ranges_[a].second - ranges_[a].first);

  const int na = actuator_count();
  const Interpolation interp = parse_interpolation(config_.interpolation);
  nominal_ = ControlSpline(config_.knots, na, config_.horizon, interp);
  candidates_.assign(static_cast<size_t>(config_.rollouts), nominal_);
  costs_.assign(static_cast<size_t>(config_.rollouts), 0.0);
  diverged_.assign(static_cast<size_t>(config_.rollouts), 0);
  pool_ = std::make_unique<RolloutPool>(spec_, config_.effective_threads(), world_options);
  // The defined pose's targets: each actuated joint at its reference value.
  home_.assign(ranges_.size(), 0.0);
  for (size_t a = 0; a < ranges_.size(); ++a) {
    const int j = spec_->actuators[a].joint;
    const double ref = j >= 0 && j < static_cast<int>(spec_->joints.size()) ? spec_->joints[j].ref : 0.0;
    home_[a] = std::clamp(ref, ranges_[a].first, ranges_[a].second);
  }
  // Support joints: those on the chain from the root to a body that rests on the floor in the
  // defined pose (the legs of a standing humanoid).
  {
    env::StepBatch b;
    pose_batch(*spec_, actuator_dof_indices(*spec_), {home_}, {{0.0, 0.0}}, 0.0, &b);
    std::vector<char> carries(spec_->bodies.size(), 0);
    for (int i = static_cast<int>(spec_->bodies.size()) - 1; i >= 0; --i) {
      if (b.contacts[static_cast<size_t>(i)] > 0.5f) carries[static_cast<size_t>(i)] = 1;
      const int parent = spec_->bodies[static_cast<size_t>(i)].parent;
      if (carries[static_cast<size_t>(i)] && parent >= 0) carries[static_cast<size_t>(parent)] = 1;
    }
    support_.assign(ranges_.size(), 0);
    for (size_t a = 0; a < ranges_.size(); ++a) {
      const int j = spec_->actuators[a].joint;
      if (j < 0 || j >= static_cast<int>(spec_->joints.size())) continue;
      for (size_t i = 0; i < spec_->bodies.size(); ++i)
        for (int bj : spec_->bodies[i].joints)
          if (bj == j) support_[a] = carries[i];
    }
  }
  rng_.seed(static_cast<uint64_t>(config_.seed));
}

PredictiveSampler::~PredictiveSampler() = default;

void PredictiveSampler::set_noise_scale(const std::vector<double>& scale) {
  if (!scale.empty() && scale.size() != ranges_.size())
    throw std::invalid_argument("planner: noise scale has " + std::to_string(scale.size()) + " values for " +
                                std::to_string(ranges_.size()) + " actuators");
  scale_ = scale;
  for (size_t a = 0; a < ranges_.size(); ++a) {
    const double f = scale.empty() ? 1.0 : scale[a];
    if (!(f >= 0.0 && f <= 1.0)) throw std::invalid_argument("planner: noise scale must be in [0, 1]");
    sigma_[a] = f * config_.noise * 0.5 * (ranges_[a].second - ranges_[a].first);
    if (legs_ && legs_->leg_actuators()[a])
      sigma_[a] = legs_->correction_noise() * config_.noise * 0.5 * (ranges_[a].second - ranges_[a].first);
  }
}

void PredictiveSampler::reset(const sim::World& world) {
  const std::vector<double> q = world.dof_positions();
  const std::vector<int> dof = actuator_dof_indices(*spec_);
  std::vector<double> hold(ranges_.size(), 0.0);
  for (size_t a = 0; a < hold.size(); ++a) {
    const double v = dof[a] >= 0 && dof[a] < static_cast<int>(q.size()) ? q[dof[a]] : 0.0;
    hold[a] = std::clamp(v, ranges_[a].first, ranges_[a].second);
  }
  nominal_.fill(hold);
  nominal_.set_start(world.time());
  rng_.seed(static_cast<uint64_t>(config_.seed));
  stats_ = PlanStats{};
  relaxed_until_ = -1.0;
  has_nominal_ = true;
}

namespace {
// Share of the way to a key pose at the first and the last knot: small steps, so the body
// travels there through states the rollouts have checked (a jump to a distant balanced pose
// passes through unbalanced ones).
constexpr double kKeyStepFirst = 0.05, kKeyStepLast = 0.2;
}  // namespace

void PredictiveSampler::fill_toward(ControlSpline& c, const std::vector<double>& key) const {
  // 30% of the way at the first knot, all of it at the last: the executed targets move
  // a step toward the key pose, the rollout sees whether arriving there pays.
  const int n = c.knots();
  for (int i = 0; i < n; ++i) {
    const double f = n > 1 ? kKeyStepFirst + (kKeyStepLast - kKeyStepFirst) * i / (n - 1) : kKeyStepFirst;
    double* x = c.knot(i);
    for (size_t a = 0; a < key.size(); ++a) {
      if (legs_ && legs_->leg_actuators()[a]) continue;  // the leg controller's joints
      x[a] = std::clamp(x[a] + f * (key[a] - x[a]), ranges_[a].first, ranges_[a].second);
    }
  }
}

void PredictiveSampler::limit_speed(ControlSpline& c, const std::vector<double>& now) const {
  const double v = config_.max_target_speed;
  for (int i = 0; i < c.knots(); ++i) {
    // Knot 0 is executed one control step after `now`; knot i one spacing after knot i-1.
    const double step = v * (i == 0 ? control_dt_ : c.spacing());
    const double* prev = i == 0 ? now.data() : c.knot(i - 1);
    double* x = c.knot(i);
    for (int a = 0; a < c.dim(); ++a) {
      // The support joints (the legs) keep their quick balance corrections: a bounded step is
      // too slow to catch the body.
      if (support_[static_cast<size_t>(a)]) continue;
      x[a] = std::clamp(x[a], prev[a] - step, prev[a] + step);
    }
  }
}

void PredictiveSampler::update_key_poses(env::BatchReward& reward) {
  if (keyed_reward_ == &reward && keyed_version_ == reward.version()) return;
  keyed_reward_ = &reward;
  keyed_version_ = reward.version();
  keys_.clear();
  balance_key_.clear();
  const std::vector<int> dofs = actuator_dof_indices(*spec_);
  KeyPoseOptions o;
  o.seed = static_cast<uint64_t>(config_.seed);
  // GROVE_KEY_POSES=DIR: a diagnostic, each key pose as a still states CSV in DIR (render it
  // with `grove render MODEL --states DIR/key_*.csv`) and its score on stderr.
  const char* dump = std::getenv("GROVE_KEY_POSES");
  auto report = [&](const char* tag, double p, const KeyPose& kp) {
    if (!dump || !*dump) return;
    std::fprintf(stderr, "key pose %s at progress %.2f: score %.4f (defined pose %.4f)\n", tag, p, kp.score,
                 kp.home_score);
    if (kp.targets.empty()) return;
    env::StepBatch b;
    pose_batch(*spec_, dofs, {kp.targets}, {{kp.roll, kp.pitch}}, p, &b);
    std::vector<std::string> names;
    for (const auto& body : spec_->bodies) names.push_back(body.name);
    char file[64];
    std::snprintf(file, sizeof file, "/key_%s_%03d.csv", tag, static_cast<int>(p * 100));
    sim::StateCsvWriter w(std::string(dump) + file, names);
    for (int f = 0; f < 10; ++f) w.write(f, f * 0.1, b.body_states.data());
    w.close();
  };
  // Progress points: sequences ("X then Y") reward different poses early and late.
  const std::vector<double> points = episode_seconds_ > 0.0 ? std::vector<double>{0.25, 0.75} : std::vector<double>{0.0};
  // A leg controller's joints stay at the defined pose in the search: the controller, not the
  // key pose, decides them, and a key pose that scores by moving them (hands on the hips with
  // the legs crossed, so that the thigh meets the hand) puts the arms where they miss.
  std::vector<std::pair<double, double>> ranges = ranges_;
  if (legs_)
    for (size_t a = 0; a < ranges.size(); ++a)
      if (legs_->leg_actuators()[a]) ranges[a] = {home_[a], home_[a]};
  SkillKeyPoses found = search_skill_key_poses(*spec_, reward, weights_, dofs, ranges, home_, points, o);
  report("balance", 0.0, found.balance);
  balance_key_ = std::move(found.balance.targets);
  for (auto& [p, kp] : found.skill) {
    report("skill", p, kp);
    KeyAt k;
    k.progress = p;
    k.targets = std::move(kp.targets);
    keys_.push_back(std::move(k));
  }
}

std::vector<double> PredictiveSampler::action(double t) const {
  std::vector<double> u = nominal_.evaluate(t);
  for (size_t a = 0; a < u.size(); ++a) u[a] = std::clamp(u[a], ranges_[a].first, ranges_[a].second);
  return u;
}

std::vector<double> PredictiveSampler::controls(const sim::World& world) const {
  std::vector<double> u = action(world.time());
  if (legs_) legs_->leg_targets(world, u);
  return u;
}

void PredictiveSampler::set_legs(std::shared_ptr<const LegController> legs) {
  if (legs && !legs->supported()) throw std::invalid_argument("planner: the leg controller does not support this model");
  legs_ = std::move(legs);
  // The controller's joints: their knots are corrections of it (offsets from the defined
  // pose), explored with a fraction of the noise.
  set_noise_scale(scale_);
}

void PredictiveSampler::fill_row(const sim::World& world, int h, int k) {
  env::StepBatch& b = batches_[static_cast<size_t>(h)];
  const size_t kb = static_cast<size_t>(k);
  world.body_states(b.body_states.data() + kb * b.bodies * sim::kBodyStateWidth);
  const std::vector<double> q = world.dof_positions();
  const std::vector<double> qd = world.dof_velocities();
  for (int d = 0; d < b.dofs; ++d) {
    b.dof_pos[kb * b.dofs + d] = static_cast<float>(q[d]);
    b.dof_vel[kb * b.dofs + d] = static_cast<float>(qd[d]);
  }
  const std::vector<uint8_t> c = world.body_contacts();
  for (int i = 0; i < b.bodies; ++i) b.contacts[kb * b.bodies + i] = c[i] ? 1.0f : 0.0f;
  float progress = 0.0f;
  if (episode_seconds_ > 0.0)
    progress = static_cast<float>(std::clamp(world.time() / episode_seconds_, 0.0, 1.0));
  b.progress[kb] = progress;
}

void PredictiveSampler::simulate(sim::World& world, int k, const sim::Snapshot& start) {
  const ControlSpline& plan = candidates_[static_cast<size_t>(k)];
  world.restore(start);
  std::vector<double> u(ranges_.size()), g;  // g: u with the leg controller's targets, per substep
  bool diverged = false;
  for (int h = 0; h < horizon_steps_; ++h) {
    if (!diverged) {
      plan.evaluate(start.time + h * control_dt_, u.data());
      for (size_t a = 0; a < u.size(); ++a) u[a] = std::clamp(u[a], ranges_[a].first, ranges_[a].second);
      // With a leg controller the controls are set at every substep below instead.
      if (!legs_) world.set_controls(u, sim::ControlMode::Position);
      for (int s = 0; s < substeps_ && !diverged; ++s) {
        if (legs_) {
          g = u;
          legs_->leg_targets(world, g);
          world.set_controls(g, sim::ControlMode::Position);
        }
        if (hook_) hook_(world);
        diverged = RolloutPool::step(world) != sim::Status::Ok;
      }
    }
    // A diverged World holds its last good state; later rows repeat it.
    fill_row(world, h, k);
  }
  diverged_[static_cast<size_t>(k)] = diverged ? 1 : 0;
}

const PlanStats& PredictiveSampler::plan(const sim::World& world, env::BatchReward& reward) {
  const auto t_start = Clock::now();
  if (!has_nominal_) reset(world);
  const int K = config_.rollouts;
  const int na = actuator_count();

  // Batches sized for this world (cheap when unchanged).
  const int bodies = world.body_count(), dofs = world.dof_count();
  if (static_cast<int>(batches_.size()) != horizon_steps_ || batches_[0].n != K ||
      batches_[0].bodies != bodies || batches_[0].dofs != dofs) {
    batches_.resize(static_cast<size_t>(horizon_steps_));
    for (auto& b : batches_) size_batch(b, K, bodies, dofs);
  }

  if (config_.key_poses) update_key_poses(reward);
  // The key candidates: the skill's key pose nearest in progress, and the balance key.
  const std::vector<double>* key = nullptr;
  {
    const double p = episode_seconds_ > 0.0 ? std::clamp(world.time() / episode_seconds_, 0.0, 1.0) : 0.0;
    double nearest = 1e9;
    for (const auto& k : keys_)
      if (!k.targets.empty() && std::abs(k.progress - p) < nearest) nearest = std::abs(k.progress - p), key = &k.targets;
  }
  const int key_slot = key && K >= 4 ? K - 2 : -1;
  const int balance_slot = !balance_key_.empty() && K >= 6 ? K - 3 : -1;

  // The targets executed since the last plan (its nominal's first knot, relaxation included).
  const std::vector<double> executed(nominal_.knot(0), nominal_.knot(0) + na);
  // 1-2. Shift the nominal to now; candidates = nominal (+ noise for k >= 1).
  nominal_.shift_to(world.time());
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < K; ++k) {
    ControlSpline& c = candidates_[static_cast<size_t>(k)];
    c.set_start(nominal_.start());
    c.values() = nominal_.values();
    if (k == 0) continue;
    if (config_.home_candidate && K > 2 && k == K - 1) {
      c.fill(home_);
      continue;
    }
    if (k == key_slot) {
      fill_toward(c, *key);
      continue;
    }
    if (k == balance_slot) {
      fill_toward(c, balance_key_);
      continue;
    }
    for (int i = 0; i < c.knots(); ++i) {
      double* x = c.knot(i);
      for (int a = 0; a < na; ++a)
        x[a] = std::clamp(x[a] + sigma_[a] * normal(rng_), ranges_[a].first, ranges_[a].second);
    }
  }

  if (config_.max_target_speed > 0.0) {
    // Every candidate (nominal, noise, key, home) moves its targets at most max_target_speed
    // from the targets executed until now to each knot: a far destination is approached over
    // several plans, as a deliberate motion, not in one jump.
    for (int k = 0; k < K; ++k) limit_speed(candidates_[static_cast<size_t>(k)], executed);
  }

  // 3. Roll every candidate out from the same snapshot.
  const sim::Snapshot start = world.snapshot();
  pool_->run(K, [&](sim::World& w, int k) { simulate(w, k, start); });

  // 4. Score: one reward call per horizon step for all K rollouts.
  const auto t_reward = Clock::now();
  std::fill(costs_.begin(), costs_.end(), 0.0);
  double weight = 1.0;
  for (int h = 0; h < horizon_steps_; ++h) {
    const env::RewardTerms terms = reward.evaluate(batches_[static_cast<size_t>(h)]);
    if (static_cast<int>(terms.total.size()) != K)
      throw std::runtime_error("planner: reward returned " + std::to_string(terms.total.size()) +
                               " totals for a batch of " + std::to_string(K));
    const std::vector<float> r = weighted_total(terms, weights_);
    for (int k = 0; k < K; ++k) {
      const double v = r[static_cast<size_t>(k)];
      // A non-finite reward makes that rollout unusable, like a divergence.
      if (!std::isfinite(v)) diverged_[static_cast<size_t>(k)] = 1;
      else costs_[static_cast<size_t>(k)] -= weight * v;
    }
    weight *= config_.discount;
  }
  const double reward_seconds = seconds_since(t_reward);

  // 5. Select: best (or softmax blend) over rollouts that stayed finite.
  int ok = 0, best = -1;
  double sum = 0.0;
  for (int k = 0; k < K; ++k) {
    if (diverged_[static_cast<size_t>(k)]) {
      costs_[static_cast<size_t>(k)] += kDivergedPenalty;
      continue;
    }
    ++ok;
    sum += costs_[static_cast<size_t>(k)];
    if (best < 0 || costs_[static_cast<size_t>(k)] < costs_[static_cast<size_t>(best)]) best = k;
  }
  if (best < 0) best = 0;  // everything diverged: keep the nominal
  if (config_.temperature > 0.0 && ok > 1) {
    double cmax = costs_[static_cast<size_t>(best)];
    for (int k = 0; k < K; ++k)
      if (!diverged_[static_cast<size_t>(k)]) cmax = std::max(cmax, costs_[static_cast<size_t>(k)]);
    const double spread = std::max(cmax - costs_[static_cast<size_t>(best)], 1e-12);
    std::vector<double> blend(nominal_.values().size(), 0.0);
    double wsum = 0.0;
    for (int k = 0; k < K; ++k) {
      if (diverged_[static_cast<size_t>(k)]) continue;
      const double w = std::exp(-(costs_[static_cast<size_t>(k)] - costs_[static_cast<size_t>(best)]) /
                                (config_.temperature * spread));
      wsum += w;
      const auto& v = candidates_[static_cast<size_t>(k)].values();
      for (size_t i = 0; i < blend.size(); ++i) blend[i] += w * v[i];
    }
    for (auto& x : blend) x /= wsum;
    nominal_.values() = std::move(blend);
  } else if (config_.elites > 1 && ok > 1) {
    // Cross-entropy step: the mean of the best finite rollouts (ties keep index order).
    std::vector<int> order;
    for (int k = 0; k < K; ++k)
      if (!diverged_[static_cast<size_t>(k)]) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return costs_[static_cast<size_t>(a)] < costs_[static_cast<size_t>(b)];
    });
    const size_t e = std::min<size_t>(order.size(), static_cast<size_t>(config_.elites));
    std::vector<double> mean(nominal_.values().size(), 0.0);
    for (size_t r = 0; r < e; ++r) {
      const auto& v = candidates_[static_cast<size_t>(order[r])].values();
      for (size_t i = 0; i < mean.size(); ++i) mean[i] += v[i] / static_cast<double>(e);
    }
    nominal_.values() = std::move(mean);
  } else {
    nominal_.values() = candidates_[static_cast<size_t>(best)].values();
  }

  // The background joints relax toward home, once per unit of world time. With a key pose,
  // every joint relaxes toward it at key_relax instead: the pose is an attractor the search
  // balances around, not only a candidate that must win each step (a bow reached in 1 s was
  // left again within 1 s when only the candidate pulled).
  if (world.time() > relaxed_until_) {
    const double dt = relaxed_until_ < 0.0 ? control_dt_ : world.time() - relaxed_until_;
    const bool keyed = key && config_.key_relax > 0.0;
    const double alpha_home = 1.0 - std::exp(-config_.home_relax * dt);
    const double alpha_key = keyed ? 1.0 - std::exp(-config_.key_relax * dt) : 0.0;
    for (int i = 0; i < nominal_.knots(); ++i) {
      double* x = nominal_.knot(i);
      for (int a = 0; a < na; ++a) {
        const size_t s = static_cast<size_t>(a);
        const bool background = !scale_.empty() && scale_[s] < 1.0;
        const bool owned = legs_ && legs_->leg_actuators()[s];
        if (keyed && !background && !owned) x[a] += alpha_key * ((*key)[s] - x[a]);
        else if (config_.home_relax > 0.0 && background) x[a] += alpha_home * (home_[s] - x[a]);
      }
    }
    relaxed_until_ = world.time();
    // The relaxation moves the plan too: it obeys the same bound.
    if (config_.max_target_speed > 0.0) limit_speed(nominal_, executed);
  }

  stats_.iteration += 1;
  stats_.rollouts = K;
  stats_.horizon_steps = horizon_steps_;
  stats_.best_cost = costs_[static_cast<size_t>(best)];
  stats_.mean_cost = ok > 0 ? sum / ok : costs_[0];
  stats_.nominal_cost = costs_[0];
  stats_.best_index = best;
  if (best == key_slot || best == balance_slot) ++stats_.key_wins;
  if (config_.home_candidate && K > 2 && best == K - 1) ++stats_.home_wins;
  // Read once: plan() runs every control step.
  static const bool trace_keys = std::getenv("GROVE_KEY_POSES") != nullptr;
  if (trace_keys && stats_.iteration % 30 == 0)
    std::fprintf(stderr, "plan %lld: best %d (key %d, balance %d), key wins %lld, home wins %lld; cost best %.3f nominal %.3f key %.3f balance %.3f\n",
                 static_cast<long long>(stats_.iteration), best, key_slot, balance_slot,
                 static_cast<long long>(stats_.key_wins), static_cast<long long>(stats_.home_wins),
                 costs_[static_cast<size_t>(best)], costs_[0], key_slot >= 0 ? costs_[static_cast<size_t>(key_slot)] : 0.0,
                 balance_slot >= 0 ? costs_[static_cast<size_t>(balance_slot)] : 0.0);
  stats_.diverged_rollouts = K - ok;
  stats_.plan_seconds = seconds_since(t_start);
  stats_.reward_seconds = reward_seconds;
  stats_.rollouts_per_second = stats_.plan_seconds > 0 ? K / stats_.plan_seconds : 0.0;
  stats_.total_rollouts += K;
  stats_.total_plan_seconds += stats_.plan_seconds;
  stats_.mean_rollouts_per_second =
      stats_.total_plan_seconds > 0 ? stats_.total_rollouts / stats_.total_plan_seconds : 0.0;
  return stats_;
}

}  // namespace grove::plan
