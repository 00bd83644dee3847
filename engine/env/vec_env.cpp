#include "engine/env/vec_env.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "engine/env/state_blob.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world.h"

namespace grove::env {

struct VecEnv::Impl {
  VecEnvOptions options;
  std::vector<std::unique_ptr<Env>> envs;
  std::vector<uint64_t> episode;  // episodes started per env (for the autoreset seeds)
  uint64_t seed = 0;
  int obs_dim = 0, act_dim = 0;

  // Parallel mode: W slices of envs; the calling thread steps slice 0 and W - 1 persistent
  // helpers the others. A control step is ~0.2 ms of physics, so a condition-variable wake-up
  // per step (tens of microseconds) would eat the gain: both sides spin briefly first and
  // only then block.
  int slices = 1;
  std::vector<std::thread> threads;
  std::mutex mutex;
  std::condition_variable cv_work, cv_done;
  std::atomic<uint64_t> generation{0};
  std::atomic<int> pending{0};
  std::atomic<bool> quit{false};
  const std::vector<float>* actions = nullptr;
  VecStep* out = nullptr;

  static constexpr int kSpinRounds = 4000;  // ~50-100 us of pause instructions
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
  }

  void step_slice(int w) {
    const int n = (int)envs.size();
    for (int i = n * w / slices; i < n * (w + 1) / slices; ++i) step_one(i);
  }

  uint64_t next_seed(int i) {
    // env i, episode k: seed + i + n * k (reset(seed) gives env i seed + i).
    return seed + (uint64_t)i + (uint64_t)envs.size() * episode[i]++;
  }

  void step_one(int i) {
    const size_t od = (size_t)obs_dim, ad = (size_t)act_dim;
    std::vector<float> a(actions->begin() + i * ad, actions->begin() + (i + 1) * ad);
    StepResult r = envs[i]->step(a);
    out->reward[i] = r.reward;
    out->terminated[i] = r.terminated;
    out->truncated[i] = r.truncated;
    std::copy(r.obs.begin(), r.obs.end(), out->obs.begin() + i * od);
    if (r.terminated || r.truncated) {
      std::copy(r.obs.begin(), r.obs.end(), out->final_obs.begin() + i * od);
      Info ignored;
      std::vector<float> o = envs[i]->reset(next_seed(i), ResetOptions{}, &ignored);
      std::copy(o.begin(), o.end(), out->obs.begin() + i * od);
    }
    out->info[i] = std::move(r.info);
  }

  void worker(int w) {
    sim::OdeThreadScope ode;  // per-thread ODE data
    uint64_t seen = 0;
    for (;;) {
      for (int k = 0; k < kSpinRounds && generation.load(std::memory_order_acquire) == seen && !quit; ++k) relax();
      if (generation.load(std::memory_order_acquire) == seen && !quit) {
        std::unique_lock<std::mutex> lock(mutex);
        cv_work.wait(lock, [&] { return quit || generation.load(std::memory_order_acquire) != seen; });
      }
      if (quit) return;
      seen = generation.load(std::memory_order_acquire);
      try {
        step_slice(w);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      if (pending.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(mutex);
        cv_done.notify_one();
      }
    }
  }

  void step_parallel() {
    pending.store((int)threads.size(), std::memory_order_release);
    {
      std::lock_guard<std::mutex> lock(mutex);
      generation.fetch_add(1, std::memory_order_acq_rel);
    }
    cv_work.notify_all();
    std::exception_ptr mine;
    try {
      step_slice(0);
    } catch (...) {
      mine = std::current_exception();
    }
    // Wait for the helpers even when this slice failed: they write into the caller's VecStep.
    for (int k = 0; k < kSpinRounds && pending.load(std::memory_order_acquire) != 0; ++k) relax();
    std::unique_lock<std::mutex> lock(mutex);
    cv_done.wait(lock, [&] { return pending.load(std::memory_order_acquire) == 0; });
    std::exception_ptr theirs = failure;
    failure = nullptr;
    lock.unlock();
    if (mine) std::rethrow_exception(mine);
    if (theirs) std::rethrow_exception(theirs);  // an env's error reaches the caller, not std::terminate
  }
  std::exception_ptr failure;  // first exception of a helper this step (guarded by mutex)
};

VecEnv::VecEnv(EnvFactory factory, VecEnvOptions options) : impl_(std::make_unique<Impl>()) {
  if (options.num_envs <= 0) throw std::invalid_argument("VecEnv: num_envs must be positive");
  sim::ensure_ode_thread();
  Impl& m = *impl_;
  m.options = options;
  for (int i = 0; i < options.num_envs; ++i) {
    m.envs.push_back(factory(i));
    if (!m.envs.back()) throw std::invalid_argument("VecEnv: the factory returned no env");
  }
  m.obs_dim = m.envs[0]->obs_dim();
  m.act_dim = m.envs[0]->act_dim();
  for (auto& e : m.envs)
    if (e->obs_dim() != m.obs_dim || e->act_dim() != m.act_dim)
      throw std::invalid_argument("VecEnv: envs differ in observation or action size");
  m.episode.assign(m.envs.size(), 0);
  if (!options.deterministic) {
    m.slices = std::max(1, std::min(options.workers, options.num_envs));
    for (int i = 1; i < m.slices; ++i) m.threads.emplace_back([this, i] { impl_->worker(i); });
  }
}

VecEnv::~VecEnv() {
  Impl& m = *impl_;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    m.quit = true;
  }
  m.cv_work.notify_all();
  for (auto& t : m.threads)
    if (t.joinable()) t.join();
}

int VecEnv::num_envs() const { return (int)impl_->envs.size(); }
int VecEnv::obs_dim() const { return impl_->obs_dim; }
int VecEnv::act_dim() const { return impl_->act_dim; }
Env& VecEnv::env(int i) { return *impl_->envs.at(i); }
const Env& VecEnv::env(int i) const { return *impl_->envs.at(i); }

std::vector<float> VecEnv::reset(uint64_t seed) {
  Impl& m = *impl_;
  sim::ensure_ode_thread();
  m.seed = seed;
  std::fill(m.episode.begin(), m.episode.end(), 0);
  std::vector<float> obs((size_t)m.envs.size() * m.obs_dim);
  for (size_t i = 0; i < m.envs.size(); ++i) {
    Info info;
    std::vector<float> o = m.envs[i]->reset(m.next_seed((int)i), ResetOptions{}, &info);
    std::copy(o.begin(), o.end(), obs.begin() + i * m.obs_dim);
  }
  return obs;
}

VecStep VecEnv::step(const std::vector<float>& actions) {
  Impl& m = *impl_;
  const size_t n = m.envs.size();
  if (actions.size() != n * m.act_dim)
    throw std::invalid_argument("VecEnv::step: expected " + std::to_string(n * m.act_dim) +
                                " action values, got " + std::to_string(actions.size()));
  VecStep out;
  out.obs.assign(n * m.obs_dim, 0.0f);
  out.final_obs.assign(n * m.obs_dim, 0.0f);
  out.reward.assign(n, 0.0f);
  out.terminated.assign(n, 0);
  out.truncated.assign(n, 0);
  out.info.resize(n);
  m.actions = &actions;
  m.out = &out;
  sim::ensure_ode_thread();
  if (m.threads.empty()) {
    for (size_t i = 0; i < n; ++i) m.step_one((int)i);
  } else {
    m.step_parallel();
  }
  m.actions = nullptr;
  m.out = nullptr;
  return out;
}

void VecEnv::fill_batch(StepBatch& batch) const {
  const Impl& m = *impl_;
  const sim::World& w = m.envs[0]->world();
  if (batch.n != (int)m.envs.size() || batch.bodies != w.body_count() || batch.dofs != w.dof_count())
    batch.resize((int)m.envs.size(), w.body_count(), w.dof_count());
  for (size_t i = 0; i < m.envs.size(); ++i) m.envs[i]->fill_batch_row(batch, (int)i);
}

std::string VecEnv::save_state() const {
  const Impl& m = *impl_;
  StateWriter w("grove.VecEnv", 1);
  w.u64(m.envs.size());
  w.u64((uint64_t)m.obs_dim);
  w.u64((uint64_t)m.act_dim);
  w.u64(m.seed);
  for (uint64_t e : m.episode) w.u64(e);
  for (const auto& e : m.envs) w.str(e->save_state());
  return w.bytes();
}

void VecEnv::load_state(const std::string& state) {
  Impl& m = *impl_;
  StateReader r(state, "grove.VecEnv", 1, "VecEnv::load_state");
  const uint64_t n = r.u64(), od = r.u64(), ad = r.u64();
  if (n != m.envs.size())
    r.fail("the state holds " + std::to_string(n) + " envs, this VecEnv has " + std::to_string(m.envs.size()));
  if (od != (uint64_t)m.obs_dim || ad != (uint64_t)m.act_dim)
    r.fail("the state is for obs/act sizes " + std::to_string(od) + "/" + std::to_string(ad) + ", this VecEnv has " +
           std::to_string(m.obs_dim) + "/" + std::to_string(m.act_dim));
  const uint64_t seed = r.u64();
  std::vector<uint64_t> episode(n);
  for (uint64_t& e : episode) e = r.u64();
  std::vector<std::string> parts(n);
  for (std::string& p : parts) p = r.str();
  r.finish();
  sim::ensure_ode_thread();
  // All or nothing: keep the current states to put back if one env rejects its part.
  std::vector<std::string> before(n);
  for (size_t i = 0; i < n; ++i) before[i] = m.envs[i]->save_state();
  size_t i = 0;
  try {
    for (; i < n; ++i) m.envs[i]->load_state(parts[i]);
  } catch (const std::exception& e) {
    for (size_t k = 0; k < i; ++k) m.envs[k]->load_state(before[k]);
    throw std::runtime_error("VecEnv::load_state: env " + std::to_string(i) + ": " + e.what());
  }
  m.seed = seed;
  m.episode = std::move(episode);
}

}  // namespace grove::env
