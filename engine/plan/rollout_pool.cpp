#include "engine/plan/rollout_pool.h"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/sim/ode_runtime.h"

namespace grove::plan {

struct RolloutPool::Impl {
  std::vector<std::unique_ptr<sim::World>> worlds;  // worlds[w] belongs to worker w
  std::vector<std::thread> threads;                  // workers 1..n-1

  std::mutex mu;
  std::condition_variable wake;   // workers wait for a new generation
  std::condition_variable done;   // run() waits for busy == 0
  uint64_t generation = 0;
  bool quit = false;
  int busy = 0;                   // workers still inside the current generation
  const Job* job = nullptr;
  int count = 0;
  std::atomic<int> next{0};
  std::exception_ptr error;

  // Pulls indices until none are left; records the first exception.
  void drain(int worker) {
    sim::World& world = *worlds[static_cast<size_t>(worker)];
    for (;;) {
      const int i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      try {
        (*job)(world, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next.store(count, std::memory_order_relaxed);  // stop handing out work
        return;
      }
    }
  }

  void worker_main(int worker) {
    sim::OdeThreadScope ode;  // ODE needs per-thread data on every stepping thread
    uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mu);
        wake.wait(lock, [&] { return quit || generation != seen; });
        if (quit) return;
        seen = generation;
      }
      drain(worker);
      std::lock_guard<std::mutex> lock(mu);
      if (--busy == 0) done.notify_all();
    }
  }
};

RolloutPool::RolloutPool(std::shared_ptr<const model::ModelSpec> spec, int threads,
                         sim::WorldOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (threads < 1)
    throw std::invalid_argument("RolloutPool: threads must be >= 1, got " + std::to_string(threads));
  if (!spec) throw std::invalid_argument("RolloutPool: no model");
  for (int w = 0; w < threads; ++w) impl_->worlds.push_back(std::make_unique<sim::World>(spec, options));
  for (int w = 1; w < threads; ++w) impl_->threads.emplace_back([this, w] { impl_->worker_main(w); });
}

RolloutPool::~RolloutPool() {
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->quit = true;
  }
  impl_->wake.notify_all();
  for (auto& t : impl_->threads) t.join();
}

sim::Status RolloutPool::step(sim::World& world) {
  if constexpr (kConcurrentWorldSteps) {
    return world.step();
  } else {
    static std::mutex mu;  // guards ODE's shared default threading implementation
    std::lock_guard<std::mutex> lock(mu);
    return world.step();
  }
}

int RolloutPool::threads() const { return static_cast<int>(impl_->worlds.size()); }

void RolloutPool::run(int count, const Job& job) {
  Impl& m = *impl_;
  if (count <= 0) return;
  m.job = &job;
  m.count = count;
  m.next.store(0);
  m.error = nullptr;
  const int helpers = static_cast<int>(m.threads.size());
  if (helpers > 0) {
    std::lock_guard<std::mutex> lock(m.mu);
    m.busy = helpers;
    ++m.generation;
  }
  if (helpers > 0) m.wake.notify_all();
  m.drain(0);
  if (helpers > 0) {
    std::unique_lock<std::mutex> lock(m.mu);
    m.done.wait(lock, [&] { return m.busy == 0; });
  }
  m.job = nullptr;
  if (m.error) std::rethrow_exception(m.error);
}

}  // namespace grove::plan
