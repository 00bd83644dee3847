// Communicator: the collectives distributed training needs, torch-free. The one
// implementation (gloo_communicator.cpp) is torch.distributed's c10d engine: a TCPStore
// for rendezvous and a ProcessGroupGloo for the collectives, the engine PyTorch's
// DistributedDataParallel uses on CPU clusters.
//
// Failure model: every rank runs a heartbeat thread on the store. A collective that
// fails (a peer's sockets closed) or times out, and a wait for peers whose heartbeat
// stalls, throw DistributedError naming the rank that stopped; nothing hangs.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/learn/distributed/dist_options.h"

namespace grove::learn {

struct DistributedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int world_size() const = 0;
  virtual const DistOptions& options() const = 0;

  // In-place sums over all ranks; every rank receives bitwise the same result.
  // `what` names the collective in error messages.
  virtual void allreduce_sum(float* data, size_t n, const char* what) = 0;
  virtual void allreduce_sum(double* data, size_t n, const char* what) = 0;
  // Rank 0's bytes to every rank (any size).
  virtual void broadcast_bytes(std::string* bytes, const char* what) = 0;

  // The per-iteration meeting point: marks this rank's collection of `iteration` done,
  // then waits until every rank has marked it, watching the others' heartbeats (no
  // timeout while peers are alive: a slow rank is waited for, a dead one reported).
  virtual void arrive(int64_t iteration) = 0;
  // How many ranks have arrived at `iteration` so far (non-blocking; DD-PPO preemption).
  virtual int arrived(int64_t iteration) = 0;
};

// Connects to the job (rank 0 starts the store). Throws DistributedError when the
// store is unreachable or the other ranks do not join within rendezvous_timeout_s.
std::unique_ptr<Communicator> connect_gloo(const DistOptions& options);

}  // namespace grove::learn
