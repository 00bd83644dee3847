// The only LibTorch translation unit of grove_reward (each costs ~20 s to compile).
#include "engine/reward/program/reward_program.h"

#include <torch/jit.h>
#include <torch/script.h>

#include <sstream>

#include "engine/model/body_state.h"
#include "engine/reward/program/op_allowlist.h"

namespace grove::reward {

struct RewardProgram::Impl {
  std::string original;
  NormalizeResult norm;
  std::shared_ptr<torch::jit::CompilationUnit> cu;
  torch::jit::Function* fn = nullptr;
  std::vector<std::string> names;
  std::unique_ptr<SandboxSession> remote;  // set for sandboxed programs: nothing is compiled here
};

RewardProgram::RewardProgram() : impl_(std::make_unique<Impl>()) {}
RewardProgram::~RewardProgram() = default;

namespace {
// TorchScript errors carry a C++ backtrace in debug builds; keep the message proper.
std::string clean_error(const std::string& what) {
  std::string s = what;
  size_t bt = s.find("\nException raised from");
  if (bt != std::string::npos) s = s.substr(0, bt);
  while (!s.empty() && (s.front() == '\n' || s.front() == ' ')) s.erase(s.begin());
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}
std::string shape_str(const at::Tensor& t) {
  std::ostringstream o;
  o << "[";
  for (int64_t i = 0; i < t.dim(); ++i) o << (i ? ", " : "") << t.size(i);
  o << "]";
  return o.str();
}
}  // namespace

std::unique_ptr<RewardProgram> RewardProgram::create(const std::string& source, const RewardModelInfo& info) {
  NormalizeResult n = normalize_reward_source(source, info);
  if (!n.ok) throw ProgramError("normalize", n.error, n.error_line);
  return from_normalized(source, std::move(n));
}

std::unique_ptr<RewardProgram> RewardProgram::create_sandboxed(const std::string& source, const RewardModelInfo& info,
                                                               const SandboxLimits& limits) {
  std::unique_ptr<RewardProgram> p(new RewardProgram());
  p->impl_->original = source;
  p->impl_->remote = std::make_unique<SandboxSession>(limits);
  p->impl_->norm = p->impl_->remote->load(source, info);
  return p;
}

std::unique_ptr<RewardProgram> RewardProgram::create_for(const std::string& author, const std::string& source,
                                                         const RewardModelInfo& info) {
  if (author == "offline") return create(source, info);
  return create_sandboxed(source, info);
}

BatchView BatchView::of(const env::StepBatch& b) {
  BatchView v;
  v.n = b.n;
  v.bodies = b.bodies;
  v.dofs = b.dofs;
  v.body_states = b.body_states.data();
  const size_t N = static_cast<size_t>(std::max(0, b.n));
  if (b.dof_pos.size() == N * b.dofs) v.dof_pos = b.dof_pos.data();
  if (b.dof_vel.size() == N * b.dofs) v.dof_vel = b.dof_vel.data();
  if (b.contacts.size() == N * b.bodies) v.contacts = b.contacts.data();
  if (b.progress.size() == N) v.progress = b.progress.data();
  return v;
}

std::unique_ptr<RewardProgram> RewardProgram::from_normalized(const std::string& original, NormalizeResult n,
                                                              bool check_ops) {
  std::unique_ptr<RewardProgram> p(new RewardProgram());
  p->impl_->original = original;
  p->impl_->norm = std::move(n);
  auto& im = *p->impl_;
  try {
    im.cu = torch::jit::compile(im.norm.source);
    im.fn = &im.cu->get_function(im.norm.entry);
  } catch (const std::exception& e) {
    std::string msg = clean_error(e.what());
    // What `torch.ops.X`, `torch.jit.fork` and similar reach for without Python: say why.
    if (msg.find("attribute lookup is not defined on builtin") != std::string::npos)
      msg += "\n(torch.ops.*, torch.jit.*, torch._C and other Python-side modules are not available in a reward: "
             "use torch tensor functions)";
    throw ProgramError("compile", im.norm.map_error(msg), im.norm.first_error_line(msg));
  }
  if (check_ops) {
    OpViolation v = find_disallowed_op(*im.cu);
    if (v.found) {
      const int orig = v.line >= 1 && v.line <= static_cast<int>(im.norm.line_map.size()) ? im.norm.line_map[v.line - 1]
                                                                                            : 0;
      throw ProgramError("ops",
                         (orig > 0 ? "line " + std::to_string(orig) + ": " : std::string()) + "`" + v.op +
                             "` is not allowed: " + v.why,
                         orig);
    }
  }
  return p;
}

bool RewardProgram::sandboxed() const { return impl_->remote != nullptr; }
std::string RewardProgram::isolation_summary() const {
  return impl_->remote ? impl_->remote->isolation().summary() : std::string();
}

env::RewardTerms RewardProgram::evaluate(const env::StepBatch& b) {
  if (impl_->remote) {
    env::RewardTerms t = impl_->remote->evaluate(b);
    impl_->names = t.names;
    return t;
  }
  const int64_t N = b.n, B = b.bodies;
  if (static_cast<int64_t>(b.body_states.size()) != N * B * model::kBodyStateWidth)
    throw ProgramError("check", "StepBatch body_states has " + std::to_string(b.body_states.size()) +
                                    " floats, expected n*bodies*" + std::to_string(model::kBodyStateWidth) + " = " + std::to_string(N * B * model::kBodyStateWidth));
  return evaluate(BatchView::of(b));
}

env::RewardTerms RewardProgram::evaluate(const BatchView& b) {
  auto& im = *impl_;
  if (im.remote) throw ProgramError("check", "a sandboxed program is evaluated through its StepBatch");
  const int64_t N = b.n, B = b.bodies, D = b.dofs;
  torch::NoGradGuard no_grad;
  auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  // from_blob does not copy; the batch outlives the call. const_cast: inputs are read-only by contract.
  auto blob = [&](const float* p, at::IntArrayRef shape) {
    return p ? torch::from_blob(const_cast<float*>(p), shape, f32) : torch::zeros(shape, f32);
  };
  auto bs = blob(b.body_states, {N, B, model::kBodyStateWidth});
  auto dof_pos = blob(b.dof_pos, {N, D});
  auto dof_vel = blob(b.dof_vel, {N, D});
  auto contacts = blob(b.contacts, {N, B});
  auto progress = blob(b.progress, {N});
  std::vector<c10::IValue> args{bs.narrow(2, 0, 3), bs.narrow(2, 3, 4), bs.narrow(2, 7, 3), bs.narrow(2, 10, 3),
                                dof_pos, dof_vel, contacts, progress};
  c10::IValue out;
  try {
    out = (*im.fn)(std::move(args));
  } catch (const std::exception& e) {
    std::string msg = clean_error(e.what());
    throw ProgramError("run", im.norm.map_error(msg), im.norm.first_error_line(msg));
  }
  auto check_tensor = [&](const c10::IValue& v, const std::string& what) -> at::Tensor {
    if (!v.isTensor()) throw ProgramError("check", what + " is a " + v.tagKind() + ", expected a Tensor of shape [N]");
    at::Tensor t = v.toTensor();
    if (!at::isFloatingType(t.scalar_type()))
      throw ProgramError("check", what + " has dtype " + std::string(c10::toString(t.scalar_type())) +
                                      "; rewards must be floating point");
    if (!(t.dim() == 1 && t.size(0) == N) && !(t.dim() == 2 && t.size(0) == N && t.size(1) == 1))
      throw ProgramError("check", what + " has shape " + shape_str(t) + ", expected [" + std::to_string(N) +
                                      "] (one value per environment)");
    return t.reshape({N}).to(torch::kFloat32).contiguous();
  };
  if (!out.isTuple()) throw ProgramError("check", "the reward returned a " + out.tagKind() + ", expected (total, dict)");
  auto elems = out.toTupleRef().elements();
  if (elems.size() != 2)
    throw ProgramError("check", "the reward returned a tuple of " + std::to_string(elems.size()) +
                                    " items, expected (total, dict of components)");
  env::RewardTerms terms;
  at::Tensor total = check_tensor(elems[0], "the total reward");
  terms.total.assign(total.data_ptr<float>(), total.data_ptr<float>() + N);
  if (!elems[1].isGenericDict()) throw ProgramError("check", "the second item is not a dict of components");
  for (const auto& kv : elems[1].toGenericDict()) {
    if (!kv.key().isString()) throw ProgramError("check", "component names must be strings");
    std::string name = kv.key().toStringRef();
    at::Tensor t = check_tensor(kv.value(), "component \"" + name + "\"");
    terms.names.push_back(name);
    terms.values.emplace_back(t.data_ptr<float>(), t.data_ptr<float>() + N);
  }
  im.names = terms.names;
  return terms;
}

std::vector<std::string> RewardProgram::component_names() const { return impl_->names; }
const std::string& RewardProgram::original_source() const { return impl_->original; }
const NormalizeResult& RewardProgram::normalization() const { return impl_->norm; }
const std::string& RewardProgram::entry() const { return impl_->norm.entry; }

}  // namespace grove::reward
