#include "engine/reward/http_deadline.h"

namespace grove::reward {

RequestDeadline::RequestDeadline(double seconds, std::function<void()> stop) : stop_(std::move(stop)) {
  if (seconds <= 0) return;
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(static_cast<int64_t>(seconds * 1e6));
  thread_ = std::thread([this, until] {
    std::unique_lock<std::mutex> l(mu_);
    if (cv_.wait_until(l, until, [this] { return done_; })) return;
    expired_ = true;
    while (!done_) {
      l.unlock();
      stop_();
      l.lock();
      cv_.wait_for(l, std::chrono::milliseconds(50), [this] { return done_; });
    }
  });
}

void RequestDeadline::done() {
  {
    std::lock_guard<std::mutex> l(mu_);
    done_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

RequestDeadline::~RequestDeadline() { done(); }

bool RequestDeadline::expired() const {
  std::lock_guard<std::mutex> l(mu_);
  return expired_;
}

}  // namespace grove::reward
