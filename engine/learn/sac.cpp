// SAC: tanh-squashed Gaussian actor, twin Q critics with polyak-averaged targets,
// automatic temperature toward a target entropy (-act_dim by default), replay.
// Truncated steps are stored as non-terminal with s' = final_obs (bootstrapped).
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

class Sac final : public AlgorithmBase {
 public:
  Sac(const SacConfig& c, int obs_dim, int act_dim, uint64_t seed)
      : AlgorithmBase("sac", obs_dim, act_dim), cfg_(c), replay_(c.replay_capacity, obs_dim, act_dim),
        rng_(seed ^ 0x5ac5ac5ac5ac5acull) {
    {
      nets::InitGuard guard(seed);
      actor_ = nets::Mlp(obs_dim, c.net.hidden, 2 * act_dim, c.net.activation);
      q1_ = nets::Mlp(obs_dim + act_dim, c.net.hidden, 1, c.net.activation);
      q2_ = nets::Mlp(obs_dim + act_dim, c.net.hidden, 1, c.net.activation);
      q1_target_ = nets::Mlp(obs_dim + act_dim, c.net.hidden, 1, c.net.activation);
      q2_target_ = nets::Mlp(obs_dim + act_dim, c.net.hidden, 1, c.net.activation);
      norm_ = nets::RunningNorm(obs_dim, c.obs_clip);
    }
    nets::hard_update(*q1_target_, *q1_);
    nets::hard_update(*q2_target_, *q2_);
    for (auto& p : q1_target_->parameters()) p.set_requires_grad(false);
    for (auto& p : q2_target_->parameters()) p.set_requires_grad(false);
    log_alpha_ = torch::full({1}, std::log(c.init_alpha), torch::requires_grad());
    target_entropy_ = c.target_entropy != 0.0 ? c.target_entropy : -static_cast<double>(act_dim);
    actor_opt_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(c.actor_lr));
    std::vector<torch::Tensor> qp = q1_->parameters();
    for (auto& p : q2_->parameters()) qp.push_back(p);
    critic_opt_ = std::make_unique<torch::optim::Adam>(qp, torch::optim::AdamOptions(c.critic_lr));
    alpha_opt_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                      torch::optim::AdamOptions(c.alpha_lr));
    gen_ = at::make_generator<at::CPUGeneratorImpl>(seed * 2654435761ull + 11);
    play_gen_ = at::make_generator<at::CPUGeneratorImpl>(seed * 2654435761ull + 12);
  }

  std::string name() const override { return "sac"; }
  KeyValues config_kv() const override { return to_kv(cfg_); }


  IterationStats iterate(env::VecEnv& env) override;

  std::vector<float> act(const std::vector<float>& obs, int n, bool deterministic) override {
    torch::NoGradGuard ng;
    auto o = input(nets::to_tensor(obs, n, obs_dim_));
    torch::Tensor a, lp;
    sample(o, deterministic, play_gen_, &a, &lp);
    return nets::to_vector(a);
  }

  std::string save_state() const override {
    torch::serialize::OutputArchive a;
    nets::write_header(a, "sac", obs_dim_, act_dim_, num_envs_);
    nets::write_module(a, "actor", *actor_);
    nets::write_module(a, "q1", *q1_);
    nets::write_module(a, "q2", *q2_);
    nets::write_module(a, "q1_target", *q1_target_);
    nets::write_module(a, "q2_target", *q2_target_);
    nets::write_module(a, "norm", *norm_);
    nets::write_tensor(a, "log_alpha", log_alpha_);
    nets::write_optimizer(a, "actor_opt", *actor_opt_);
    nets::write_optimizer(a, "critic_opt", *critic_opt_);
    nets::write_optimizer(a, "alpha_opt", *alpha_opt_);
    nets::write_generator(a, "gen", const_cast<at::Generator&>(gen_));
    nets::write_generator(a, "play_gen", const_cast<at::Generator&>(play_gen_));
    nets::write_bytes(a, "rng", nets::rng_state(rng_));
    nets::write_i64(a, "iterations", iter_);
    nets::write_i64(a, "env_steps", steps_);
    nets::write_i64(a, "grad_steps", grad_steps_);
    nets::write_tensor(a, "obs", nets::to_tensor(obs_, num_envs_, obs_dim_));
    nets::write_bytes(a, "episode_stats", stats_.save());
    nets::write_bytes(a, "replay", cfg_.checkpoint_replay ? replay_.save() : std::string());
    return nets::archive_bytes(a);
  }

  void load_state(const std::string& bytes) override {
    torch::serialize::InputArchive a;
    nets::load_archive(a, bytes, "sac");
    const int n = nets::check_header(a, "sac", obs_dim_, act_dim_);
    if (num_envs_ && n != num_envs_) throw std::runtime_error("sac state has another number of envs");
    nets::read_module(a, "actor", *actor_);
    nets::read_module(a, "q1", *q1_);
    nets::read_module(a, "q2", *q2_);
    nets::read_module(a, "q1_target", *q1_target_);
    nets::read_module(a, "q2_target", *q2_target_);
    nets::read_module(a, "norm", *norm_);
    {
      torch::NoGradGuard ng;
      log_alpha_.copy_(nets::read_tensor(a, "log_alpha"));
    }
    nets::read_optimizer(a, "actor_opt", *actor_opt_);
    nets::read_optimizer(a, "critic_opt", *critic_opt_);
    nets::read_optimizer(a, "alpha_opt", *alpha_opt_);
    nets::read_generator(a, "gen", gen_);
    nets::read_generator(a, "play_gen", play_gen_);
    nets::set_rng_state(rng_, nets::read_bytes(a, "rng"));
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
  torch::Tensor input(const torch::Tensor& raw) const { return cfg_.normalize_obs ? norm_->normalize(raw) : raw; }

  // Tanh-squashed Gaussian: u ~ N(mu, std), a = tanh(u),
  // log pi(a) = log N(u) - sum log(1 - tanh(u)^2 + 1e-6).
  void sample(const torch::Tensor& o, bool deterministic, at::Generator& g, torch::Tensor* a,
              torch::Tensor* logp) {
    auto out = actor_->forward(o);
    auto chunks = out.chunk(2, -1);
    auto mu = chunks[0], log_std = chunks[1].clamp(-5.0, 2.0);
    if (deterministic) {
      *a = torch::tanh(mu);
      *logp = torch::zeros({o.size(0)});
      return;
    }
    auto std_dev = torch::exp(log_std);
    auto eps = torch::randn(mu.sizes(), g);
    auto u = mu + std_dev * eps;
    *a = torch::tanh(u);
    auto lp = (-0.5 * eps.pow(2) - log_std - 0.5 * std::log(2.0 * M_PI)).sum(-1);
    *logp = lp - torch::log(1.0 - a->pow(2) + 1e-6).sum(-1);
  }

  torch::Tensor q(nets::Mlp& net, const torch::Tensor& o, const torch::Tensor& a) {
    return net->forward(torch::cat({o, a}, -1)).squeeze(-1);
  }

  SacConfig cfg_;
  nets::Mlp actor_{nullptr}, q1_{nullptr}, q2_{nullptr}, q1_target_{nullptr}, q2_target_{nullptr};
  nets::RunningNorm norm_{nullptr};
  torch::Tensor log_alpha_;
  double target_entropy_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_, alpha_opt_;
  at::Generator gen_, play_gen_;
  ReplayBuffer replay_;
  std::mt19937_64 rng_;
  int64_t grad_steps_ = 0;
};

IterationStats Sac::iterate(env::VecEnv& env) {
  if (obs_.empty()) throw std::logic_error("sac: iterate() before start()");
  const int N = num_envs_;
  const auto t0 = Clock::now();
  stats_.begin_iteration();
  {
    CollectionThreads one_thread;
    for (int t = 0; t < cfg_.steps_per_iteration; ++t) {
      std::vector<float> act;
      {
        torch::NoGradGuard ng;
        auto raw = nets::to_tensor(obs_, N, obs_dim_);
        if (cfg_.normalize_obs) norm_->update(raw);
        if (steps_ < cfg_.warmup_steps) {
          act = nets::to_vector(torch::rand({N, act_dim_}, gen_) * 2.0 - 1.0);
        } else {
          torch::Tensor a, lp;
          sample(input(raw), false, gen_, &a, &lp);
          act = nets::to_vector(a);
        }
      }
      env::VecStep s = env.step(act);
      stats_.record(s);
      for (int i = 0; i < N; ++i) {
        const bool done = s.terminated[i] || s.truncated[i];
        const float* next = done ? &s.final_obs[static_cast<size_t>(i) * obs_dim_] : &s.obs[static_cast<size_t>(i) * obs_dim_];
        replay_.add(&obs_[static_cast<size_t>(i) * obs_dim_], &act[static_cast<size_t>(i) * act_dim_], s.reward[i], next,
                    s.terminated[i]);
      }
      obs_ = std::move(s.obs);
      steps_ += N;
    }
  }
  const double collect_s = seconds_since(t0);

  const auto t1 = Clock::now();
  double sum_q = 0, sum_pi = 0, sum_alpha_loss = 0, sum_ent = 0;
  int updates = 0;
  ReplayBuffer::Batch b;
  if (steps_ >= cfg_.warmup_steps && replay_.size() >= cfg_.batch_size) {
    for (int u = 0; u < cfg_.updates_per_iteration; ++u) {
      replay_.sample(cfg_.batch_size, rng_, &b);
      const int B = b.n;
      auto o = input(nets::to_tensor(b.obs, B, obs_dim_)), o2 = input(nets::to_tensor(b.next_obs, B, obs_dim_));
      auto a = nets::to_tensor(b.act, B, act_dim_);
      auto r = nets::to_tensor(b.reward, B, 1).squeeze(-1), d = nets::to_tensor(b.terminal, B, 1).squeeze(-1);
      const auto alpha = log_alpha_.exp().detach();

      torch::Tensor y;
      {
        torch::NoGradGuard ng;
        torch::Tensor a2, lp2;
        sample(o2, false, gen_, &a2, &lp2);
        auto qt = torch::min(q(q1_target_, o2, a2), q(q2_target_, o2, a2)) - alpha * lp2;
        y = r + cfg_.gamma * (1.0 - d) * qt;
      }
      auto q_loss = (q(q1_, o, a) - y).pow(2).mean() + (q(q2_, o, a) - y).pow(2).mean();
      critic_opt_->zero_grad();
      q_loss.backward();
      critic_opt_->step();

      torch::Tensor an, lpn;
      sample(o, false, gen_, &an, &lpn);
      auto qn = torch::min(q(q1_, o, an), q(q2_, o, an));
      auto pi_loss = (alpha * lpn - qn).mean();
      actor_opt_->zero_grad();
      pi_loss.backward();
      actor_opt_->step();

      double a_loss = 0;
      if (cfg_.auto_alpha) {
        auto alpha_loss = -(log_alpha_ * (lpn.detach() + target_entropy_)).mean();
        alpha_opt_->zero_grad();
        alpha_loss.backward();
        alpha_opt_->step();
        a_loss = alpha_loss.item<double>();
      }
      nets::soft_update(*q1_target_, *q1_, cfg_.tau);
      nets::soft_update(*q2_target_, *q2_, cfg_.tau);
      ++grad_steps_;
      sum_q += q_loss.item<double>();
      sum_pi += pi_loss.item<double>();
      sum_alpha_loss += a_loss;
      sum_ent += -lpn.mean().item<double>();
      ++updates;
    }
  }
  ++iter_;
  const double u = updates ? updates : 1;
  return iteration_stats({{"q_loss", sum_q / u},
                          {"policy_loss", sum_pi / u},
                          {"alpha_loss", sum_alpha_loss / u},
                          {"entropy", sum_ent / u},
                          {"alpha", log_alpha_.exp().item<double>()},
                          {"replay_size", static_cast<double>(replay_.size())},
                          {"gradient_steps", static_cast<double>(grad_steps_)}},
                         collect_s, seconds_since(t1));
}

}  // namespace

std::unique_ptr<Algorithm> make_sac(const SacConfig& config, int obs_dim, int act_dim, uint64_t seed) {
  return std::make_unique<Sac>(config, obs_dim, act_dim, seed);
}

}  // namespace grove::learn
