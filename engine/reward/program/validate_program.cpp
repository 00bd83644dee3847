#include "engine/reward/program/validate_program.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/sandbox_protocol.h"
#include "engine/reward/program/source_limits.h"
#include "engine/reward/program/state_batches.h"
#include "engine/reward/program/subprocess.h"

#ifndef GROVE_REWARD_SANDBOX_PATH
#define GROVE_REWARD_SANDBOX_PATH ""
#endif

namespace grove::reward {

std::string ValidationResult::report() const {
  std::ostringstream o;
  if (ok) {
    o << "ok: components [";
    for (size_t i = 0; i < components.size(); ++i) o << (i ? ", " : "") << components[i];
    o << "], mean total " << mean_total << ", std " << std_total << ", " << seconds_per_call * 1e3
      << " ms per call\n";
  } else {
    o << stage << " error" << (line > 0 ? " at line " + std::to_string(line) : std::string()) << ":\n" << error
      << "\n";
  }
  if (!normalization.rewrites.empty()) o << "normalisation rewrites:\n" << normalization.rewrites_text();
  return o.str();
}

std::string sandbox_path() {
  if (const char* e = std::getenv("GROVE_REWARD_SANDBOX"); e && *e) return e;
  std::string baked = GROVE_REWARD_SANDBOX_PATH;
  if (!baked.empty() && access(baked.c_str(), X_OK) == 0) return baked;
  char self[4096];
  ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string p(self, static_cast<size_t>(n));
    p = p.substr(0, p.rfind('/') + 1) + "grove-reward-sandbox";
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return baked.empty() ? std::string("grove-reward-sandbox") : baked;
}

namespace {
std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}
bool finite_all(const std::vector<float>& v, size_t* bad) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) {
      *bad = i;
      return false;
    }
  return true;
}
bool good_name(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  for (unsigned char c : n)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}
}  // namespace

ValidationResult dry_run_in_process(const std::string& original, const NormalizeResult& norm,
                                    const env::StepBatch& batch, int repeats, bool check_ops) {
  ValidationResult r;
  r.normalization = norm;
  std::unique_ptr<RewardProgram> prog;
  try {
    prog = RewardProgram::from_normalized(original, norm, check_ops);
    env::RewardTerms t = prog->evaluate(batch);
    // Timed repeats.
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) t = prog->evaluate(batch);
    r.seconds_per_call =
        repeats > 0 ? std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats : 0.0;
    size_t bad = 0;
    if (!finite_all(t.total, &bad)) {
      r.stage = "check";
      r.error = "the total reward is not finite (" + std::to_string(t.total[bad]) + ") for environment " +
                std::to_string(bad) + " of the dry-run batch";
      return r;
    }
    if (t.names.size() > 32) {
      r.stage = "check";
      r.error = std::to_string(t.names.size()) + " components; at most 32 are supported";
      return r;
    }
    for (size_t c = 0; c < t.names.size(); ++c) {
      if (!good_name(t.names[c])) {
        r.stage = "check";
        r.error = "component name \"" + t.names[c] + "\" must be 1-64 printable characters";
        return r;
      }
      if (!finite_all(t.values[c], &bad)) {
        r.stage = "check";
        r.error = "component \"" + t.names[c] + "\" is not finite (" + std::to_string(t.values[c][bad]) +
                  ") for environment " + std::to_string(bad) + " of the dry-run batch";
        return r;
      }
    }
    // 1- and 5-env slices: no hard-coded batch size (a program that branches on the
    // size of the dry batch shows here; anything subtler meets the per-call limits of
    // the sandbox at run time).
    for (int k : {1, 5}) {
      if (batch.n <= k) continue;
      env::StepBatch part;
      size_batch(part, k, batch.bodies, batch.dofs);
      auto head = [](const std::vector<float>& from, std::vector<float>& to) {
        if (from.size() >= to.size()) std::copy(from.begin(), from.begin() + static_cast<long>(to.size()), to.begin());
      };
      head(batch.body_states, part.body_states);
      head(batch.dof_pos, part.dof_pos);
      head(batch.dof_vel, part.dof_vel);
      head(batch.contacts, part.contacts);
      head(batch.progress, part.progress);
      env::RewardTerms tk = prog->evaluate(part);
      if (tk.names != t.names) {
        r.stage = "check";
        r.error = "the component names change with the batch size (" + std::to_string(batch.n) + " vs " +
                  std::to_string(k) + " environments)";
        return r;
      }
    }
    r.components = t.names;
    double s = 0, s2 = 0;
    for (float v : t.total) {
      s += v;
      s2 += double(v) * v;
    }
    const double n = static_cast<double>(std::max<size_t>(1, t.total.size()));
    r.mean_total = s / n;
    r.std_total = std::sqrt(std::max(0.0, s2 / n - r.mean_total * r.mean_total));
    r.spread_score = r.std_total / (std::fabs(r.mean_total) + r.std_total + 1e-9);
    r.ok = true;
    r.stage = "ok";
  } catch (const ProgramError& e) {
    r.stage = e.stage;
    r.error = e.what();
    r.line = e.line;
    if (r.error.find("can't allocate memory") != std::string::npos ||
        r.error.find("std::bad_alloc") != std::string::npos)
      r.stage = "memory";
  } catch (const std::bad_alloc&) {
    r.stage = "memory";
    r.error = "out of memory (std::bad_alloc) under the sandbox memory limit";
  } catch (const std::exception& e) {
    r.stage = "run";
    r.error = e.what();
  }
  return r;
}

struct RewardSandbox::Impl {
  ChildProcess child;
  IsolationInfo isolation;
};

RewardSandbox::RewardSandbox(ValidationLimits limits) : limits_(limits), impl_(std::make_unique<Impl>()) {}
RewardSandbox::~RewardSandbox() = default;
const IsolationInfo& RewardSandbox::isolation() const { return impl_->isolation; }

ValidationResult RewardSandbox::validate(const std::string& source, const RewardModelInfo& info,
                                         const env::StepBatch* batch) {
  const ValidationLimits& lim = limits_;
  ValidationResult r;
  // Bounded input before anything else; the normaliser itself runs in the child.
  SourceCheck sc = check_source_limits(source);
  if (!sc.ok) {
    r.stage = "normalize";
    r.error = sc.error;
    r.line = sc.line;
    r.normalization.error = sc.error;
    r.normalization.error_line = sc.line;
    return r;
  }
  env::StepBatch generated;
  if (!batch) {
    generated = dry_batch(info, lim.batch_n, lim.seed);
    batch = &generated;
  }
  if (batch->bodies != static_cast<int>(info.body_names.size())) {
    r.stage = "check";
    r.error = "the batch has " + std::to_string(batch->bodies) + " bodies but the model " + info.name + " has " +
              std::to_string(info.body_names.size());
    return r;
  }
  const int cpu_s = static_cast<int>(std::ceil(lim.timeout_s)) + 1;
  auto ms = [](double s) { return std::chrono::milliseconds(static_cast<int64_t>(s * 1000)); };
  ChildProcess& c = impl_->child;
  std::string line;
  if (!c.running()) {
    std::string err;
    if (!c.start({sandbox_path(), "--memory-mb", std::to_string(lim.memory_mb), "--cpu-seconds",
                  std::to_string(cpu_s)},
                 {"OMP_NUM_THREADS=1", "MKL_NUM_THREADS=1"}, &err)) {
      r.stage = "sandbox";
      r.error = "cannot start the reward sandbox: " + err +
                " (build the grove-reward-sandbox target or set GROVE_REWARD_SANDBOX)";
      return r;
    }
    // Start-up (loading LibTorch, a warm-up compile) has its own limit: on a loaded
    // machine it can take seconds that must not count against the program.
    if (!c.read_marked_line(kReadyMarker, ChildProcess::Clock::now() + ms(lim.startup_timeout_s), &line)) {
      c.kill_and_wait();
      r.stage = "sandbox";
      r.error = "the reward sandbox did not start within " + seconds_text(lim.startup_timeout_s) + " s" +
                (c.err().empty() ? std::string() : ": " + c.err().substr(0, 2000));
      return r;
    }
    impl_->isolation = parse_isolation(line);
  }
  auto deadline = ChildProcess::Clock::now() + ms(lim.timeout_s);
  bool ok = c.send(encode_validate(source, info, *batch, lim.repeats, lim.check_ops) + "\n", deadline) &&
            c.read_marked_line(kResultMarker, deadline, &line);
  ValidationResult got;
  std::string perr;
  if (ok && decode_result(line, &got, &perr)) {
    // A failed allocation may leave the child in a poor state: start afresh next time.
    if (got.stage == "memory") c.kill_and_wait();
    return got;
  }
  auto tail = [](const std::string& s) { return s.size() > 2000 ? s.substr(s.size() - 2000) : s; };
  if (c.timed_out()) {
    c.kill_and_wait();
    r.stage = "timeout";
    r.error = "the reward program did not finish within its time limit of " + seconds_text(lim.timeout_s) +
              " s (an infinite loop or far too much work per step); the sandbox was killed";
    return r;
  }
  c.wait_exit(std::chrono::milliseconds(500));
  const std::string err = c.err();
  if (c.term_signal() == SIGXCPU || c.term_signal() == SIGKILL) {
    r.stage = "timeout";
    r.error = "the reward program exceeded its CPU time limit (" + std::to_string(cpu_s) + " s) and was killed";
  } else if (c.term_signal() != 0) {
    r.stage = "crash";
    r.error = "the reward sandbox died with signal " + std::to_string(c.term_signal()) + " (" +
              strsignal(c.term_signal()) + ")" + (err.empty() ? "" : ":\n" + tail(err));
  } else {
    r.stage = "crash";
    r.error = "the reward sandbox exited with code " + std::to_string(c.exit_code()) +
              (err.empty() ? "" : ":\n" + tail(err));
  }
  if (err.find("bad_alloc") != std::string::npos || err.find("allocate") != std::string::npos) r.stage = "memory";
  return r;
}

ValidationResult validate_program(const std::string& source, const RewardModelInfo& info,
                                  const env::StepBatch* batch, const ValidationLimits& lim) {
  RewardSandbox box(lim);
  return box.validate(source, info, batch);
}

}  // namespace grove::reward
