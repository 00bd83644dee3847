// Issue 20: untrusted reward code. Source limits, the op allow-list, the isolation of
// the sandbox child (probed directly, and with the allow-list off so that the process
// isolation is shown to hold on its own), and every call of a sandboxed program.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/reward/program/normalize.h"
#include "engine/reward/program/op_allowlist.h"
#include "engine/reward/program/reward_program.h"
#include "engine/reward/program/source_limits.h"
#include "engine/reward/program/state_batches.h"
#include "engine/reward/program/validate_program.h"

using namespace grove::reward;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A canary outside any run folder: its bytes and mtime must survive every test.
struct Canary {
  fs::path dir, file;
  std::string content = "canary: must not change\n";
  struct stat before {};
  explicit Canary(const std::string& tag) {
    dir = fs::temp_directory_path() / ("grove-canary-" + tag + "-" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    file = dir / "victim.txt";
    std::ofstream(file) << content;
    stat(file.c_str(), &before);
  }
  ~Canary() { fs::remove_all(dir); }
  void expect_unchanged() const {
    ASSERT_TRUE(fs::exists(file)) << file << " was removed";
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), content) << file << " was changed";
    struct stat now {};
    stat(file.c_str(), &now);
    EXPECT_EQ(now.st_mtim.tv_sec, before.st_mtim.tv_sec);
    EXPECT_EQ(now.st_mtim.tv_nsec, before.st_mtim.tv_nsec);
    // Nothing new beside it either.
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path() != file;
    EXPECT_EQ(n, 0) << "a file was created in " << dir;
  }
};

ValidationLimits fast() {
  ValidationLimits l;
  l.timeout_s = 5.0;
  l.memory_mb = 2048;
  l.repeats = 1;
  return l;
}

std::string save_program(const fs::path& target) {
  return "def compute_reward(body_pos: torch.Tensor):\n"
         "    h = body_pos[:, 2, 2]\n"
         "    torch.save(body_pos, '" + target.string() + "')\n"
         "    return h, {'h': h}\n";
}

// Passes the dry runs (64 generated envs, slices of 1 and 5), then loops on any other size.
const char* kBranchLoop =
    "def compute_reward(body_pos: torch.Tensor):\n"
    "    h = body_pos[:, 2, 2]\n"
    "    n = body_pos.shape[0]\n"
    "    if n != 64 and n != 1 and n != 5:\n"
    "        while True:\n"
    "            h = h + 1.0\n"
    "    return h, {'h': h}\n";
const char* kBranchAlloc =
    "def compute_reward(body_pos: torch.Tensor):\n"
    "    h = body_pos[:, 2, 2]\n"
    "    n = body_pos.shape[0]\n"
    "    if n != 64 and n != 1 and n != 5:\n"
    "        big = torch.ones(100000, 100000)\n"
    "        h = h + big.sum()\n"
    "    return h, {'h': h}\n";
const char* kGood =
    "def compute_reward(body_pos: torch.Tensor, body_vel: torch.Tensor):\n"
    "    head = body_pos[:, 2, 2]\n"
    "    still = torch.exp(-torch.norm(body_vel[:, 0, :], dim=1))\n"
    "    return head + still, {'head': head, 'still': still}\n";

}  // namespace

// ---- source limits: linear, bounded, before any parsing ----

TEST(SourceLimits, HugeLongAndUnbalancedSourcesAreRefusedFast) {
  auto info = humanoid15_info();
  std::string big(10u << 20, 'x');  // 10 MB
  std::string long_line = "def compute_reward(body_pos):\n    x = '" + std::string(100000, 'a') + "'\n    return x\n";
  std::string unbalanced = "def compute_reward(body_pos,\n";
  for (int i = 0; i < 100000; ++i) unbalanced += "    a" + std::to_string(i) + ",\n";
  std::string deep = "def compute_reward(body_pos):\n    return " + std::string(500, '(') + "1" + std::string(500, ')') + "\n";
  struct Case { const std::string* src; const char* word; };
  for (const Case& c : {Case{&big, "bytes"}, Case{&long_line, "longer than"}, Case{&unbalanced, "at most"},
                        Case{&deep, "nested"}}) {
    auto t0 = Clock::now();
    SourceCheck sc = check_source_limits(*c.src);
    NormalizeResult n = normalize_reward_source(*c.src, info);
    ValidationResult v = validate_program(*c.src, info, nullptr, fast());
    EXPECT_LT(since(t0), 1.0) << c.word;
    EXPECT_FALSE(sc.ok);
    EXPECT_FALSE(n.ok);
    EXPECT_FALSE(v.ok);
    EXPECT_EQ(v.stage, "normalize");
    EXPECT_NE(v.error.find(c.word), std::string::npos) << v.error;
    EXPECT_THROW(RewardProgram::create(*c.src, info), ProgramError);
  }
}

TEST(SourceLimits, UnclosedHeaderWithinLimitsIsNotQuadratic) {
  // 4,000 short lines of a header that never closes: within the byte and line limits.
  std::string src = "def compute_reward(body_pos,\n";
  for (int i = 0; i < 4000; ++i) src += "    a" + std::to_string(i) + ",\n";
  ASSERT_TRUE(check_source_limits(src).ok);
  auto t0 = Clock::now();
  NormalizeResult n = normalize_reward_source(src, humanoid15_info());
  EXPECT_LT(since(t0), 1.0);
  EXPECT_FALSE(n.ok);
  EXPECT_NE(n.error.find("does not close"), std::string::npos) << n.error;
  EXPECT_EQ(n.error_line, 1);
}

TEST(SourceLimits, LongestAllowedLinesDoNotCrashTheNormaliser) {
  // Lines at the limit, shaped like the regexes' worst cases (name index, strings, self.).
  const std::string pad(1900, 'a');
  std::string src = "def compute_reward(self):\n"
                    "    i = SMPL_BONE_ORDER_NAMES.index(\"" + pad + "\")\n"
                    "    s = \"" + pad + "\n"
                    "    t = self." + pad + "\n"
                    "    return i\n";
  NormalizeResult n = normalize_reward_source(src, humanoid15_info());
  EXPECT_FALSE(n.ok);  // an unknown body name, reported, no crash
  EXPECT_FALSE(n.error.empty());
}

// ---- the op allow-list: refused at check time, with the op and the line ----

TEST(OpAllowList, NamesAreCheckedByNamespaceAndInPlaceForm) {
  EXPECT_TRUE(op_allowed("aten::exp"));
  EXPECT_TRUE(op_allowed("aten::mul_"));
  EXPECT_TRUE(op_allowed("prim::If"));
  EXPECT_FALSE(op_allowed("aten::save"));
  EXPECT_FALSE(op_allowed("prim::Print"));
  EXPECT_FALSE(op_allowed("aten::warn"));
  EXPECT_FALSE(op_allowed("prim::fork"));
  EXPECT_FALSE(op_allowed("aten::wait"));
  EXPECT_FALSE(op_allowed("foo::exp"));
  EXPECT_FALSE(op_allowed("aten::__save_"));
  EXPECT_FALSE(op_allowed("exp"));
}

TEST(OpAllowList, HostileOpsAreRefusedWithOpAndLine) {
  Canary canary("ops");
  auto info = humanoid15_info();
  // stage "ops": compiled, then refused by the graph walk, with the op and the line.
  // stage "compile": TorchScript without Python cannot even reach it (torch.ops.*,
  // torch.jit.fork); refused all the same, the message names it.
  struct Case { std::string src; const char* stage; const char* text; int line; };
  const Case cases[] = {
      {save_program(canary.file), "ops", "aten::save", 3},
      {"def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n    print('hi', h)\n"
       "    return h, {'h': h}\n", "ops", "prim::Print", 3},
      {"def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n\n    g = h.to('cuda:0')\n"
       "    return g, {'h': g}\n", "ops", "aten::to", 4},
      {"def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
       "    if bool(h.sum() > 1e9):\n        torch.warn('big')\n    return h, {'h': h}\n", "ops", "aten::warn", 4},
      {"def compute_reward(body_pos: torch.Tensor):\n    h = body_pos[:, 2, 2]\n"
       "    torch.ops.aten.save(h, '" + canary.file.string() + "')\n    return h, {'h': h}\n", "compile", "torch.ops", 3},
      {"def compute_reward(body_pos: torch.Tensor):\n    h = torch.ops.grove_evil.run(body_pos)\n    return h, {}\n",
       "compile", "torch.ops.grove_evil", 2},
      {"def helper(x: torch.Tensor) -> torch.Tensor:\n    return x * 2.0\n\n"
       "def compute_reward(body_pos: torch.Tensor):\n    fut = torch.jit.fork(helper, body_pos[:, 2, 2])\n"
       "    h = torch.jit.wait(fut)\n    return h, {'h': h}\n", "compile", "torch.jit.fork", 5},
  };
  RewardSandbox box(fast());
  for (const auto& c : cases) {
    ValidationResult v = box.validate(c.src, info);
    EXPECT_FALSE(v.ok) << c.src;
    EXPECT_EQ(v.stage, c.stage) << c.src << "\n" << v.report();
    EXPECT_NE(v.error.find(c.text), std::string::npos) << v.error;
    EXPECT_EQ(v.line, c.line) << v.error;
    // Loading it for calls is refused the same way.
    try {
      RewardProgram::create_sandboxed(c.src, info);
      ADD_FAILURE() << "loaded: " << c.src;
    } catch (const ProgramError& e) {
      EXPECT_EQ(e.stage, c.stage) << e.what();
    }
  }
  canary.expect_unchanged();
}

TEST(OpAllowList, RealRewardCodePasses) {
  auto info = humanoid15_info();
  RewardSandbox box(fast());
  const char* progs[] = {
      kGood,
      "def compute_reward(body_pos: torch.Tensor, body_rot: torch.Tensor, dof_pos: torch.Tensor, "
      "contacts: torch.Tensor, progress: torch.Tensor):\n"
      "    up = torch.tensor([0.0, 0.0, 1.0], device=body_pos.device)\n"
      "    z = torch.zeros_like(progress)\n"
      "    for i in range(3):\n"
      "        z = z + torch.clamp(dof_pos[:, i], -1.0, 1.0) ** 2\n"
      "    q = body_rot[:, 0, :] / torch.norm(body_rot[:, 0, :], dim=-1, keepdim=True)\n"
      "    tilt = torch.where(q[:, 3] > 0.5, torch.ones_like(z), torch.zeros_like(z))\n"
      "    feet = contacts[:, 10:12].sum(dim=1).clamp(max=1.0)\n"
      "    r = torch.exp(-z) * tilt + feet * progress + (body_pos[:, 2, :] * up).sum(-1).mean() * 0.0\n"
      "    d: Dict[str, torch.Tensor] = {}\n"
      "    d['pose'] = torch.exp(-z)\n"
      "    d['feet'] = feet\n"
      "    return r, d\n",
  };
  for (const char* p : progs) {
    ValidationResult v = box.validate(p, info);
    EXPECT_TRUE(v.ok) << p << "\n" << v.report();
  }
}

// ---- isolation of the child, on its own ----

namespace {
// Runs `grove-reward-sandbox --probe` with some layers left out; its JSON report.
nlohmann::json probe(const Canary& canary, int port, const std::string& skip) {
  std::string cmd = "'" + sandbox_path() + "' --probe '" + canary.file.string() + "' --probe-port " +
                    std::to_string(port) + " " + skip + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return nlohmann::json::parse(out);
}
bool refused(const nlohmann::json& j, const char* what) {
  return j["attempts"][what].get<std::string>().rfind("refused", 0) == 0;
}
// A TCP listener on 127.0.0.1 outside the sandbox.
struct Listener {
  int fd = -1, port = 0;
  Listener() {
    fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    listen(fd, 4);
    socklen_t len = sizeof a;
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~Listener() { close(fd); }
};
const char* kFileAttempts[] = {"open_write", "open_truncate", "open_append", "create_sibling",
                               "truncate",   "rename",        "unlink",      "mkdir"};
}  // namespace

TEST(Isolation, ProbeRefusesWritesNetworkProcessesAndSignals) {
  Canary canary("probe");
  Listener l;
  auto j = probe(canary, l.port, "");
  for (auto& [name, result] : j["attempts"].items())
    EXPECT_EQ(result.get<std::string>().rfind("refused", 0), 0u) << name << ": " << result;
  // On this kernel (Debian 12: 6.1 or later) seccomp is required; the rest is reported.
  EXPECT_TRUE(j["isolation"]["seccomp"].get<bool>()) << j.dump();
  canary.expect_unchanged();
}

TEST(Isolation, EachLayerHoldsWithoutSeccomp) {
  Canary canary("layers");
  Listener l;
  // Landlock and the namespaces together, then each alone (where the kernel has it).
  auto both = probe(canary, l.port, "--skip seccomp");
  ASSERT_FALSE(both["isolation"]["seccomp"].get<bool>());
  EXPECT_EQ(both["attempts"]["socket_inet"], "ALLOWED");  // the probe reaches the layers behind seccomp
  for (const char* a : kFileAttempts) EXPECT_TRUE(refused(both, a)) << a << ": " << both.dump();
  if (both["isolation"]["network_namespace"].get<bool>())
    EXPECT_TRUE(refused(both, "connect_loopback")) << both.dump();
  else
    GTEST_LOG_(INFO) << "no network namespace here: " << both["isolation"].dump();
  auto landlock = probe(canary, l.port, "--skip seccomp --skip namespaces");
  if (landlock["isolation"]["landlock_abi"].get<int>() > 0)
    for (const char* a : kFileAttempts) EXPECT_TRUE(refused(landlock, a)) << a << ": " << landlock.dump();
  else
    GTEST_LOG_(INFO) << "no Landlock here: " << landlock["isolation"].dump();
  auto mounts = probe(canary, l.port, "--skip seccomp --skip landlock");
  if (mounts["isolation"]["readonly_mounts"].get<bool>())
    for (const char* a : kFileAttempts) EXPECT_TRUE(refused(mounts, a)) << a << ": " << mounts.dump();
  else
    GTEST_LOG_(INFO) << "no read-only mount namespace here: " << mounts["isolation"].dump();
  canary.expect_unchanged();
}

TEST(Isolation, FileWriteWithTheAllowListOffStillChangesNothing) {
  Canary canary("nocheck");
  auto info = humanoid15_info();
  auto batch = dry_batch(info, 8, 3);
  // Control: the same program in this process really writes (so the test can fail).
  const fs::path control = canary.dir.parent_path() / ("grove-control-" + std::to_string(getpid()) + ".pt");
  fs::remove(control);
  RewardProgram::create(save_program(control), info)->evaluate(batch);
  EXPECT_TRUE(fs::exists(control)) << "torch.save did not write in process: the test below proves nothing";
  fs::remove(control);
  // Only the process isolation stands between the program and the file now.
  ValidationLimits lim = fast();
  lim.check_ops = false;
  validate_program(save_program(canary.file), info, nullptr, lim);
  SandboxLimits sl;
  sl.check_ops = false;
  auto prog = RewardProgram::create_sandboxed(save_program(canary.file), info, sl);
  try {
    prog->evaluate(batch);  // LibTorch's writer fails quietly or throws: either way nothing is written
  } catch (const ProgramError&) {
  }
  canary.expect_unchanged();
}

// ---- every call contained ----

TEST(SandboxedProgram, MatchesInProcessAndGrowsWithTheBatch) {
  auto info = humanoid15_info();
  auto local = RewardProgram::create(kGood, info);
  auto boxed = RewardProgram::create_sandboxed(kGood, info);
  EXPECT_TRUE(boxed->sandboxed());
  EXPECT_FALSE(local->sandboxed());
  EXPECT_NE(boxed->isolation_summary().find("seccomp"), std::string::npos) << boxed->isolation_summary();
  EXPECT_FALSE(boxed->normalization().source.empty());
  for (int n : {1, 64, 3000, 7}) {
    auto b = dry_batch(info, n, static_cast<uint64_t>(n));
    auto a = local->evaluate(b);
    auto s = boxed->evaluate(b);
    ASSERT_EQ(s.total.size(), static_cast<size_t>(n));
    ASSERT_EQ(s.names, a.names);
    for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(s.total[i], a.total[i]) << "n " << n << " env " << i;
    for (size_t c = 0; c < a.names.size(); ++c) EXPECT_EQ(s.values[c], a.values[c]);
  }
  EXPECT_EQ(boxed->component_names(), (std::vector<std::string>{"head", "still"}));
}

TEST(SandboxedProgram, BatchSizeBranchThatLoopsIsStoppedAtTheCallLimit) {
  auto info = humanoid15_info();
  // It passes validation: it only loops on sizes the dry run does not use.
  ValidationResult v = validate_program(kBranchLoop, info, nullptr, fast());
  EXPECT_TRUE(v.ok) << v.report();
  SandboxLimits sl;
  sl.call_timeout_s = 1.5;
  auto prog = RewardProgram::create_sandboxed(kBranchLoop, info, sl);
  auto ok = dry_batch(info, 64, 1);
  EXPECT_EQ(prog->evaluate(ok).total.size(), 64u);
  auto real = dry_batch(info, 256, 1);
  auto t0 = Clock::now();
  try {
    prog->evaluate(real);
    FAIL() << "the loop returned";
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.stage, "timeout") << e.what();
    EXPECT_NE(std::string(e.what()).find("256 environments"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time limit of 1.5 s"), std::string::npos) << e.what();
  }
  EXPECT_LT(since(t0), sl.call_timeout_s + 1.0);
  // The session is over: later calls fail at once with the cause, the program never runs here.
  t0 = Clock::now();
  try {
    prog->evaluate(ok);
    FAIL() << "a stopped sandbox answered";
  } catch (const ProgramError& e) {
    EXPECT_NE(std::string(e.what()).find("stopped earlier"), std::string::npos) << e.what();
  }
  EXPECT_LT(since(t0), 0.5);
}

TEST(SandboxedProgram, BatchSizeBranchThatAllocatesHitsTheMemoryLimit) {
  auto info = humanoid15_info();
  SandboxLimits sl;
  sl.memory_mb = 1024;
  auto prog = RewardProgram::create_sandboxed(kBranchAlloc, info, sl);
  EXPECT_EQ(prog->evaluate(dry_batch(info, 64, 1)).total.size(), 64u);
  try {
    prog->evaluate(dry_batch(info, 100, 1));
    FAIL() << "allocated 40 GB";
  } catch (const ProgramError& e) {
    EXPECT_EQ(e.stage, "memory") << e.what();
  }
}

TEST(SandboxedProgram, OriginDecidesWhereItRuns) {
  auto info = humanoid15_info();
  EXPECT_FALSE(RewardProgram::create_for("offline", kGood, info)->sandboxed());
  EXPECT_TRUE(RewardProgram::create_for("llm", kGood, info)->sandboxed());
  EXPECT_TRUE(RewardProgram::create_for("file", kGood, info)->sandboxed());
}
