// INTERNAL to engine/learn: constructors of the concrete algorithms (torch-free
// declarations; definitions in ppo.cpp, sac.cpp, dqn.cpp).
#pragma once

#include <memory>

#include "engine/learn/algorithm.h"
#include "engine/learn/hyperparams.h"

namespace grove::learn {

// experts > 0: the policy mean is a mixture of `experts` MLPs (algorithm name "ppo_moe").
// kl_per_epoch: the adaptive learning rate's rule runs once per epoch on the epoch's mean KL
// (rl_games' "standard" schedule; config key "kl_schedule" = "epoch") instead of after every
// minibatch (rsl_rl; "minibatch", the default). See ppo.cpp for why the tracker needs it.
std::unique_ptr<Algorithm> make_ppo(const PpoConfig& config, int obs_dim, int act_dim, uint64_t seed, int experts = 0,
                                    bool kl_per_epoch = false);
std::unique_ptr<Algorithm> make_sac(const SacConfig& config, int obs_dim, int act_dim, uint64_t seed);
std::unique_ptr<Algorithm> make_dqn(const DqnConfig& config, int obs_dim, int act_dim, uint64_t seed);

}  // namespace grove::learn
