// A helper process under a wall-clock limit, talking over a socket (stdin/stdout) and a
// pipe (stderr). posix_spawn (fork+exec in one step) keeps fork-without-exec out of
// processes that own torch threads. Writes to a dead child fail (MSG_NOSIGNAL), never SIGPIPE.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace grove::reward {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;
  ChildProcess() = default;
  ~ChildProcess();  // kills the child
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // argv[0] is the executable; env_extra ("K=V") is added to the environment.
  // inherit_fds become the child's fds 3, 4, ...; every other fd of this process is
  // closed in the child (none leaks, CLOEXEC or not).
  bool start(const std::vector<std::string>& argv, const std::vector<std::string>& env_extra, std::string* error,
             const std::vector<int>& inherit_fds = {});
  bool running() const { return pid_ > 0; }
  // Writes all of `data` before the deadline.
  bool send(const std::string& data, Clock::time_point deadline);
  // Reads stdout lines until one starts with `marker`; returns it without the marker.
  // false on timeout (timed_out() then true), EOF or error.
  bool read_marked_line(const std::string& marker, Clock::time_point deadline, std::string* line);
  // SIGKILL + reap. Fills exit status fields.
  void kill_and_wait();
  // Reaps an exited child (after EOF) within `grace`.
  void wait_exit(std::chrono::milliseconds grace);

  bool timed_out() const { return timed_out_; }
  int exit_code() const { return exit_code_; }
  int term_signal() const { return term_signal_; }
  const std::string& err() const { return err_; }

 private:
  void drain_err();
  void reap(int status);
  pid_t pid_ = -1;
  int io_ = -1, errfd_ = -1;
  std::string outbuf_, err_;
  bool timed_out_ = false;
  int exit_code_ = -1, term_signal_ = 0;
};

}  // namespace grove::reward
