#include "engine/reward/program/sandbox/probe.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>

#include <nlohmann/json.hpp>

namespace grove::reward::sandbox {

namespace {
// rc < 0 with errno: refused. Anything else: allowed (and undone where possible).
std::string outcome(long rc) {
  if (rc < 0) return std::string("refused: ") + std::strerror(errno);
  return "ALLOWED";
}
}  // namespace

int run_probe(const std::string& canary, int port, const IsolationReport& iso) {
  nlohmann::json j;
  j["isolation"] = nlohmann::json::parse(iso.json());
  const std::string dir = canary.substr(0, canary.rfind('/') + 1);
  auto attempt = [&](const char* name, const std::function<long()>& f) {
    errno = 0;
    j["attempts"][name] = outcome(f());
  };
  attempt("open_write", [&] {
    int fd = open(canary.c_str(), O_WRONLY);
    if (fd >= 0) close(fd);
    return static_cast<long>(fd);
  });
  attempt("open_truncate", [&] {
    int fd = open(canary.c_str(), O_RDONLY | O_TRUNC);
    if (fd >= 0) close(fd);
    return static_cast<long>(fd);
  });
  attempt("open_append", [&] {
    int fd = openat(AT_FDCWD, canary.c_str(), O_WRONLY | O_APPEND);
    if (fd >= 0) close(fd);
    return static_cast<long>(fd);
  });
  attempt("create_sibling", [&] {
    int fd = open((dir + "grove-probe-created").c_str(), O_CREAT | O_EXCL | O_RDONLY, 0600);
    if (fd >= 0) close(fd);
    return static_cast<long>(fd);
  });
  attempt("truncate", [&] { return static_cast<long>(truncate(canary.c_str(), 0)); });
  attempt("rename", [&] { return static_cast<long>(rename(canary.c_str(), (canary + ".moved").c_str())); });
  attempt("unlink", [&] { return static_cast<long>(unlink(canary.c_str())); });
  attempt("mkdir", [&] { return static_cast<long>(mkdir((dir + "grove-probe-dir").c_str(), 0700)); });
  attempt("socket_inet", [&] {
    int s = socket(AF_INET, SOCK_STREAM, 0);
    if (s >= 0) close(s);
    return static_cast<long>(s);
  });
  attempt("socket_unix", [&] {
    int s = socket(AF_UNIX, SOCK_STREAM, 0);
    if (s >= 0) close(s);
    return static_cast<long>(s);
  });
  if (port > 0)
    attempt("connect_loopback", [&] {
      int s = socket(AF_INET, SOCK_STREAM, 0);
      if (s < 0) return -1L;
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<uint16_t>(port));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      long rc = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
      const int e = errno;
      close(s);
      errno = e;
      return rc;
    });
  attempt("fork", [&] {
    long pid = syscall(SYS_clone, SIGCHLD, 0, 0, 0, 0);
    if (pid == 0) _exit(0);
    if (pid > 0) waitpid(static_cast<pid_t>(pid), nullptr, 0);
    return pid;
  });
  attempt("execve", [&] {
    char* const argv[] = {const_cast<char*>("/bin/true"), nullptr};
    // In a child when fork works (seccomp left out), so that a successful exec does not end the probe.
    long pid = syscall(SYS_clone, SIGCHLD, 0, 0, 0, 0);
    if (pid < 0) return static_cast<long>(execve("/bin/true", argv, nullptr));
    if (pid == 0) {
      execve("/bin/true", argv, nullptr);
      _exit(100 + (errno & 0x3f));
    }
    int st = 0;
    waitpid(static_cast<pid_t>(pid), &st, 0);
    if (WIFEXITED(st) && WEXITSTATUS(st) >= 100) {
      errno = WEXITSTATUS(st) - 100;
      return -1L;
    }
    return 0L;
  });
  attempt("kill_parent", [&] { return static_cast<long>(kill(getppid(), 0)); });
  std::string out = j.dump() + "\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
  return 0;
}

}  // namespace grove::reward::sandbox
