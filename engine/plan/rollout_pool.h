// RolloutPool: worker threads that each own a World built from the same
// ModelSpec, for simulating planner rollouts in parallel.
//
// run(count, job) calls job(world, index) once for every index in [0, count),
// spread over the workers, and returns when all are done. The calling thread is
// worker 0 (it owns world 0), so a pool of one thread starts no threads at all:
// every rollout then runs on the caller in index order, which is what the
// deterministic mode needs (ODE's QuickStep shares one process-wide random
// generator, so concurrently stepped worlds are not reproducible).
//
// Not re-entrant: one run() at a time, from the thread that created the pool or
// any one thread at a time. An exception thrown by a job is rethrown by run()
// after every worker has stopped (the first one wins).
#pragma once

#include <functional>
#include <memory>

#include "engine/sim/world.h"

namespace grove::plan {

class RolloutPool {
 public:
  using Job = std::function<void(sim::World& world, int index)>;

  // threads >= 1; throws std::invalid_argument otherwise.
  RolloutPool(std::shared_ptr<const model::ModelSpec> spec, int threads,
              sim::WorldOptions options = {});
  ~RolloutPool();
  RolloutPool(const RolloutPool&) = delete;
  RolloutPool& operator=(const RolloutPool&) = delete;

  int threads() const;
  void run(int count, const Job& job);

  // One physics step of a worker's World. Every World owns its ODE threading
  // implementation (sim/world_build.cpp, see sim/ode_runtime.h), so steps of different
  // workers run concurrently; kConcurrentWorldSteps = false would serialise them again
  // (only useful to rule ODE out when chasing a crash). Concurrent steps are valid but not
  // bit-reproducible (ODE's shared QuickStep generator): the deterministic mode is one thread.
  static sim::Status step(sim::World& world);
  static constexpr bool kConcurrentWorldSteps = true;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::plan
