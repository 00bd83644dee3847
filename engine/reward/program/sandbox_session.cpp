#include "engine/reward/program/sandbox_session.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

#include "engine/model/body_state.h"
#include "engine/reward/program/sandbox_protocol.h"
#include "engine/reward/program/source_limits.h"
#include "engine/reward/program/subprocess.h"
#include "engine/reward/program/validate_program.h"

namespace grove::reward {

std::string IsolationInfo::summary() const {
  std::vector<std::string> on, off;
  (seccomp ? on : off).push_back("seccomp");
  (landlock_abi > 0 ? on : off).push_back(landlock_abi > 0 ? "landlock v" + std::to_string(landlock_abi) : "landlock");
  if (user_namespace && network_namespace)
    on.push_back(std::string("user+net+mount namespaces") + (readonly_mounts ? " (read-only mounts)" : ""));
  else off.push_back("namespaces");
  (rlimits ? on : off).push_back("rlimits");
  std::string s;
  for (const auto& x : on) s += (s.empty() ? "" : ", ") + x;
  if (!off.empty()) {
    s += "; missing:";
    for (const auto& x : off) s += " " + x;
    for (const auto& n : notes) s += " [" + n + "]";
  }
  return s;
}

IsolationInfo parse_isolation(const std::string& text) {
  IsolationInfo i;
  try {
    auto j = nlohmann::json::parse(text);
    i.rlimits = j.value("rlimits", false);
    i.user_namespace = j.value("user_namespace", false);
    i.network_namespace = j.value("network_namespace", false);
    i.readonly_mounts = j.value("readonly_mounts", false);
    i.seccomp = j.value("seccomp", false);
    i.landlock_abi = j.value("landlock_abi", 0);
    i.notes = j.value("notes", std::vector<std::string>{});
  } catch (const std::exception& e) {
    i.notes.push_back(std::string("unreadable isolation report: ") + e.what());
  }
  return i;
}

struct SandboxSession::Impl {
  ChildProcess child;
  IsolationInfo isolation;
  int memfd = -1;
  float* map = nullptr;
  size_t mapped = 0;  // bytes
  std::string dead;   // why the session ended (every later call throws it)
  int64_t calls = 0;
  ~Impl() {
    if (map) munmap(map, mapped);
    if (memfd >= 0) close(memfd);
  }
};

SandboxSession::SandboxSession(SandboxLimits limits) : limits_(limits), impl_(std::make_unique<Impl>()) {}
SandboxSession::~SandboxSession() = default;

const IsolationInfo& SandboxSession::isolation() const { return impl_->isolation; }

namespace {
std::chrono::milliseconds ms(double s) { return std::chrono::milliseconds(static_cast<int64_t>(s * 1000)); }
std::string secs(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}
std::string tail(const std::string& s) { return s.size() > 2000 ? s.substr(s.size() - 2000) : s; }

// After a failed exchange: why the child is gone, as a ProgramError.
ProgramError child_failure(ChildProcess& c, const std::string& doing, double limit_s, int64_t memory_mb) {
  if (c.timed_out()) {
    c.kill_and_wait();
    return ProgramError("timeout", doing + " did not finish within its time limit of " + secs(limit_s) +
                                       " s (an infinite loop or far too much work); the sandbox was stopped");
  }
  c.wait_exit(std::chrono::milliseconds(500));
  const std::string err = c.err();
  if (err.find("bad_alloc") != std::string::npos || err.find("allocate") != std::string::npos)
    return ProgramError("memory", doing + " ran out of memory under the sandbox limit of " + secs(memory_mb) + " MB");
  if (c.term_signal() != 0)
    return ProgramError("crash", doing + ": the reward sandbox died with signal " + std::to_string(c.term_signal()) +
                                     " (" + strsignal(c.term_signal()) + ")" + (err.empty() ? "" : ":\n" + tail(err)));
  return ProgramError("crash", doing + ": the reward sandbox exited with code " + std::to_string(c.exit_code()) +
                                   (err.empty() ? "" : ":\n" + tail(err)));
}
}  // namespace

NormalizeResult SandboxSession::load(const std::string& source, const RewardModelInfo& info) {
  std::lock_guard<std::mutex> lock(mu_);
  Impl& im = *impl_;
  // Refuse oversized input before starting anything (the child checks again).
  SourceCheck sc = check_source_limits(source);
  if (!sc.ok) throw ProgramError("normalize", sc.error, sc.line);
  // The shared batch memory: sealed against shrinking, so the child cannot make the
  // parent's mapping fault. Above fd 9, so dup2 to fd 3 in the child clears CLOEXEC.
  int fd = memfd_create("grove-reward-batch", MFD_CLOEXEC | MFD_ALLOW_SEALING);
  if (fd < 0) throw ProgramError("sandbox", std::string("memfd_create: ") + std::strerror(errno));
  im.memfd = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  if (im.memfd < 0 || fcntl(im.memfd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_SEAL) != 0)
    throw ProgramError("sandbox", std::string("sealing the batch memory: ") + std::strerror(errno));
  std::string err;
  if (!im.child.start({sandbox_path(), "--serve", "--memory-mb", std::to_string(limits_.memory_mb)},
                      {"OMP_NUM_THREADS=1", "MKL_NUM_THREADS=1"}, &err, {im.memfd}))
    throw ProgramError("sandbox", "cannot start the reward sandbox: " + err +
                                      " (build the grove-reward-sandbox target or set GROVE_REWARD_SANDBOX)");
  std::string line;
  if (!im.child.read_marked_line(kReadyMarker, ChildProcess::Clock::now() + ms(limits_.startup_timeout_s), &line)) {
    im.child.kill_and_wait();
    throw ProgramError("sandbox", "the reward sandbox did not start within " + secs(limits_.startup_timeout_s) + " s" +
                                      (im.child.err().empty() ? "" : ": " + tail(im.child.err())));
  }
  im.isolation = parse_isolation(line);
  auto deadline = ChildProcess::Clock::now() + ms(limits_.load_timeout_s);
  LoadResult r;
  if (!im.child.send(encode_load(source, info, limits_.check_ops) + "\n", deadline) ||
      !im.child.read_marked_line(kResultMarker, deadline, &line) || !decode_load_result(line, &r, &err)) {
    ProgramError e = child_failure(im.child, "loading the reward program", limits_.load_timeout_s, limits_.memory_mb);
    im.dead = e.what();
    throw e;
  }
  if (!r.ok) {
    im.child.kill_and_wait();
    im.dead = r.error;
    throw ProgramError(r.stage, r.error, r.line);
  }
  return r.normalization;
}

env::RewardTerms SandboxSession::evaluate(const env::StepBatch& b) {
  std::lock_guard<std::mutex> lock(mu_);
  Impl& im = *impl_;
  if (!im.dead.empty()) throw ProgramError("sandbox", "the reward sandbox was stopped earlier: " + im.dead);
  if (!im.child.running()) throw ProgramError("sandbox", "the reward program was not loaded");
  const ShmLayout L = ShmLayout::of(b.n, b.bodies, b.dofs);
  const size_t N = static_cast<size_t>(std::max(0, b.n));
  if (b.body_states.size() != N * b.bodies * model::kBodyStateWidth)
    throw ProgramError("check", "StepBatch body_states has " + std::to_string(b.body_states.size()) +
                                    " floats, expected n*bodies*" + std::to_string(model::kBodyStateWidth) + " = " + std::to_string(N * b.bodies * model::kBodyStateWidth));
  // Grow the mapping when the batch needs more (it never shrinks: sealed).
  const size_t bytes = std::max<size_t>(L.floats * sizeof(float), 4096);
  if (bytes > im.mapped) {
    if (im.map) munmap(im.map, im.mapped);
    im.map = nullptr;
    if (ftruncate(im.memfd, static_cast<off_t>(bytes)) != 0)
      throw ProgramError("sandbox", std::string("growing the batch memory: ") + std::strerror(errno));
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, im.memfd, 0);
    if (p == MAP_FAILED) throw ProgramError("sandbox", std::string("mapping the batch memory: ") + std::strerror(errno));
    im.map = static_cast<float*>(p);
    im.mapped = bytes;
  }
  auto put = [&](size_t at, const std::vector<float>& v, size_t count) {
    if (v.size() == count) std::memcpy(im.map + at, v.data(), count * sizeof(float));
    else std::memset(im.map + at, 0, count * sizeof(float));
  };
  put(L.body_states, b.body_states, N * b.bodies * model::kBodyStateWidth);
  put(L.dof_pos, b.dof_pos, N * b.dofs);
  put(L.dof_vel, b.dof_vel, N * b.dofs);
  put(L.contacts, b.contacts, N * b.bodies);
  put(L.progress, b.progress, N);
  auto deadline = ChildProcess::Clock::now() + ms(limits_.call_timeout_s);
  std::string line, err;
  EvalResult r;
  const std::string doing = "the reward program (a call on " + std::to_string(b.n) + " environments)";
  if (!im.child.send(encode_eval(b.n, b.bodies, b.dofs, im.mapped) + "\n", deadline) ||
      !im.child.read_marked_line(kResultMarker, deadline, &line) || !decode_eval_result(line, &r, &err)) {
    ProgramError e = child_failure(im.child, doing, limits_.call_timeout_s, limits_.memory_mb);
    im.dead = e.what();
    throw e;
  }
  if (!r.ok) {
    // A failed allocation may leave the child in a poor state; any failure ends the run.
    if (r.stage == "memory") {
      im.child.kill_and_wait();
      im.dead = r.error;
    }
    throw ProgramError(r.stage, r.error, r.line);
  }
  if (r.names.size() > static_cast<size_t>(kMaxComponents))
    throw ProgramError("check", std::to_string(r.names.size()) + " components; at most " +
                                    std::to_string(kMaxComponents) + " are supported");
  ++im.calls;
  env::RewardTerms t;
  t.total.assign(im.map + L.total, im.map + L.total + N);
  t.names = r.names;
  for (size_t c = 0; c < r.names.size(); ++c)
    t.values.emplace_back(im.map + L.components + c * N, im.map + L.components + (c + 1) * N);
  return t;
}

}  // namespace grove::reward
