// A cpp-httplib server on 127.0.0.1 (random port) running on its own thread.
#pragma once

#include <httplib.h>

#include <chrono>
#include <string>
#include <thread>

namespace grove::test {

class LocalServer {
 public:
  httplib::Server server;
  int port = 0;
  void start() {
    port = server.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server.listen_after_bind(); });
    for (int i = 0; i < 200 && !server.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port) + path; }
  ~LocalServer() {
    server.stop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::thread thread_;
};

}  // namespace grove::test
