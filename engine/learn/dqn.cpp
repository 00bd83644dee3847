// DQN of seed 001 III/IV: a factorised discrete action space (each joint picks
// one of `bins` values evenly spaced in [-1, 1], argmax per joint), a Q-network
// with two 512 ReLU layers and act_dim * bins outputs, replay (200,000),
// epsilon-greedy with epsilon decaying exponentially from 1.0 to 0.1, a target
// network synchronised every K gradient steps, Adam and an MSE loss.
//
// Factorised target (per joint j): y_j = r + gamma (1 - terminal) max_b Q'(s')[j, b];
// the loss is the mean over joints and batch of (Q(s)[j, a_j] - y_j)^2.
#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/env/vec_env.h"
#include "engine/learn/algorithm_base.h"
#include "engine/learn/algorithms_internal.h"
#include "engine/learn/episode_stats.h"
#include "engine/learn/networks.h"
#include "engine/learn/replay_buffer.h"

namespace grove::learn {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

class Dqn final : public AlgorithmBase {
 public:
  Dqn(const DqnConfig& c, int obs_dim, int act_dim, uint64_t seed)
      : AlgorithmBase("dqn", obs_dim, act_dim), cfg_(c), replay_(c.replay_capacity, obs_dim, act_dim),
        rng_(seed ^ 0xd0d0d0d0d0d0d0d0ull), play_rng_(seed ^ 0x1234567890abcdefull) {
    {
      nets::InitGuard guard(seed);
      q_ = nets::Mlp(obs_dim, c.net.hidden, act_dim * c.bins, c.net.activation);
      target_ = nets::Mlp(obs_dim, c.net.hidden, act_dim * c.bins, c.net.activation);
    }
    nets::hard_update(*target_, *q_);
    for (auto& p : target_->parameters()) p.set_requires_grad(false);
    opt_ = std::make_unique<torch::optim::Adam>(q_->parameters(), torch::optim::AdamOptions(c.learning_rate));
  }

  std::string name() const override { return "dqn"; }
  KeyValues config_kv() const override { return to_kv(cfg_); }


  IterationStats iterate(env::VecEnv& env) override;

  std::vector<float> act(const std::vector<float>& obs, int n, bool deterministic) override {
    std::vector<int> bins = choose(obs, n, deterministic ? 0.0 : cfg_.epsilon_end, play_rng_);
    std::vector<float> a(bins.size());
    for (size_t k = 0; k < bins.size(); ++k) a[k] = bin_value(bins[k]);
    return a;
  }

  double epsilon() const {
    return cfg_.epsilon_end + (cfg_.epsilon_start - cfg_.epsilon_end) *
                                  std::exp(-static_cast<double>(steps_) / std::max(1.0, cfg_.epsilon_decay_steps));
  }

  std::string save_state() const override {
    torch::serialize::OutputArchive a;
    nets::write_header(a, "dqn", obs_dim_, act_dim_, num_envs_);
    nets::write_i64(a, "bins", cfg_.bins);
    nets::write_module(a, "q", *q_);
    nets::write_module(a, "target", *target_);
    nets::write_optimizer(a, "optimizer", *opt_);
    nets::write_bytes(a, "rng", nets::rng_state(rng_));
    nets::write_bytes(a, "play_rng", nets::rng_state(play_rng_));
    nets::write_i64(a, "iterations", iter_);
    nets::write_i64(a, "env_steps", steps_);  // the epsilon schedule state
    nets::write_i64(a, "grad_steps", grad_steps_);
    nets::write_tensor(a, "obs", nets::to_tensor(obs_, num_envs_, obs_dim_));
    nets::write_bytes(a, "episode_stats", stats_.save());
    nets::write_bytes(a, "replay", cfg_.checkpoint_replay ? replay_.save() : std::string());
    return nets::archive_bytes(a);
  }

  void load_state(const std::string& bytes) override {
    torch::serialize::InputArchive a;
    nets::load_archive(a, bytes, "dqn");
    const int n = nets::check_header(a, "dqn", obs_dim_, act_dim_);
    if (num_envs_ && n != num_envs_) throw std::runtime_error("dqn state has another number of envs");
    if (nets::read_i64(a, "bins") != cfg_.bins) throw std::runtime_error("dqn state has another number of bins");
    nets::read_module(a, "q", *q_);
    nets::read_module(a, "target", *target_);
    nets::read_optimizer(a, "optimizer", *opt_);
    nets::set_rng_state(rng_, nets::read_bytes(a, "rng"));
    nets::set_rng_state(play_rng_, nets::read_bytes(a, "play_rng"));
    iter_ = nets::read_i64(a, "iterations");
    steps_ = nets::read_i64(a, "env_steps");
    grad_steps_ = nets::read_i64(a, "grad_steps");
    num_envs_ = n;
    obs_ = nets::to_vector(nets::read_tensor(a, "obs"));
    stats_.load(nets::read_bytes(a, "episode_stats"));
    const std::string replay = nets::read_bytes(a, "replay");
    if (!replay.empty()) replay_.load(replay);
  }

 private:
  float bin_value(int b) const { return -1.0f + 2.0f * static_cast<float>(b) / static_cast<float>(cfg_.bins - 1); }

  // Per env: with probability eps every joint takes a uniformly random bin,
  // otherwise argmax per joint of Q(s) reshaped [act_dim, bins].
  std::vector<int> choose(const std::vector<float>& obs, int n, double eps, std::mt19937_64& rng) {
    std::vector<int> out(static_cast<size_t>(n) * act_dim_);
    torch::Tensor greedy;
    {
      torch::NoGradGuard ng;
      greedy = q_->forward(nets::to_tensor(obs, n, obs_dim_)).view({n, act_dim_, cfg_.bins}).argmax(-1).contiguous();
    }
    const int64_t* g = greedy.data_ptr<int64_t>();
    for (int i = 0; i < n; ++i) {
      const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
      const bool explore = u < eps;
      for (int j = 0; j < act_dim_; ++j) {
        const size_t k = static_cast<size_t>(i) * act_dim_ + j;
        out[k] = explore ? static_cast<int>(rng() % static_cast<uint64_t>(cfg_.bins)) : static_cast<int>(g[k]);
      }
    }
    return out;
  }

  DqnConfig cfg_;
  nets::Mlp q_{nullptr}, target_{nullptr};
  std::unique_ptr<torch::optim::Adam> opt_;
  ReplayBuffer replay_;
  std::mt19937_64 rng_, play_rng_;
  int64_t grad_steps_ = 0;
};

IterationStats Dqn::iterate(env::VecEnv& env) {
  if (obs_.empty()) throw std::logic_error("dqn: iterate() before start()");
  const int N = num_envs_;
  const auto t0 = Clock::now();
  stats_.begin_iteration();
  {
    CollectionThreads one_thread;
    for (int t = 0; t < cfg_.steps_per_iteration; ++t) {
      std::vector<int> bins = choose(obs_, N, epsilon(), rng_);
      std::vector<float> act(bins.size()), act_idx(bins.size());
      for (size_t k = 0; k < bins.size(); ++k) {
        act[k] = bin_value(bins[k]);
        act_idx[k] = static_cast<float>(bins[k]);
      }
      env::VecStep s = env.step(act);
      stats_.record(s);
      for (int i = 0; i < N; ++i) {
        const bool done = s.terminated[i] || s.truncated[i];
        const float* next = done ? &s.final_obs[static_cast<size_t>(i) * obs_dim_] : &s.obs[static_cast<size_t>(i) * obs_dim_];
        replay_.add(&obs_[static_cast<size_t>(i) * obs_dim_], &act_idx[static_cast<size_t>(i) * act_dim_], s.reward[i],
                    next, s.terminated[i]);
      }
      obs_ = std::move(s.obs);
      steps_ += N;
    }
  }
  const double collect_s = seconds_since(t0);

  const auto t1 = Clock::now();
  double sum_loss = 0, sum_q = 0;
  int updates = 0;
  ReplayBuffer::Batch b;
  if (steps_ >= cfg_.warmup_steps && replay_.size() >= cfg_.batch_size) {
    for (int u = 0; u < cfg_.updates_per_iteration; ++u) {
      replay_.sample(cfg_.batch_size, rng_, &b);
      const int B = b.n;
      auto o = nets::to_tensor(b.obs, B, obs_dim_), o2 = nets::to_tensor(b.next_obs, B, obs_dim_);
      auto a = nets::to_tensor(b.act, B, act_dim_).to(torch::kInt64).unsqueeze(-1);  // [B, J, 1]
      auto r = nets::to_tensor(b.reward, B, 1), d = nets::to_tensor(b.terminal, B, 1);  // [B, 1]
      torch::Tensor y;
      {
        torch::NoGradGuard ng;
        auto qn = target_->forward(o2).view({B, act_dim_, cfg_.bins});
        torch::Tensor next_q;
        if (cfg_.double_dqn) {
          auto an = q_->forward(o2).view({B, act_dim_, cfg_.bins}).argmax(-1, true);
          next_q = qn.gather(-1, an).squeeze(-1);
        } else {
          next_q = std::get<0>(qn.max(-1));
        }
        y = r + cfg_.gamma * (1.0 - d) * next_q;  // [B, J]
      }
      auto q_sa = q_->forward(o).view({B, act_dim_, cfg_.bins}).gather(-1, a).squeeze(-1);
      auto loss = torch::mse_loss(q_sa, y);
      opt_->zero_grad();
      loss.backward();
      if (cfg_.max_grad_norm > 0) torch::nn::utils::clip_grad_norm_(q_->parameters(), cfg_.max_grad_norm);
      opt_->step();
      ++grad_steps_;
      if (grad_steps_ % cfg_.target_sync_steps == 0) nets::hard_update(*target_, *q_);
      sum_loss += loss.item<double>();
      sum_q += q_sa.mean().item<double>();
      ++updates;
    }
  }
  ++iter_;
  const double u = updates ? updates : 1;
  return iteration_stats({{"q_loss", sum_loss / u},
                          {"q_mean", sum_q / u},
                          {"epsilon", epsilon()},
                          {"replay_size", static_cast<double>(replay_.size())},
                          {"gradient_steps", static_cast<double>(grad_steps_)}},
                         collect_s, seconds_since(t1));
}

}  // namespace

std::unique_ptr<Algorithm> make_dqn(const DqnConfig& config, int obs_dim, int act_dim, uint64_t seed) {
  return std::make_unique<Dqn>(config, obs_dim, act_dim, seed);
}

}  // namespace grove::learn
