// RequestDeadline: a total deadline for one HTTP request, on top of the client's
// per-read timeout (which a server trickling one byte per read never trips). A
// watchdog thread calls `stop` (httplib's Client::stop(), which shuts the socket down
// so the blocked read returns) at the deadline, and again every 50 ms until the
// request is over (stop() before the connection exists would be lost otherwise).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace grove::reward {

class RequestDeadline {
 public:
  // seconds <= 0: no deadline (no thread).
  RequestDeadline(double seconds, std::function<void()> stop);
  ~RequestDeadline();  // ends the watchdog; call before the client is destroyed
  RequestDeadline(const RequestDeadline&) = delete;
  RequestDeadline& operator=(const RequestDeadline&) = delete;
  // The deadline passed (and the request was stopped).
  bool expired() const;
  // Ends the watchdog early (the request is over).
  void done();

 private:
  std::function<void()> stop_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false, expired_ = false;
  std::thread thread_;
};

}  // namespace grove::reward
