// The Communicator over torch.distributed's c10d: TCPStore rendezvous, ProcessGroupGloo
// collectives, a heartbeat thread on the store that tells a dead peer from a slow one.
//
// Debian's libtorch_cpu is built with Gloo (USE_C10D_GLOO) against the system libgloo0
// (libtorch1.13 depends on libgloo0 >= 0.0~git20220518.5b14351, the same source snapshot
// libgloo-dev's headers come from); engine/learn/CMakeLists.txt defines the macro for
// this file only.
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/learn/distributed/communicator.h"

namespace grove::learn {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

milliseconds ms(double seconds) { return milliseconds(static_cast<int64_t>(seconds * 1000.0)); }

std::string hb_key(int rank) { return "grove/heartbeat/" + std::to_string(rank); }
std::string arrive_key(int64_t it) { return "grove/arrive/" + std::to_string(it); }

// c10d's errors carry a C++ backtrace; the message is the first part.
std::string brief(const std::exception& e) {
  if (const auto* c = dynamic_cast<const c10::Error*>(&e)) return c->what_without_backtrace();
  return e.what();
}

std::string fmt_seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", s);
  return b;
}

class GlooCommunicator final : public Communicator {
 public:
  explicit GlooCommunicator(const DistOptions& o) : o_(o) {
    const std::string where = o.master_addr + ":" + std::to_string(o.master_port);
    try {
      c10d::TCPStoreOptions so;
      so.port = static_cast<uint16_t>(o.master_port);
      so.isServer = o.rank == 0;
      so.waitWorkers = false;  // join() counts the ranks in, with a message that says how many came
      so.timeout = ms(o.rendezvous_timeout_s);
      store_ = c10::make_intrusive<c10d::TCPStore>(o.master_addr, so);
    } catch (const std::exception& e) {
      throw DistributedError("rank " + std::to_string(o.rank) + ": the rendezvous store at " + where +
                             (o.rank == 0 ? " could not be started or not every rank joined within "
                                          : " was not reachable or not every rank joined within ") +
                             fmt_seconds(o.rendezvous_timeout_s) + " s: " + brief(e));
    }
    join(where);
    try {
      auto po = c10d::ProcessGroupGloo::Options::create(ms(o.collective_timeout_s));
      po->devices.push_back(device());
      po->threads = 1;  // one transport thread: the cores belong to the envs and the update
      pg_ = c10::make_intrusive<c10d::ProcessGroupGloo>(c10::make_intrusive<c10d::PrefixStore>("grove/gloo", store_),
                                                        o.rank, o.world_size, po);
      // The watcher's own connection (a TCPStore client is not shared across threads).
      c10d::TCPStoreOptions co;
      co.port = static_cast<uint16_t>(o.master_port);
      co.isServer = false;
      co.waitWorkers = false;
      co.timeout = ms(o.heartbeat_timeout_s);
      watch_store_ = c10::make_intrusive<c10d::TCPStore>(o.master_addr, co);
    } catch (const std::exception& e) {
      throw DistributedError("rank " + std::to_string(o.rank) + ": the Gloo process group over " + where +
                             " did not form: " + brief(e));
    }
    heartbeat_ = std::thread([this] { watch(); });
    // GROVE_COMM_TRACE=PREFIX: every all-reduce and meeting writes "enter_ns exit_ns bytes what"
    // (CLOCK_MONOTONIC, one clock for all processes of a machine) to PREFIX.RANK, so the ranks'
    // entry skew (imbalance) can be told from the time after the last rank entered (the
    // collective's own latency): scripts/comm_trace_summary.py.
    if (const char* t = std::getenv("GROVE_COMM_TRACE"); t && *t)
      trace_ = std::fopen((std::string(t) + "." + std::to_string(o.rank)).c_str(), "w");
  }

  ~GlooCommunicator() override {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
    }
    cv_.notify_all();
    if (heartbeat_.joinable()) heartbeat_.join();
    if (trace_) std::fclose(trace_);
  }

  int rank() const override { return o_.rank; }
  int world_size() const override { return o_.world_size; }
  const DistOptions& options() const override { return o_; }

  void allreduce_sum(float* data, size_t n, const char* what) override {
    allreduce(at::from_blob(data, {static_cast<int64_t>(n)}, at::kFloat), what);
  }
  void allreduce_sum(double* data, size_t n, const char* what) override {
    allreduce(at::from_blob(data, {static_cast<int64_t>(n)}, at::kDouble), what);
  }

  void broadcast_bytes(std::string* bytes, const char* what) override {
    int64_t size = o_.rank == 0 ? static_cast<int64_t>(bytes->size()) : 0;
    std::vector<at::Tensor> len{at::from_blob(&size, {1}, at::kLong)};
    run(pg_->broadcast(len), what);
    bytes->resize(static_cast<size_t>(size));
    if (size == 0) return;
    std::vector<at::Tensor> body{at::from_blob(bytes->data(), {size}, at::kByte)};
    run(pg_->broadcast(body), what);
  }

  void arrive(int64_t iteration) override {
    const std::string key = arrive_key(iteration);
    const int64_t t0 = trace_ ? now_ns() : 0;
    int64_t n = store_call([&] { return store_->add(key, 1); }, "arriving at an iteration");
    // Polls from 0.2 ms up to every 20 ms: ranks of the same work arrive within a few ms of
    // each other, and the time from the last arrival to its noticing is lost by every rank.
    auto wait = std::chrono::microseconds(200);
    while (n < o_.world_size) {
      check_peers("waiting for the other ranks to finish collecting iteration " + std::to_string(iteration));
      std::this_thread::sleep_for(wait);
      wait = std::min<std::chrono::microseconds>(milliseconds(20), wait * 3 / 2);
      n = store_call([&] { return store_->add(key, 0); }, "waiting for the other ranks");
    }
    if (trace_) std::fprintf(trace_, "%lld %lld 0 arrive\n", (long long)t0, (long long)now_ns());
    // Every rank has left iteration - 1's wait once all arrived here: its key can go.
    if (o_.rank == 0 && iteration > 1)
      store_call([&] { return int64_t(store_->deleteKey(arrive_key(iteration - 1))); }, "cleaning the store");
  }

  int arrived(int64_t iteration) override {
    return static_cast<int>(store_call([&] { return store_->add(arrive_key(iteration), 0); }, "reading arrivals"));
  }

 private:
  // Every rank counts itself in, then waits for the others (the store's own wait would
  // only say "timeout"): the message says how many came.
  void join(const std::string& where) {
    const auto deadline = Clock::now() + ms(o_.rendezvous_timeout_s);
    try {
      int64_t n = store_->add("grove/joined", 1);
      while (n < o_.world_size) {
        if (Clock::now() > deadline)
          throw DistributedError("rank " + std::to_string(o_.rank) + ": the rendezvous store at " + where +
                                 ": not every rank joined within " + fmt_seconds(o_.rendezvous_timeout_s) + " s (" +
                                 std::to_string(n) + " of " + std::to_string(o_.world_size) + " did)");
        std::this_thread::sleep_for(milliseconds(20));
        n = store_->add("grove/joined", 0);
      }
    } catch (const DistributedError&) {
      throw;
    } catch (const std::exception& e) {
      throw DistributedError("rank " + std::to_string(o_.rank) + ": the rendezvous store at " + where +
                             " failed while the ranks joined: " + brief(e));
    }
  }

  // GLOO_SOCKET_IFNAME (torch's variable) picks the interface; a loopback master keeps the
  // job on loopback; otherwise the address this host's name resolves to.
  std::shared_ptr<::gloo::transport::Device> device() const {
    if (const char* ifname = std::getenv("GLOO_SOCKET_IFNAME"); ifname && *ifname)
      return c10d::ProcessGroupGloo::createDeviceForInterface(ifname);
    if (o_.master_addr == "127.0.0.1" || o_.master_addr == "localhost")
      return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
    return c10d::ProcessGroupGloo::createDefaultDevice();
  }

  void allreduce(at::Tensor t, const char* what) {
    const int64_t t0 = trace_ ? now_ns() : 0;
    const int64_t bytes = t.numel() * static_cast<int64_t>(t.element_size());
    std::vector<at::Tensor> v{std::move(t)};
    run(pg_->allreduce(v), what);
    if (trace_) std::fprintf(trace_, "%lld %lld %lld %s\n", (long long)t0, (long long)now_ns(), (long long)bytes, what);
  }
  static int64_t now_ns() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }

  void run(const c10::intrusive_ptr<c10d::Work>& work, const char* what) {
    try {
      work->wait();
    } catch (const std::exception& e) {
      throw DistributedError(failure(std::string("the ") + what + " collective failed", brief(e)));
    }
  }

  template <class F>
  int64_t store_call(F f, const char* doing) {
    try {
      return f();
    } catch (const std::exception& e) {
      throw DistributedError(failure(std::string("the rendezvous store failed while ") + doing, brief(e)));
    }
  }

  // Throws when the watcher has seen a peer die (or the store host go away).
  void check_peers(const std::string& doing) {
    std::lock_guard<std::mutex> l(m_);
    if (dead_rank_ >= 0) throw DistributedError(prefix() + dead_reason_ + " while " + doing + stop_hint());
  }

  // A collective broke: give the watcher up to one heartbeat timeout to name the rank.
  std::string failure(const std::string& what, const std::string& detail) {
    const auto deadline = Clock::now() + ms(o_.heartbeat_timeout_s + 2.0);
    std::unique_lock<std::mutex> l(m_);
    cv_.wait_until(l, deadline, [&] { return dead_rank_ >= 0; });
    const std::string who = dead_rank_ >= 0 ? dead_reason_ : std::string("no rank is known to have stopped");
    return prefix() + who + "; " + what + " (" + detail + ")" + stop_hint();
  }

  std::string prefix() const { return "rank " + std::to_string(o_.rank) + " of " + std::to_string(o_.world_size) + ": "; }
  static std::string stop_hint() {
    return ". Training stops; start every rank again with --resume RUN_FOLDER to continue from the last checkpoint";
  }

  // The peers this rank watches: all of them in small jobs, the ring neighbours in large
  // ones (the store serves O(world) heartbeat reads per period, not O(world^2)).
  std::vector<int> watched() const {
    std::vector<int> p;
    const int w = o_.world_size, r = o_.rank;
    if (w <= 16) {
      for (int i = 0; i < w; ++i)
        if (i != r) p.push_back(i);
    } else {
      p.push_back((r + 1) % w);
      if ((r + w - 1) % w != (r + 1) % w) p.push_back((r + w - 1) % w);
    }
    return p;
  }

  void watch() {
    const std::vector<int> peers = watched();
    std::vector<int64_t> last(peers.size(), -1);
    std::vector<Clock::time_point> seen(peers.size(), Clock::now());
    const auto period = milliseconds(500);
    for (;;) {
      {
        std::unique_lock<std::mutex> l(m_);
        if (cv_.wait_for(l, period, [&] { return stop_; })) return;
        if (dead_rank_ >= 0) continue;
      }
      std::string reason;
      int dead = -1;
      try {
        watch_store_->add(hb_key(o_.rank), 1);
        for (size_t i = 0; i < peers.size(); ++i) {
          const int64_t v = watch_store_->add(hb_key(peers[i]), 0);
          const auto now = Clock::now();
          if (v != last[i]) {
            last[i] = v;
            seen[i] = now;
          } else if (std::chrono::duration<double>(now - seen[i]).count() > o_.heartbeat_timeout_s) {
            dead = peers[i];
            reason = "rank " + std::to_string(dead) + " stopped responding (no heartbeat for " +
                     fmt_seconds(o_.heartbeat_timeout_s) + " s)";
            break;
          }
        }
      } catch (const std::exception& e) {
        dead = 0;
        reason = "rank 0 stopped: the rendezvous store it hosts at " + o_.master_addr + ":" +
                 std::to_string(o_.master_port) + " is gone (" + brief(e) + ")";
      }
      if (dead >= 0) {
        std::lock_guard<std::mutex> l(m_);
        dead_rank_ = dead;
        dead_reason_ = reason;
        cv_.notify_all();
      }
    }
  }

  DistOptions o_;
  c10::intrusive_ptr<c10d::TCPStore> store_, watch_store_;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> pg_;
  std::thread heartbeat_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  int dead_rank_ = -1;
  std::string dead_reason_;
  FILE* trace_ = nullptr;
};

}  // namespace

std::unique_ptr<Communicator> connect_gloo(const DistOptions& options) {
  validate(options);
  return std::make_unique<GlooCommunicator>(options);
}

}  // namespace grove::learn
