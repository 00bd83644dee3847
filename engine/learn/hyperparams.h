// Hyperparameters of the learning algorithms, with their defaults in one place.
//
// Defaults follow seed 000 Table A3 / E.4 (PPO: gamma 0.99, GAE lambda 0.95, clip
// 0.2, KL threshold 0.008, elu MLPs) and seed 001 III (DQN: two 512 ReLU layers,
// 5 bins per joint, replay 200,000, epsilon 1.0 -> 0.1 exponentially).
//
// Every struct describes its fields once in `template <class V> void visit(V& v)`
// with `v.field(key, value, doc)` and `v.section("net", net)` — the convention of
// engine/project/config_fields.h, so a struct can be a project-file section as is
// (field types: int, int64_t, double, bool, std::string, std::vector<int>).
// to_kv()/from_kv() walk the same visit() ("net.hidden" <-> net.hidden), and a test
// checks that defaults round-trip.
// Values are strings in the kv form: numbers use the shortest form that parses back
// exactly, lists are comma separated ("400,200,100"), booleans are true/false.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace grove::learn {

using KeyValues = std::map<std::string, std::string>;

// Network shape shared by the algorithms.
struct NetworkConfig {
  std::vector<int> hidden = {256, 128, 64};  // seed 000 Table A3: ant / quadruped
  std::string activation = "elu";            // "elu" | "relu" | "tanh"
  template <class V> void visit(V& v) {
    v.field("hidden", hidden, "hidden layer sizes (humanoid [400,200,100], ant/quadruped [256,128,64])");
    v.field("activation", activation, "hidden activation: elu, relu or tanh");
  }
};

// Hidden sizes of seed 000 Table A3 by model family: humanoid* -> [400,200,100],
// ant / quadruped / anymal and anything else -> [256,128,64].
std::vector<int> default_hidden_for_model(const std::string& model_name);

struct PpoConfig {
  NetworkConfig net;
  int rollout_steps = 32;        // T steps per env per iteration
  int epochs = 5;
  int minibatches = 4;
  double gamma = 0.99;
  double gae_lambda = 0.95;
  double clip = 0.2;
  double learning_rate = 3e-4;   // seed 000 Table A3 ant; humanoid 5e-4
  bool adaptive_lr = true;
  double kl_threshold = 0.008;
  double lr_min = 1e-6;
  double lr_max = 1e-2;
  double value_coef = 0.5;
  bool clip_value = true;
  bool normalize_value = true;
  double entropy_coef = 0.0;
  double max_grad_norm = 1.0;
  double init_log_std = 0.0;
  bool normalize_obs = true;
  double obs_clip = 5.0;
  bool normalize_advantages = true;
  template <class V> void visit(V& v) {
    v.section("net", net);
    v.field("rollout_steps", rollout_steps, "env steps per env collected each iteration (T)");
    v.field("epochs", epochs, "passes over each rollout");
    v.field("minibatches", minibatches, "minibatches per epoch");
    v.field("gamma", gamma, "discount");
    v.field("gae_lambda", gae_lambda, "GAE lambda");
    v.field("clip", clip, "PPO ratio clip threshold");
    v.field("learning_rate", learning_rate, "initial Adam learning rate");
    v.field("adaptive_lr", adaptive_lr, "adapt the learning rate from the KL (rl_games schedule)");
    v.field("kl_threshold", kl_threshold, "KL target of the adaptive schedule");
    v.field("lr_min", lr_min, "lower bound of the adaptive learning rate");
    v.field("lr_max", lr_max, "upper bound of the adaptive learning rate");
    v.field("value_coef", value_coef, "value loss weight");
    v.field("clip_value", clip_value, "clip the value update like the policy ratio");
    v.field("normalize_value", normalize_value,
            "learn values in units of the running return std (rl_games normalize_value)");
    v.field("entropy_coef", entropy_coef, "entropy bonus weight");
    v.field("max_grad_norm", max_grad_norm, "gradient clipping (global L2 norm)");
    v.field("init_log_std", init_log_std, "initial state-independent log std of the Gaussian policy");
    v.field("normalize_obs", normalize_obs, "running mean/variance observation normaliser");
    v.field("obs_clip", obs_clip, "clip of normalised observations");
    v.field("normalize_advantages", normalize_advantages, "standardise advantages per minibatch");
  }
};

struct SacConfig {
  NetworkConfig net;
  int replay_capacity = 1000000;
  int batch_size = 256;
  int steps_per_iteration = 32;
  int updates_per_iteration = 32;
  int warmup_steps = 1000;
  double gamma = 0.99;
  double tau = 0.005;
  double actor_lr = 3e-4;
  double critic_lr = 3e-4;
  double alpha_lr = 3e-4;
  double init_alpha = 0.2;
  bool auto_alpha = true;
  double target_entropy = 0.0;   // 0 means -act_dim
  bool normalize_obs = false;
  double obs_clip = 5.0;
  bool checkpoint_replay = true;
  template <class V> void visit(V& v) {
    v.section("net", net);
    v.field("replay_capacity", replay_capacity, "replay buffer size (transitions)");
    v.field("batch_size", batch_size, "minibatch size of each gradient step");
    v.field("steps_per_iteration", steps_per_iteration, "env steps per env collected each iteration");
    v.field("updates_per_iteration", updates_per_iteration, "gradient steps each iteration");
    v.field("warmup_steps", warmup_steps, "total env steps of uniform random actions before the policy acts");
    v.field("gamma", gamma, "discount");
    v.field("tau", tau, "polyak factor of the target critics");
    v.field("actor_lr", actor_lr, "actor Adam learning rate");
    v.field("critic_lr", critic_lr, "critic Adam learning rate");
    v.field("alpha_lr", alpha_lr, "temperature Adam learning rate");
    v.field("init_alpha", init_alpha, "initial temperature");
    v.field("auto_alpha", auto_alpha, "tune the temperature toward the target entropy");
    v.field("target_entropy", target_entropy, "target policy entropy; 0 means -act_dim");
    v.field("normalize_obs", normalize_obs, "running mean/variance observation normaliser");
    v.field("obs_clip", obs_clip, "clip of normalised observations");
    v.field("checkpoint_replay", checkpoint_replay, "store the replay buffer in resume checkpoints (exact resume)");
  }
};

struct DqnConfig {
  NetworkConfig net{{512, 512}, "relu"};  // seed 001 III.A
  int bins = 5;
  int replay_capacity = 200000;
  int batch_size = 128;
  int steps_per_iteration = 32;
  int updates_per_iteration = 16;
  int warmup_steps = 500;
  double gamma = 0.99;
  double learning_rate = 1e-3;
  double epsilon_start = 1.0;
  double epsilon_end = 0.1;
  double epsilon_decay_steps = 20000;
  int target_sync_steps = 500;
  double max_grad_norm = 10.0;
  bool double_dqn = false;
  bool checkpoint_replay = true;
  template <class V> void visit(V& v) {
    v.section("net", net);
    v.field("bins", bins, "discrete values per joint, evenly spaced in [-1, 1]");
    v.field("replay_capacity", replay_capacity, "replay buffer size (transitions)");
    v.field("batch_size", batch_size, "minibatch size of each gradient step");
    v.field("steps_per_iteration", steps_per_iteration, "env steps per env collected each iteration");
    v.field("updates_per_iteration", updates_per_iteration, "gradient steps each iteration");
    v.field("warmup_steps", warmup_steps, "total env steps before the first gradient step");
    v.field("gamma", gamma, "discount");
    v.field("learning_rate", learning_rate, "Adam learning rate");
    v.field("epsilon_start", epsilon_start, "initial exploration rate");
    v.field("epsilon_end", epsilon_end, "final exploration rate");
    v.field("epsilon_decay_steps", epsilon_decay_steps,
            "env steps per e-fold: eps = end + (start - end) exp(-steps / decay)");
    v.field("target_sync_steps", target_sync_steps, "gradient steps between target-network syncs");
    v.field("max_grad_norm", max_grad_norm, "gradient clipping (global L2 norm)");
    v.field("double_dqn", double_dqn, "choose next actions with the online network (double DQN)");
    v.field("checkpoint_replay", checkpoint_replay, "store the replay buffer in resume checkpoints (exact resume)");
  }
};

// Generic round trip through string key/values (keys are the field names).
template <class C>
KeyValues to_kv(const C& config);
// Unknown keys and unparsable values are reported in *error (all of them, one per
// line) and leave the field unchanged; returns true when everything applied.
template <class C>
bool from_kv(C& config, const KeyValues& kv, std::string* error);

extern template KeyValues to_kv(const NetworkConfig&);
extern template KeyValues to_kv(const PpoConfig&);
extern template KeyValues to_kv(const SacConfig&);
extern template KeyValues to_kv(const DqnConfig&);
extern template bool from_kv(NetworkConfig&, const KeyValues&, std::string*);
extern template bool from_kv(PpoConfig&, const KeyValues&, std::string*);
extern template bool from_kv(SacConfig&, const KeyValues&, std::string*);
extern template bool from_kv(DqnConfig&, const KeyValues&, std::string*);

}  // namespace grove::learn
