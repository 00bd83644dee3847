#include "engine/learn/algorithm.h"

#include <stdexcept>

#include "engine/learn/algorithms_internal.h"

namespace grove::learn {
namespace {

void check_net(const NetworkConfig& net) {
  if (net.activation != "elu" && net.activation != "relu" && net.activation != "tanh")
    throw std::invalid_argument("net.activation: '" + net.activation + "' is not one of elu, relu, tanh");
  if (net.hidden.empty()) throw std::invalid_argument("net.hidden: at least one hidden layer is needed");
}

template <class C>
C parse(const KeyValues& kv, const std::string& name) {
  C c;
  std::string err;
  if (!from_kv(c, kv, &err)) throw std::invalid_argument(name + " config:\n" + err);
  check_net(c.net);
  return c;
}

}  // namespace

std::vector<std::string> algorithm_names() { return {"ppo", "sac", "dqn"}; }

std::unique_ptr<Algorithm> make_algorithm(const std::string& name, const KeyValues& config, int obs_dim,
                                          int act_dim, uint64_t seed) {
  if (obs_dim <= 0 || act_dim <= 0) throw std::invalid_argument("make_algorithm: obs_dim and act_dim must be positive");
  if (name == "ppo" || name == "ppo_moe") {
    // ppo_moe: PPO whose policy mean is a mixture of experts (seed 002 Table 6), the count in
    // "net.experts" (the only key beyond PpoConfig's).
    KeyValues kv = config;
    int experts = 0;
    bool kl_per_epoch = false;
    if (auto it = kv.find("kl_schedule"); it != kv.end()) {
      if (it->second != "minibatch" && it->second != "epoch")
        throw std::invalid_argument("ppo config: kl_schedule '" + it->second + "' is not one of minibatch, epoch");
      kl_per_epoch = it->second == "epoch";
      kv.erase(it);
    }
    if (name == "ppo_moe") {
      auto it = kv.find("net.experts");
      if (it == kv.end()) throw std::invalid_argument("ppo_moe config: net.experts is missing");
      try {
        size_t used = 0;
        experts = std::stoi(it->second, &used);
        if (used != it->second.size()) throw std::invalid_argument("trailing characters");
      } catch (const std::exception&) {
        throw std::invalid_argument("ppo_moe config: net.experts '" + it->second + "' is not an integer");
      }
      if (experts < 1 || experts > 64) throw std::invalid_argument("ppo_moe config: net.experts must be in 1..64");
      kv.erase(it);
    }
    auto c = parse<PpoConfig>(kv, name);
    if (c.rollout_steps <= 0 || c.epochs <= 0 || c.minibatches <= 0)
      throw std::invalid_argument("ppo config: rollout_steps, epochs and minibatches must be positive");

    return make_ppo(c, obs_dim, act_dim, seed, experts, kl_per_epoch);
  }
  if (name == "sac") {
    auto c = parse<SacConfig>(config, name);
    if (c.replay_capacity <= 0 || c.batch_size <= 0 || c.steps_per_iteration <= 0)
      throw std::invalid_argument("sac config: replay_capacity, batch_size and steps_per_iteration must be positive");
    return make_sac(c, obs_dim, act_dim, seed);
  }
  if (name == "dqn") {
    auto c = parse<DqnConfig>(config, name);
    if (c.bins < 2) throw std::invalid_argument("dqn config: bins must be >= 2");
    if (c.replay_capacity <= 0 || c.batch_size <= 0 || c.steps_per_iteration <= 0 || c.target_sync_steps <= 0)
      throw std::invalid_argument(
          "dqn config: replay_capacity, batch_size, steps_per_iteration and target_sync_steps must be positive");
    return make_dqn(c, obs_dim, act_dim, seed);
  }
  throw std::invalid_argument("unknown algorithm '" + name + "' (ppo, sac, dqn)");
}

}  // namespace grove::learn
