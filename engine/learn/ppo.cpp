// PPO (clipped surrogate) with GAE, a running observation normaliser, an
// optionally clipped value loss, entropy bonus, global gradient clipping and
// the KL-adaptive learning rate of rsl_rl / rl_games (the analytic KL between the rollout policy
// and the current one, after every minibatch or once per epoch on the epoch's mean: kl_schedule).
//
// Rollout: T steps of the VecEnv; observations are normalised with the running
// stats updated at collection time, and the normalised inputs are stored, so the
// update sees exactly what produced the stored log-probabilities. A truncated
// step bootstraps from V(final_obs); a terminated one does not.
//
// Distributed (set_communicator, DD-PPO): every rank collects its own rollout, then all
// meet (Communicator::arrive); one all-reduce per iteration merges the observation and
// return moments of every rank into the normalisers (identical on all ranks), and one
// all-reduce per minibatch averages the gradients in place (parameters and gradients live
// in FlatAdam's flat buffers) together with the minibatch's loss terms and the
// per-dimension mean (old_mu - mu)^2 the KL needs, so the adaptive learning rate moves
// identically everywhere. With preempt_fraction set,
// a rank stops collecting once that fraction of ranks has arrived (not before
// preempt_min_fraction of its rollout).
#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/env/vec_env.h"
#include "engine/learn/algorithm_base.h"
#include "engine/learn/algorithms_internal.h"
#include "engine/learn/distributed/communicator.h"
#include "engine/learn/episode_stats.h"
#include "engine/learn/flat_adam.h"
#include "engine/learn/gae.h"
#include "engine/learn/networks.h"
#include "engine/learn/ppo_loss.h"

namespace grove::learn {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

class Ppo final : public AlgorithmBase {
 public:
  Ppo(const PpoConfig& c, int obs_dim, int act_dim, uint64_t seed, int experts, bool kl_per_epoch)
      : AlgorithmBase(experts > 0 ? "ppo_moe" : "ppo", obs_dim, act_dim),
        cfg_(c),
        lr_(c.learning_rate),
        experts_(experts),
        kl_per_epoch_(kl_per_epoch),
        seed_(seed) {
    {
      nets::InitGuard guard(seed);
      policy_ = nets::GaussianPolicy(obs_dim, act_dim, c.net.hidden, c.net.activation, c.init_log_std,
                                     experts);
      value_ = nets::Mlp(obs_dim, c.net.hidden, 1, c.net.activation);
      norm_ = nets::RunningNorm(obs_dim, c.obs_clip);
      value_norm_ = nets::RunningNorm(1, 1e9);
    }
    std::vector<torch::Tensor> params = policy_->parameters();
    for (auto& p : value_->parameters()) params.push_back(p);
    // The gradient buffer carries distributed PPO's per-minibatch extras after the gradients.
    adam_ = std::make_unique<nets::FlatAdam>(params, torch::optim::AdamOptions(lr_).eps(1e-8), act_dim + 3);
    gen_ = at::make_generator<at::CPUGeneratorImpl>(seed * 2654435761ull + 1);
    play_gen_ = at::make_generator<at::CPUGeneratorImpl>(seed * 2654435761ull + 2);
  }

  std::string name() const override { return experts_ > 0 ? "ppo_moe" : "ppo"; }
  KeyValues config_kv() const override {
    KeyValues kv = to_kv(cfg_);
    if (experts_ > 0) kv["net.experts"] = std::to_string(experts_);
    if (kl_per_epoch_) kv["kl_schedule"] = "epoch";
    return kv;
  }


  IterationStats iterate(env::VecEnv& env) override;

  void set_communicator(Communicator* comm) override {
    comm_ = comm;
    if (comm_ && comm_->rank() > 0)
      gen_ = at::make_generator<at::CPUGeneratorImpl>(rank_sampler_seed(seed_, comm_->rank(), iter_) * 2654435761ull + 1);
  }

  std::vector<float> act(const std::vector<float>& obs, int n, bool deterministic) override {
    torch::NoGradGuard ng;
    auto o = nets::to_tensor(obs, n, obs_dim_);
    if (cfg_.normalize_obs) o = norm_->normalize(o);
    auto mu = policy_->forward(o);
    if (!deterministic) mu = mu + torch::exp(policy_->log_std) * torch::randn({n, act_dim_}, play_gen_);
    return nets::to_vector(mu.clamp(-1.0, 1.0));
  }

  std::string save_state() const override {
    torch::serialize::OutputArchive a;
    nets::write_header(a, "ppo", obs_dim_, act_dim_, num_envs_);
    nets::write_module(a, "policy", *policy_);
    nets::write_module(a, "value", *value_);
    nets::write_module(a, "norm", *norm_);
    nets::write_module(a, "value_norm", *value_norm_);
    nets::write_optimizer(a, "optimizer", adam_->optimizer());
    nets::write_generator(a, "gen", const_cast<at::Generator&>(gen_));
    nets::write_generator(a, "play_gen", const_cast<at::Generator&>(play_gen_));
    nets::write_f64(a, "lr", lr_);
    nets::write_i64(a, "iterations", iter_);
    nets::write_i64(a, "env_steps", steps_);
    nets::write_tensor(a, "obs", nets::to_tensor(obs_, num_envs_, obs_dim_));
    nets::write_bytes(a, "episode_stats", stats_.save());
    return nets::archive_bytes(a);
  }

  void load_state(const std::string& bytes) override {
    torch::serialize::InputArchive a;
    nets::load_archive(a, bytes, "ppo");
    const int n = nets::check_header(a, "ppo", obs_dim_, act_dim_);
    if (num_envs_ && n != num_envs_)
      throw std::runtime_error("ppo state has " + std::to_string(n) + " envs, the VecEnv has " +
                               std::to_string(num_envs_));
    nets::read_module(a, "policy", *policy_);
    nets::read_module(a, "value", *value_);
    nets::read_module(a, "norm", *norm_);
    nets::read_module(a, "value_norm", *value_norm_);
    nets::read_optimizer(a, "optimizer", adam_->optimizer());
    adam_->rebind();  // the reads above re-pointed the parameters and moments at the loaded tensors
    nets::read_generator(a, "gen", gen_);
    nets::read_generator(a, "play_gen", play_gen_);
    lr_ = nets::read_f64(a, "lr");
    nets::set_learning_rate(adam_->optimizer(), lr_);
    iter_ = nets::read_i64(a, "iterations");
    steps_ = nets::read_i64(a, "env_steps");
    num_envs_ = n;
    obs_ = nets::to_vector(nets::read_tensor(a, "obs"));
    stats_.load(nets::read_bytes(a, "episode_stats"));
  }

 private:
  torch::Tensor input(const torch::Tensor& raw) const { return cfg_.normalize_obs ? norm_->normalize(raw) : raw; }

  // Value head output <-> returns. With normalize_value the head predicts
  // (V - mean) / std of the running return statistics.
  torch::Tensor value_raw(const torch::Tensor& o) {
    auto v = value_->forward(o).squeeze(-1);
    if (!cfg_.normalize_value) return v;
    auto m = value_norm_->mean.to(torch::kFloat32), sd = (value_norm_->var + 1e-8).sqrt().to(torch::kFloat32);
    return v * sd + m;
  }
  torch::Tensor to_value_units(const torch::Tensor& raw) const {
    return cfg_.normalize_value ? value_norm_->normalize(raw.unsqueeze(-1)).squeeze(-1) : raw;
  }

  // Distributed: the backward pass from the loss gradients w.r.t. the policy means and the
  // values, then one all-reduce of the gradient buffer in place with `extras` after the
  // gradients. (One call, not the policy half in flight while the value half runs backward:
  // over TCP every byte costs this rank's core kernel time, ~0.65 ms per 1.2 MB, and two
  // calls cost ~40 % more than one; with a core per rank there is nothing to overlap with.)
  // Leaves every rank's average in the gradients and returns the rank-averaged extras.
  std::vector<float> backward_and_average(const torch::Tensor& mu, const torch::Tensor& d_mu, const torch::Tensor& v,
                                          const torch::Tensor& d_v, const std::vector<float>& extras);

  PpoConfig cfg_;
  double lr_;
  int experts_ = 0;
  bool kl_per_epoch_ = false;
  uint64_t seed_;
  Communicator* comm_ = nullptr;
  double comm_seconds_ = 0;  // time in all-reduces this iteration
  nets::GaussianPolicy policy_{nullptr};
  nets::Mlp value_{nullptr};
  nets::RunningNorm norm_{nullptr};
  nets::RunningNorm value_norm_{nullptr};  // running mean/var of returns (normalize_value)
  std::unique_ptr<nets::FlatAdam> adam_;  // policy then value parameters, flat
  at::Generator gen_, play_gen_;
};

IterationStats Ppo::iterate(env::VecEnv& env) {
  if (obs_.empty()) throw std::logic_error("ppo: iterate() before start()");
  check_env(env);
  int T = cfg_.rollout_steps;
  const int N = num_envs_;
  const auto t0 = Clock::now();
  stats_.begin_iteration();

  std::vector<torch::Tensor> obs_in(T), actions(T), logps(T), mus(T);
  std::vector<float> rewards(static_cast<size_t>(T) * N), values(static_cast<size_t>(T) * N),
      next_values(static_cast<size_t>(T) * N);
  std::vector<uint8_t> term(static_cast<size_t>(T) * N), ended(static_cast<size_t>(T) * N);
  torch::Tensor old_log_std;
  // Distributed: the normaliser before this rollout and the raw moments of this rank's
  // observations, merged over all ranks after collection.
  torch::Tensor norm_mean0, norm_var0, norm_count0, obs_sum, obs_sq;
  const bool preempt = comm_ && comm_->options().preempt_fraction > 0;
  const int preempt_ranks =
      preempt ? static_cast<int>(std::ceil(comm_->options().preempt_fraction * comm_->world_size())) : 0;
  const int preempt_min_steps =
      preempt ? std::max(1, static_cast<int>(std::ceil(comm_->options().preempt_min_fraction * T))) : T;
  {
    torch::NoGradGuard ng;
    CollectionThreads one_thread;
    if (comm_) {
      norm_mean0 = norm_->mean.clone();
      norm_var0 = norm_->var.clone();
      norm_count0 = norm_->count.clone();
      obs_sum = torch::zeros({obs_dim_}, torch::kFloat64);
      obs_sq = torch::zeros({obs_dim_}, torch::kFloat64);
    }
    old_log_std = policy_->log_std.detach().clone();
    const auto std_dev = torch::exp(old_log_std);
    for (int t = 0; t < T; ++t) {
      auto raw = nets::to_tensor(obs_, N, obs_dim_);
      if (cfg_.normalize_obs) norm_->update(raw);
      if (comm_) {
        auto rd = raw.to(torch::kFloat64);
        obs_sum += rd.sum(0);
        obs_sq += rd.pow(2).sum(0);
      }
      auto o = input(raw);
      auto mu = policy_->forward(o);
      auto a = mu + std_dev * torch::randn({N, act_dim_}, gen_);
      obs_in[t] = o;
      actions[t] = a;
      mus[t] = mu;
      logps[t] = policy_->log_prob(a, mu);
      auto v = value_raw(o).contiguous();
      std::copy(v.data_ptr<float>(), v.data_ptr<float>() + N, values.begin() + static_cast<size_t>(t) * N);

      env::VecStep s = env.step(nets::to_vector(a.clamp(-1.0, 1.0)));
      stats_.record(s);
      for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(t) * N + i;
        rewards[k] = s.reward[i];
        term[k] = s.terminated[i];
        ended[k] = s.terminated[i] || s.truncated[i];
      }
      // Bootstrap values for truncated steps from the last observation of the episode.
      std::vector<int> trunc_rows;
      for (int i = 0; i < N; ++i)
        if (s.truncated[i] && !s.terminated[i]) trunc_rows.push_back(i);
      if (!trunc_rows.empty()) {
        auto fin = nets::to_tensor(s.final_obs, N, obs_dim_);
        auto idx = torch::tensor(std::vector<int64_t>(trunc_rows.begin(), trunc_rows.end()), torch::kInt64);
        auto fv = value_raw(input(fin.index_select(0, idx))).contiguous();
        for (size_t j = 0; j < trunc_rows.size(); ++j)
          next_values[static_cast<size_t>(t) * N + trunc_rows[j]] = fv.data_ptr<float>()[j];
      }
      obs_ = std::move(s.obs);
      // DD-PPO preemption: enough ranks are done, this straggler stops here.
      if (preempt && t + 1 >= preempt_min_steps && t + 1 < T && comm_->arrived(iter_ + 1) >= preempt_ranks) {
        T = t + 1;
        break;
      }
    }
    if (T < cfg_.rollout_steps) {
      const size_t k = static_cast<size_t>(T) * N;
      obs_in.resize(T), actions.resize(T), logps.resize(T), mus.resize(T);
      rewards.resize(k), values.resize(k), next_values.resize(k), term.resize(k), ended.resize(k);
    }
    auto last_v = value_raw(input(nets::to_tensor(obs_, N, obs_dim_))).contiguous();
    for (int t = 0; t < T; ++t)
      for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(t) * N + i;
        if (ended[k]) continue;  // set above for truncations; unused for terminations
        next_values[k] = (t + 1 < T) ? values[k + N] : last_v.data_ptr<float>()[i];
      }
  }
  const double collect_s = seconds_since(t0);
  double wait_s = 0;
  comm_seconds_ = 0;
  if (comm_) {
    const auto tw = Clock::now();
    comm_->arrive(iter_ + 1);
    wait_s = seconds_since(tw);
  }

  std::vector<float> adv, ret;
  compute_gae(T, N, rewards, values, next_values, term, ended, cfg_.gamma, cfg_.gae_lambda, &adv, &ret);
  if (!comm_) {
    steps_ += static_cast<int64_t>(T) * N;
  } else {
    // One all-reduce: [obs sum (D), obs sum of squares (D), return sum, return sum of squares, rows].
    torch::NoGradGuard ng;
    std::vector<double> m(static_cast<size_t>(2 * obs_dim_ + 3), 0.0);
    auto os = obs_sum.contiguous(), oq = obs_sq.contiguous();
    std::copy(os.data_ptr<double>(), os.data_ptr<double>() + obs_dim_, m.begin());
    std::copy(oq.data_ptr<double>(), oq.data_ptr<double>() + obs_dim_, m.begin() + obs_dim_);
    for (float r : ret) {
      m[2 * obs_dim_] += r;
      m[2 * obs_dim_ + 1] += static_cast<double>(r) * r;
    }
    m[2 * obs_dim_ + 2] = static_cast<double>(T) * N;
    const auto tc = Clock::now();
    comm_->allreduce_sum(m.data(), m.size(), "observation and return moments");
    comm_seconds_ += seconds_since(tc);
    const double rows = m[2 * obs_dim_ + 2];
    steps_ += static_cast<int64_t>(rows);
    auto mean = torch::from_blob(m.data(), {obs_dim_}, torch::kFloat64) / rows;
    auto var = (torch::from_blob(m.data() + obs_dim_, {obs_dim_}, torch::kFloat64) / rows - mean.pow(2)).clamp_min(0.0);
    if (cfg_.normalize_obs) {
      norm_->mean.copy_(norm_mean0);
      norm_->var.copy_(norm_var0);
      norm_->count.copy_(norm_count0);
      norm_->update_moments(mean, var, rows);
    }
    if (cfg_.normalize_value) {
      const double rm = m[2 * obs_dim_] / rows, rv = std::max(0.0, m[2 * obs_dim_ + 1] / rows - rm * rm);
      value_norm_->update_moments(torch::full({1}, rm, torch::kFloat64), torch::full({1}, rv, torch::kFloat64), rows);
    }
  }

  // ---- update ----
  const auto t1 = Clock::now();
  const int64_t B = static_cast<int64_t>(T) * N;
  auto O = torch::cat(obs_in, 0), A = torch::cat(actions, 0), LP = torch::cat(logps, 0), MU = torch::cat(mus, 0);
  auto ADV = nets::to_tensor(adv, B, 1).squeeze(-1);
  torch::Tensor V, RET;
  {
    // Old values and targets in the units the value head learns in (stats updated with these returns).
    torch::NoGradGuard ng;
    auto ret_raw = nets::to_tensor(ret, B, 1);
    if (cfg_.normalize_value && !comm_) value_norm_->update(ret_raw);
    V = to_value_units(nets::to_tensor(values, B, 1).squeeze(-1));
    RET = to_value_units(ret_raw.squeeze(-1));
  }
  const int64_t mb = std::max<int64_t>(1, B / cfg_.minibatches);
  const PpoLossSettings loss_settings{cfg_.clip, cfg_.clip_value, cfg_.value_coef, cfg_.entropy_coef,
                                      cfg_.normalize_advantages};
  double sum_pg = 0, sum_vl = 0, sum_kl = 0, sum_clipfrac = 0, sum_ent = 0, sum_lr = 0;
  int updates = 0;
  // Per minibatch (rsl_rl) the rule reads the KL from the rollout policy, which only grows through
  // an update: early minibatches (KL ~ 0) raise the rate x1.5 each, late ones divide it down, so
  // a narrow, wide policy (the G1 tracker: std e^-2, 12 experts of [512, 256, 128]) ends every
  // update at lr_min while the update itself ran ~50x faster (test AdaptiveLr.*). Per epoch
  // (rl_games' standard schedule) the rate carries over and settles where an epoch's KL is in band.
  const bool per_epoch = kl_per_epoch_;
  for (int e = 0; e < cfg_.epochs; ++e) {
    double epoch_kl = 0;
    int epoch_n = 0;
    auto perm = torch::randperm(B, gen_, torch::TensorOptions().dtype(torch::kInt64));
    for (int m = 0; m < cfg_.minibatches; ++m) {
      int64_t lo = m * mb, hi = (m + 1 == cfg_.minibatches) ? B : std::min(B, lo + mb);
      // Every rank runs the same number of all-reduces: a (preempted) short rollout reuses
      // its last sample rather than skipping a minibatch.
      if (hi <= lo && comm_) lo = B - 1, hi = B;
      if (hi <= lo) continue;
      auto idx = perm.slice(0, lo, hi);
      auto o = O.index_select(0, idx), a = A.index_select(0, idx), old_lp = LP.index_select(0, idx),
           old_mu = MU.index_select(0, idx), old_v = V.index_select(0, idx), ad = ADV.index_select(0, idx),
           rt = RET.index_select(0, idx);

      // The networks through autograd; the loss and its gradient w.r.t. their outputs in one
      // pass (ppo_loss), then backward from those gradients.
      auto mu = policy_->forward(o);
      auto v = value_->forward(o);  // [rows, 1]
      const int64_t rows = hi - lo;
      auto mu_c = mu.detach().contiguous();
      auto v_c = v.detach().contiguous();
      auto d_mu = torch::empty({rows, act_dim_}), d_v = torch::empty({rows, 1});
      std::vector<float> d_log_std(act_dim_);
      PpoLossInputs in;
      in.rows = rows;
      in.act_dim = act_dim_;
      in.mu = mu_c.data_ptr<float>();
      in.log_std = policy_->log_std.data_ptr<float>();
      in.action = a.data_ptr<float>();
      in.old_logp = old_lp.data_ptr<float>();
      in.old_mu = old_mu.data_ptr<float>();
      in.advantage = ad.data_ptr<float>();
      in.value = v_c.data_ptr<float>();
      in.old_value = old_v.data_ptr<float>();
      in.ret = rt.data_ptr<float>();
      const PpoLossTerms terms = ppo_loss(in, loss_settings, d_mu.data_ptr<float>(), d_log_std.data(), d_v.data_ptr<float>());
      adam_->zero_grad();
      // log_std is not in mu's graph: its gradient goes straight into its slot.
      std::copy(d_log_std.begin(), d_log_std.end(), policy_->log_std.grad().data_ptr<float>());
      std::vector<double> msq = terms.mean_sq_mu_change;
      double pg = terms.policy_loss, vl = terms.value_loss, clip_fraction = terms.clip_fraction;
      if (comm_) {
        // Averaged over ranks in the gradients' buffer: the KL's per-dimension mean squared
        // change of the means and the logged loss terms.
        std::vector<float> extras(msq.begin(), msq.end());
        extras.push_back(static_cast<float>(pg));
        extras.push_back(static_cast<float>(vl));
        extras.push_back(static_cast<float>(clip_fraction));
        const std::vector<float> avg = backward_and_average(mu, d_mu, v, d_v, extras);
        msq.assign(avg.begin(), avg.begin() + act_dim_);
        pg = avg[act_dim_], vl = avg[act_dim_ + 1], clip_fraction = avg[act_dim_ + 2];
      } else {
        torch::autograd::backward({mu, v}, {d_mu, d_v});
      }
      sum_lr += lr_;
      adam_->step(cfg_.max_grad_norm);

      // KL(old || new) of the diagonal Gaussians over this minibatch (every rank's, distributed).
      const double kl = ppo_kl(old_log_std.data_ptr<float>(), policy_->log_std.data_ptr<float>(), msq);
      sum_clipfrac += clip_fraction;
      if (cfg_.adaptive_lr && !per_epoch) {
        lr_ = adapt_learning_rate(lr_, kl, cfg_.kl_threshold, cfg_.lr_min, cfg_.lr_max);
        nets::set_learning_rate(adam_->optimizer(), lr_);
      }
      epoch_kl += kl, ++epoch_n;
      sum_pg += pg;
      sum_vl += vl;
      sum_ent += terms.entropy;
      sum_kl += kl;
      ++updates;
    }
    if (cfg_.adaptive_lr && per_epoch && epoch_n > 0) {
      lr_ = adapt_learning_rate(lr_, epoch_kl / epoch_n, cfg_.kl_threshold, cfg_.lr_min, cfg_.lr_max);
      nets::set_learning_rate(adam_->optimizer(), lr_);
    }
  }
  ++iter_;
  // The KL of the whole update (rollout policy -> the policy now), over the rollout's states.
  double kl_update = 0;
  {
    torch::NoGradGuard ng;
    auto mu = policy_->forward(O);
    auto ls = policy_->log_std;
    kl_update = ((ls - old_log_std) + (torch::exp(2.0 * old_log_std) + (MU - mu).pow(2)) / (2.0 * torch::exp(2.0 * ls)) - 0.5)
                    .sum(-1)
                    .mean()
                    .item<double>();
  }

  const double u = updates ? updates : 1;
  std::vector<std::pair<std::string, double>> diag = {{"policy_loss", sum_pg / u},
                          {"value_loss", sum_vl / u},
                          {"entropy", sum_ent / u},
                          {"kl", sum_kl / u},
                          {"clip_fraction", sum_clipfrac / u},
                          {"kl_update", kl_update},
                          {"lr", lr_},
                          {"lr_mean", sum_lr / u},
                          {"action_std", torch::exp(policy_->log_std).mean().item<double>()}};
  if (comm_) {
    // Where a distributed iteration's time went: waiting for the other ranks' rollouts, the
    // all-reduces (inside the update time), and this rank's rollout length (preemption).
    diag.emplace_back("arrive_wait_seconds", wait_s);
    diag.emplace_back("allreduce_seconds", comm_seconds_);
    diag.emplace_back("rollout_steps", T);
  }
  return iteration_stats(std::move(diag), collect_s, seconds_since(t1));
}

std::vector<float> Ppo::backward_and_average(const torch::Tensor& mu, const torch::Tensor& d_mu, const torch::Tensor& v,
                                             const torch::Tensor& d_v, const std::vector<float>& extras) {
  torch::autograd::backward({mu, v}, {d_mu, d_v});
  torch::Tensor& flat = adam_->grad_buffer();  // [policy grads | value grads | extras]
  float* data = flat.data_ptr<float>();
  const int64_t n = adam_->numel();
  std::copy(extras.begin(), extras.end(), data + n);
  const auto tc = Clock::now();
  comm_->allreduce_sum(data, static_cast<size_t>(n) + extras.size(), "gradient");
  comm_seconds_ += seconds_since(tc);
  torch::NoGradGuard ng;
  flat.div_(static_cast<double>(comm_->world_size()));
  return std::vector<float>(data + n, data + n + extras.size());
}

}  // namespace

std::unique_ptr<Algorithm> make_ppo(const PpoConfig& config, int obs_dim, int act_dim, uint64_t seed, int experts,
                                    bool kl_per_epoch) {
  return std::make_unique<Ppo>(config, obs_dim, act_dim, seed, experts, kl_per_epoch);
}

}  // namespace grove::learn
