// Isolation of the reward sandbox child (Linux), applied at the top of main(), before
// LibTorch starts any thread, so every thread inherits it. Layers, each checked at run
// time and reported (IsolationReport -> the READY line -> `grove reward check`):
//
//   1. rlimits: RLIMIT_AS (memory), RLIMIT_FSIZE 0 (no file can grow), RLIMIT_CORE 0.
//   2. namespaces: unshare(CLONE_NEWUSER | CLONE_NEWNET | CLONE_NEWNS): no network
//      interface but a downed loopback; the whole mount tree remounted read-only
//      (mount_setattr MOUNT_ATTR_RDONLY, recursive). Unavailable in some containers
//      (user namespaces disabled): reported, the other layers still hold.
//   3. Landlock (ABI 1-3, whatever the kernel has): every write-type file-system right
//      handled with no rule granting it, so no file can be created, written, truncated
//      (ABI 3), renamed or removed anywhere. Unavailable (kernel without Landlock, or
//      not in the LSM list): reported, seccomp still refuses write opens.
//   4. seccomp-bpf (hand-written filter, default allow, TSYNC): refuses with EPERM
//      opening files for writing/creating/truncating, every path-changing syscall
//      (unlink, rename, mkdir, link, chmod, chown, truncate, ftruncate, ...), socket
//      creation (no network, not even UNIX sockets), exec, fork (clone without
//      CLONE_THREAD), ptrace, signals to other processes, mount/namespace/module/bpf/
//      perf/io_uring/keyring calls. Required: when it cannot be installed the child
//      refuses to start unless GROVE_SANDBOX_ALLOW_WEAK=1 is set (then it runs with the
//      remaining layers and says so).
#pragma once

#include <string>
#include <vector>

namespace grove::reward::sandbox {

struct IsolationReport {
  bool rlimits = false;
  bool user_namespace = false;
  bool network_namespace = false;
  bool readonly_mounts = false;
  int landlock_abi = 0;  // 0: not applied
  bool seccomp = false;
  int threads_at_start = 0;
  std::vector<std::string> notes;  // why a layer is missing
  std::string json() const;
};

// Layers that can be left out — only by `--probe` (to show each layer holds on its own).
struct IsolationSkip {
  bool namespaces = false, landlock = false, seccomp = false;
};

// Applies every layer it can (fds above 3 are closed first). memory_mb: RLIMIT_AS.
IsolationReport isolate(long memory_mb, const IsolationSkip& skip = {});

}  // namespace grove::reward::sandbox
