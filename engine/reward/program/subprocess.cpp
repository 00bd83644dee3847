#include "engine/reward/program/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

extern char** environ;

namespace grove::reward {

ChildProcess::~ChildProcess() { kill_and_wait(); }

bool ChildProcess::start(const std::vector<std::string>& argv, const std::vector<std::string>& env_extra,
                         std::string* error, const std::vector<int>& inherit_fds) {
  kill_and_wait();
  timed_out_ = false;
  exit_code_ = -1;
  term_signal_ = 0;
  outbuf_.clear();
  err_.clear();
  if (argv.empty() || access(argv[0].c_str(), X_OK) != 0) {
    *error = "cannot execute " + (argv.empty() ? std::string("(nothing)") : argv[0]) + ": " + std::strerror(errno);
    return false;
  }
  int io[2], ep[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, io) != 0) {
    *error = std::string("socketpair: ") + std::strerror(errno);
    return false;
  }
  if (pipe2(ep, O_CLOEXEC) != 0) {
    close(io[0]);
    close(io[1]);
    *error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, io[1], 0);
  posix_spawn_file_actions_adddup2(&fa, io[1], 1);
  posix_spawn_file_actions_adddup2(&fa, ep[1], 2);
  // dup2 clears FD_CLOEXEC on the copy; a source fd equal to its target would keep it,
  // so none of ours is below 3 + inherit_fds.size() in practice (0-2 are taken).
  for (size_t i = 0; i < inherit_fds.size(); ++i)
    posix_spawn_file_actions_adddup2(&fa, inherit_fds[i], static_cast<int>(3 + i));
  posix_spawn_file_actions_addclosefrom_np(&fa, static_cast<int>(3 + inherit_fds.size()));
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> envs;
  for (char** e = environ; e && *e; ++e) envs.emplace_back(*e);
  envs.insert(envs.end(), env_extra.begin(), env_extra.end());
  std::vector<char*> envp;
  for (auto& e : envs) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  close(io[1]);
  close(ep[1]);
  if (rc != 0) {
    close(io[0]);
    close(ep[0]);
    *error = "posix_spawn " + argv[0] + ": " + std::strerror(rc);
    return false;
  }
  pid_ = pid;
  io_ = io[0];
  errfd_ = ep[0];
  fcntl(io_, F_SETFL, fcntl(io_, F_GETFL) | O_NONBLOCK);
  fcntl(errfd_, F_SETFL, fcntl(errfd_, F_GETFL) | O_NONBLOCK);
  return true;
}

void ChildProcess::drain_err() {
  char buf[8192];
  while (errfd_ >= 0) {
    ssize_t n = read(errfd_, buf, sizeof buf);
    if (n > 0) {
      if (err_.size() < (1u << 20)) err_.append(buf, static_cast<size_t>(n));
    } else {
      if (n == 0) {
        close(errfd_);
        errfd_ = -1;
      }
      break;
    }
  }
}

bool ChildProcess::send(const std::string& data, Clock::time_point deadline) {
  size_t done = 0;
  while (done < data.size()) {
    if (Clock::now() >= deadline) {
      timed_out_ = true;
      return false;
    }
    pollfd p{io_, POLLOUT, 0};
    int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
    if (poll(&p, 1, std::max(1, std::min(ms, 200))) <= 0) {
      drain_err();
      continue;
    }
    ssize_t w = ::send(io_, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (w > 0) done += static_cast<size_t>(w);
    else if (w < 0 && errno != EAGAIN && errno != EINTR) return false;
  }
  return true;
}

bool ChildProcess::read_marked_line(const std::string& marker, Clock::time_point deadline, std::string* line) {
  char buf[65536];
  for (;;) {
    size_t nl;
    while ((nl = outbuf_.find('\n')) != std::string::npos) {
      std::string l = outbuf_.substr(0, nl);
      outbuf_.erase(0, nl + 1);
      if (l.rfind(marker, 0) == 0) {
        *line = l.substr(marker.size());
        return true;
      }
    }
    if (Clock::now() >= deadline) {
      timed_out_ = true;
      return false;
    }
    pollfd p[2] = {{io_, POLLIN, 0}, {errfd_, POLLIN, 0}};
    int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
    int r = poll(p, errfd_ >= 0 ? 2 : 1, std::max(1, std::min(ms, 200)));
    if (r < 0 && errno != EINTR) return false;
    if (errfd_ >= 0 && (p[1].revents & (POLLIN | POLLHUP))) drain_err();
    if (p[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      ssize_t n = read(io_, buf, sizeof buf);
      if (n > 0) {
        if (outbuf_.size() < (64u << 20)) outbuf_.append(buf, static_cast<size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        drain_err();
        return false;  // EOF: the child died
      }
    }
  }
}

void ChildProcess::reap(int status) {
  if (WIFEXITED(status)) exit_code_ = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) term_signal_ = WTERMSIG(status);
}

void ChildProcess::wait_exit(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return;
  auto until = Clock::now() + grace;
  int status = 0;
  while (Clock::now() < until) {
    pid_t w = waitpid(pid_, &status, WNOHANG);
    if (w == pid_) {
      reap(status);
      pid_ = -1;
      break;
    }
    usleep(2000);
  }
  drain_err();
  if (pid_ > 0) kill_and_wait();
}

void ChildProcess::kill_and_wait() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    if (term_signal_ == 0 && exit_code_ < 0) reap(status);
    pid_ = -1;
  }
  if (io_ >= 0) close(io_);
  if (errfd_ >= 0) {
    drain_err();
    if (errfd_ >= 0) close(errfd_);
  }
  io_ = errfd_ = -1;
}

}  // namespace grove::reward
