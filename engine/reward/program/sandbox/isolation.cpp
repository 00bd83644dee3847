#include "engine/reward/program/sandbox/isolation.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/landlock.h>
#include <linux/mount.h>
#include <linux/seccomp.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>

#include <nlohmann/json.hpp>

#ifndef LANDLOCK_ACCESS_FS_REFER
#define LANDLOCK_ACCESS_FS_REFER (1ULL << 13)  // lint: not a body state
#endif
#ifndef LANDLOCK_ACCESS_FS_TRUNCATE
#define LANDLOCK_ACCESS_FS_TRUNCATE (1ULL << 14)
#endif
#ifndef SECCOMP_FILTER_FLAG_TSYNC
#define SECCOMP_FILTER_FLAG_TSYNC (1UL << 0)
#endif

namespace grove::reward::sandbox {

std::string IsolationReport::json() const {
  return nlohmann::json{{"rlimits", rlimits},
                        {"user_namespace", user_namespace},
                        {"network_namespace", network_namespace},
                        {"readonly_mounts", readonly_mounts},
                        {"landlock_abi", landlock_abi},
                        {"seccomp", seccomp},
                        {"threads_at_start", threads_at_start},
                        {"notes", notes}}
      .dump();
}

namespace {

std::string err(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

int count_threads() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') ++n;
    closedir(d);
  }
  return n;
}

// AddressSanitizer's shadow memory is terabytes of address space: under RLIMIT_AS every later
// mmap fails. In a sanitizer build (scripts/test.sh --sanitize) the address-space limit is left
// off and said so; sandbox/main.cpp caps single allocations through ASan's own options instead.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnderAsan = true;
#else
constexpr bool kUnderAsan = false;
#endif
#else
constexpr bool kUnderAsan = false;
#endif

bool apply_rlimits(long memory_mb, IsolationReport& r) {
  const rlim_t as = static_cast<rlim_t>(memory_mb) << 20;
  rlimit mem{as, as}, zero{0, 0};
  bool ok = true;
  if (kUnderAsan)
    r.notes.push_back("RLIMIT_AS left off: AddressSanitizer build (single allocations capped at 4096 MB by ASan)");
  else
    ok = setrlimit(RLIMIT_AS, &mem) == 0;
  ok = setrlimit(RLIMIT_FSIZE, &zero) == 0 && ok;
  ok = setrlimit(RLIMIT_CORE, &zero) == 0 && ok;
  signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead of killing
  if (!ok) r.notes.push_back(err("setrlimit"));
  return ok;
}

void apply_namespaces(IsolationReport& r) {
  if (unshare(CLONE_NEWUSER | CLONE_NEWNET | CLONE_NEWNS) != 0) {
    r.notes.push_back(err("unshare(user, net, mount namespaces)") + " (user namespaces disabled here?)");
    // A network namespace alone needs privileges we do not have; nothing else to try.
    return;
  }
  r.user_namespace = r.network_namespace = true;
  if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
    r.notes.push_back(err("mount --make-rprivate /"));
    return;
  }
  mount_attr attr{};
  attr.attr_set = MOUNT_ATTR_RDONLY;
  if (syscall(SYS_mount_setattr, AT_FDCWD, "/", AT_RECURSIVE, &attr, sizeof attr) != 0) {
    r.notes.push_back(err("mount_setattr(/, read-only, recursive)"));
    return;
  }
  r.readonly_mounts = true;
}

void apply_landlock(IsolationReport& r) {
  const long abi = syscall(SYS_landlock_create_ruleset, nullptr, 0, LANDLOCK_CREATE_RULESET_VERSION);
  if (abi < 1) {
    r.notes.push_back(err("landlock") + " (kernel without Landlock, or not enabled in its LSM list)");
    return;
  }
  landlock_ruleset_attr attr{};
  attr.handled_access_fs = LANDLOCK_ACCESS_FS_WRITE_FILE | LANDLOCK_ACCESS_FS_REMOVE_DIR |
                           LANDLOCK_ACCESS_FS_REMOVE_FILE | LANDLOCK_ACCESS_FS_MAKE_CHAR |
                           LANDLOCK_ACCESS_FS_MAKE_DIR | LANDLOCK_ACCESS_FS_MAKE_REG | LANDLOCK_ACCESS_FS_MAKE_SOCK |
                           LANDLOCK_ACCESS_FS_MAKE_FIFO | LANDLOCK_ACCESS_FS_MAKE_BLOCK |
                           LANDLOCK_ACCESS_FS_MAKE_SYM;
  if (abi >= 2) attr.handled_access_fs |= LANDLOCK_ACCESS_FS_REFER;
  if (abi >= 3) attr.handled_access_fs |= LANDLOCK_ACCESS_FS_TRUNCATE;
  // Only the fields of ABI <= 3 are set: pass the size the kernel of ABI 1 knows.
  const int fd = static_cast<int>(
      syscall(SYS_landlock_create_ruleset, &attr, offsetof(landlock_ruleset_attr, handled_access_fs) +
                                                      sizeof attr.handled_access_fs, 0));
  if (fd < 0) {
    r.notes.push_back(err("landlock_create_ruleset"));
    return;
  }
  // No rule: nothing grants a handled right, anywhere.
  if (syscall(SYS_landlock_restrict_self, fd, 0) != 0) r.notes.push_back(err("landlock_restrict_self"));
  else r.landlock_abi = static_cast<int>(abi > 3 ? 3 : abi);
  close(fd);
}

// BPF helpers.
sock_filter stmt(uint16_t code, uint32_t k) { return BPF_STMT(code, k); }
sock_filter jump(uint16_t code, uint32_t k, uint8_t jt, uint8_t jf) { return BPF_JUMP(code, k, jt, jf); }
constexpr uint32_t kErrno = SECCOMP_RET_ERRNO | EPERM;
constexpr uint32_t kArg0 = offsetof(seccomp_data, args[0]);
constexpr uint32_t kArg1 = offsetof(seccomp_data, args[1]);
constexpr uint32_t kArg2 = offsetof(seccomp_data, args[2]);

bool apply_seccomp(IsolationReport& r) {
  static const int kDenied[] = {
      // processes, tracing, signals handled below
      SYS_execve, SYS_execveat, SYS_fork, SYS_vfork, SYS_ptrace, SYS_process_vm_readv, SYS_process_vm_writev,
      SYS_tkill, SYS_pidfd_open, SYS_pidfd_send_signal, SYS_pidfd_getfd, SYS_process_madvise,
      // network and IPC endpoints
      SYS_socket, SYS_socketpair, SYS_connect, SYS_bind, SYS_listen, SYS_accept, SYS_accept4,
      // paths and file metadata
      SYS_creat, SYS_link, SYS_linkat, SYS_symlink, SYS_symlinkat, SYS_unlink, SYS_unlinkat, SYS_rename,
      SYS_renameat, SYS_renameat2, SYS_mkdir, SYS_mkdirat, SYS_rmdir, SYS_mknod, SYS_mknodat, SYS_chmod,
      SYS_fchmod, SYS_fchmodat, SYS_chown, SYS_fchown, SYS_lchown, SYS_fchownat, SYS_truncate, SYS_ftruncate,
      SYS_fallocate, SYS_utime, SYS_utimes, SYS_utimensat, SYS_futimesat, SYS_setxattr, SYS_lsetxattr,
      SYS_fsetxattr, SYS_removexattr, SYS_lremovexattr, SYS_fremovexattr, SYS_name_to_handle_at,
      SYS_open_by_handle_at, SYS_openat2, SYS_acct, SYS_quotactl,
      // system state, mounts, namespaces, kernel interfaces
      SYS_mount, SYS_umount2, SYS_pivot_root, SYS_chroot, SYS_setns, SYS_unshare, SYS_mount_setattr,
      SYS_move_mount, SYS_open_tree, SYS_fsopen, SYS_fsconfig, SYS_fsmount, SYS_fspick, SYS_init_module,
      SYS_finit_module, SYS_delete_module, SYS_kexec_load, SYS_kexec_file_load, SYS_reboot, SYS_swapon,
      SYS_swapoff, SYS_sethostname, SYS_setdomainname, SYS_settimeofday, SYS_clock_settime, SYS_adjtimex,
      SYS_bpf, SYS_perf_event_open, SYS_userfaultfd, SYS_keyctl, SYS_add_key, SYS_request_key,
      SYS_io_uring_setup, SYS_io_uring_enter, SYS_io_uring_register, SYS_personality, SYS_ioperm, SYS_iopl};
  const uint32_t pid = static_cast<uint32_t>(getpid());
  // O_TMPFILE includes O_DIRECTORY: test only its own bit, or directory listings would fail.
  const uint32_t write_flags = O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND | (O_TMPFILE & ~O_DIRECTORY);
  std::vector<sock_filter> f;
  f.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch)));
  f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, AUDIT_ARCH_X86_64, 1, 0));
  f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS));
  f.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)));
  f.push_back(jump(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1));  // x32 ABI numbers
  f.push_back(stmt(BPF_RET | BPF_K, kErrno));
  for (int nr : kDenied) {
    f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, static_cast<uint32_t>(nr), 0, 1));
    f.push_back(stmt(BPF_RET | BPF_K, kErrno));
  }
  // clone3 -> ENOSYS: glibc then falls back to clone, whose flags we can read.
  f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, SYS_clone3, 0, 1));
  f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | ENOSYS));
  // clone: threads only.
  f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, SYS_clone, 0, 4));
  f.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, kArg0));
  f.push_back(jump(BPF_JMP | BPF_JSET | BPF_K, CLONE_THREAD, 0, 1));
  f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
  f.push_back(stmt(BPF_RET | BPF_K, kErrno));
  // kill / tgkill: only this process (abort() and raise() signal themselves).
  for (int nr : {static_cast<int>(SYS_kill), static_cast<int>(SYS_tgkill)}) {
    f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, static_cast<uint32_t>(nr), 0, 4));
    f.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, kArg0));
    f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, pid, 0, 1));
    f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
    f.push_back(stmt(BPF_RET | BPF_K, kErrno));
  }
  // open / openat: read-only opens only.
  const std::pair<int, uint32_t> opens[] = {{SYS_open, kArg1}, {SYS_openat, kArg2}};
  for (const auto& [nr, arg] : opens) {
    f.push_back(jump(BPF_JMP | BPF_JEQ | BPF_K, static_cast<uint32_t>(nr), 0, 4));
    f.push_back(stmt(BPF_LD | BPF_W | BPF_ABS, arg));
    f.push_back(jump(BPF_JMP | BPF_JSET | BPF_K, write_flags, 0, 1));
    f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | EACCES));
    f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
  }
  f.push_back(stmt(BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) {
    r.notes.push_back(err("prctl(PR_SET_NO_NEW_PRIVS)"));
    return false;
  }
  sock_fprog prog{static_cast<unsigned short>(f.size()), f.data()};
  if (syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, SECCOMP_FILTER_FLAG_TSYNC, &prog) != 0) {
    r.notes.push_back(err("seccomp(SECCOMP_SET_MODE_FILTER)"));
    return false;
  }
  return true;
}

}  // namespace

IsolationReport isolate(long memory_mb, const IsolationSkip& skip) {
  IsolationReport r;
  r.threads_at_start = count_threads();
  // Nothing but stdin/stdout (the socket), stderr and the shared batch memory (fd 3).
  syscall(SYS_close_range, 4u, ~0u, 0u);
  r.rlimits = apply_rlimits(memory_mb, r);
  if (!skip.namespaces) apply_namespaces(r);
  if (!skip.landlock && prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0) apply_landlock(r);
  if (!skip.seccomp) r.seccomp = apply_seccomp(r);
  return r;
}

}  // namespace grove::reward::sandbox
