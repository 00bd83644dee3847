// TEMPORARY stand-in for engine/env/vec_env.cpp (being written by the env area):
// sequential, deterministic, Gymnasium auto-reset. Linked only while the real
// file does not exist (see engine/learn/CMakeLists.txt).
#include <stdexcept>

#include "engine/env/vec_env.h"

namespace grove::env {

struct VecEnv::Impl {
  std::vector<std::unique_ptr<Env>> envs;
  std::vector<uint64_t> next_seed;
  uint64_t seed_stride = 0;
};

VecEnv::VecEnv(EnvFactory factory, VecEnvOptions options) : impl_(std::make_unique<Impl>()) {
  for (int i = 0; i < options.num_envs; ++i) impl_->envs.push_back(factory(i));
  impl_->next_seed.assign(options.num_envs, 0);
}
VecEnv::~VecEnv() = default;
int VecEnv::num_envs() const { return static_cast<int>(impl_->envs.size()); }
int VecEnv::obs_dim() const { return impl_->envs.at(0)->obs_dim(); }
int VecEnv::act_dim() const { return impl_->envs.at(0)->act_dim(); }
Env& VecEnv::env(int i) { return *impl_->envs.at(i); }
const Env& VecEnv::env(int i) const { return *impl_->envs.at(i); }

std::vector<float> VecEnv::reset(uint64_t seed) {
  std::vector<float> obs;
  const int n = num_envs();
  for (int i = 0; i < n; ++i) {
    Info info;
    auto o = impl_->envs[i]->reset(seed + i, ResetOptions{}, &info);
    obs.insert(obs.end(), o.begin(), o.end());
    impl_->next_seed[i] = seed + i + n;
  }
  return obs;
}

VecStep VecEnv::step(const std::vector<float>& actions) {
  const int n = num_envs(), od = obs_dim(), ad = act_dim();
  if (actions.size() != static_cast<size_t>(n) * ad) throw std::invalid_argument("VecEnv::step: bad action size");
  VecStep out;
  out.obs.resize(static_cast<size_t>(n) * od);
  out.final_obs.assign(static_cast<size_t>(n) * od, 0.0f);
  out.reward.resize(n);
  out.terminated.resize(n);
  out.truncated.resize(n);
  out.info.resize(n);
  for (int i = 0; i < n; ++i) {
    std::vector<float> a(actions.begin() + i * ad, actions.begin() + (i + 1) * ad);
    StepResult r = impl_->envs[i]->step(a);
    out.reward[i] = r.reward;
    out.terminated[i] = r.terminated;
    out.truncated[i] = r.truncated;
    out.info[i] = r.info;
    if (r.terminated || r.truncated) {
      std::copy(r.obs.begin(), r.obs.end(), out.final_obs.begin() + i * od);
      Info info;
      r.obs = impl_->envs[i]->reset(impl_->next_seed[i], ResetOptions{}, &info);
      impl_->next_seed[i] += n;
    }
    std::copy(r.obs.begin(), r.obs.end(), out.obs.begin() + i * od);
  }
  return out;
}

void VecEnv::fill_batch(StepBatch& batch) const {
  batch.resize(num_envs(), 0, 0);
  for (int i = 0; i < num_envs(); ++i) impl_->envs[i]->fill_batch_row(batch, i);
}

}  // namespace grove::env
