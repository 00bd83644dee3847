#include "engine/learn/distributed/dist_options.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace grove::learn {

namespace {

int parse_int(const std::string& text, const std::string& what, int lo, int hi) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < lo || v > hi)
    throw std::invalid_argument(what + " = \"" + text + "\": expected an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  return static_cast<int>(v);
}

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

}  // namespace

DistOptions dist_options_from_environment(DistOptions o) {
  if (const char* v = env("RANK")) o.rank = parse_int(v, "RANK", 0, 1 << 20);
  if (const char* v = env("WORLD_SIZE")) o.world_size = parse_int(v, "WORLD_SIZE", 1, 1 << 20);
  if (const char* v = env("MASTER_ADDR")) o.master_addr = v;
  if (const char* v = env("MASTER_PORT")) o.master_port = parse_int(v, "MASTER_PORT", 1, 65535);
  return o;
}

void parse_master(const std::string& text, DistOptions* o) {
  const size_t colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? text : text.substr(0, colon);
  if (host.empty()) throw std::invalid_argument("--master \"" + text + "\": expected HOST:PORT");
  o->master_addr = host;
  if (colon != std::string::npos) o->master_port = parse_int(text.substr(colon + 1), "--master port", 1, 65535);
}

void validate(const DistOptions& o) {
  if (o.world_size < 1) throw std::invalid_argument("world size " + std::to_string(o.world_size) + " must be >= 1");
  if (o.rank < 0 || o.rank >= o.world_size)
    throw std::invalid_argument("rank " + std::to_string(o.rank) + " is outside [0, " + std::to_string(o.world_size) +
                                ") of world size " + std::to_string(o.world_size));
  if (o.master_addr.empty()) throw std::invalid_argument("the master address is empty");
  if (o.master_port < 1 || o.master_port > 65535)
    throw std::invalid_argument("master port " + std::to_string(o.master_port) + " is outside [1, 65535]");
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be > 0 seconds");
  };
  positive(o.rendezvous_timeout_s, "rendezvous timeout");
  positive(o.collective_timeout_s, "collective timeout");
  positive(o.heartbeat_timeout_s, "heartbeat timeout");
  if (!(o.preempt_fraction == 0 || (o.preempt_fraction > 0 && o.preempt_fraction < 1)))
    throw std::invalid_argument("preempt fraction " + std::to_string(o.preempt_fraction) +
                                " must be 0 (off) or in (0, 1)");
  if (!(o.preempt_min_fraction > 0 && o.preempt_min_fraction <= 1))
    throw std::invalid_argument("preempt minimum fraction must be in (0, 1]");
}

uint64_t rank_env_seed(uint64_t seed, int rank, int envs_per_rank, int world_size, int64_t restart) {
  (void)envs_per_rank;  // the 2^32 stride outlasts any envs x episodes a run can reach
  const uint64_t stream = static_cast<uint64_t>(restart) * static_cast<uint64_t>(world_size) + static_cast<uint64_t>(rank);
  return seed + (stream << 32);
}

uint64_t rank_sampler_seed(uint64_t seed, int rank, int64_t iteration) {
  if (rank == 0) return seed;
  // splitmix64 of (seed, rank, iteration): distinct, well-mixed streams per rank and restart.
  uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(rank) * 0xBF58476D1CE4E5B9ull +
               static_cast<uint64_t>(iteration) * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int free_loopback_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 29500;
  if (s >= 0 && ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  if (s >= 0) ::close(s);
  return port;
}

}  // namespace grove::learn
