#include "engine/robot/torch_policy.h"

#include <fstream>
#include <sstream>

#include <ATen/Parallel.h>
#include <torch/script.h>

namespace grove::robot {

struct TorchPolicy::Impl {
  std::string path;
  torch::jit::Module module;
  int obs_dim = 0, act_dim = 0;
  bool has_reset = false;
  std::vector<std::string> state_buffers;
  std::string first_layer;  // name and shape of the first 2-D parameter
  int64_t first_layer_inputs = -1;
  bool input_known = false;  // first_layer is the recurrent input layer
};

TorchPolicy::TorchPolicy() : impl_(std::make_unique<Impl>()) {}
TorchPolicy::~TorchPolicy() = default;

std::unique_ptr<TorchPolicy> TorchPolicy::load(const std::string& path, int obs_dim, int act_dim) {
  if (!std::ifstream(path).good()) throw PolicyError("policy file '" + path + "' not found");
  std::unique_ptr<TorchPolicy> p(new TorchPolicy());
  Impl& m = *p->impl_;
  m.path = path;
  m.obs_dim = obs_dim;
  m.act_dim = act_dim;
  at::set_num_threads(1);
  try {
    m.module = torch::jit::load(path);
  } catch (const std::exception& e) {
    std::string w = e.what();
    throw PolicyError("policy file '" + path + "' is not a TorchScript module: " + w.substr(0, w.find('\n')));
  }
  m.module.eval();
  m.has_reset = m.module.find_method("reset_memory").has_value();
  for (const auto& b : m.module.named_buffers(/*recurse=*/false)) m.state_buffers.push_back(b.name);
  // The input width: an LSTM's weight_ih_l0 is [4 h x inputs]; otherwise the first 2-D
  // parameter (parameter order need not be call order: a hint for messages only).
  for (const auto& prm : m.module.named_parameters(/*recurse=*/true)) {
    if (prm.value.dim() != 2) continue;
    const bool lstm_in = prm.name.size() >= 12 && prm.name.compare(prm.name.size() - 12, 12, "weight_ih_l0") == 0;
    if (m.first_layer.empty() || lstm_in) {
      std::ostringstream s;
      s << "'" << prm.name << "' [" << prm.value.size(0) << " x " << prm.value.size(1) << "]";
      m.first_layer = s.str();
      m.first_layer_inputs = prm.value.size(1);
      m.input_known = lstm_in;
    }
    if (lstm_in) break;
  }
  auto mismatch = [&](const std::string& why) {
    std::string s = "policy file '" + path + "' does not fit: " + why;
    if (m.first_layer_inputs >= 0)
      s += std::string(" (its ") + (m.input_known ? "input layer " : "first 2-D parameter ") + m.first_layer + " takes " +
           std::to_string(m.first_layer_inputs) + " inputs)";
    return PolicyError(s);
  };
  if (m.input_known && m.first_layer_inputs != obs_dim)
    throw mismatch("the adapter makes " + std::to_string(obs_dim) + " observations");
  // Dry run on zeros, then back to a fresh state.
  try {
    p->reset();
    std::vector<float> out = p->act(std::vector<float>(obs_dim, 0.0f));
    if ((int)out.size() != act_dim)
      throw mismatch("it returns " + std::to_string(out.size()) + " actions, the adapter drives " +
                     std::to_string(act_dim) + " joints");
    p->reset();
  } catch (const PolicyError&) {
    throw;
  } catch (const std::exception& e) {
    std::string w = e.what();
    throw mismatch("a [1, " + std::to_string(obs_dim) + "] input fails: " + w.substr(0, w.find('\n')));
  }
  return p;
}

void TorchPolicy::reset() {
  Impl& m = *impl_;
  torch::NoGradGuard ng;
  if (m.has_reset) {
    m.module.get_method("reset_memory")(std::vector<c10::IValue>{});
  } else {
    for (const auto& b : m.module.named_buffers(false)) b.value.zero_();
  }
}

std::vector<float> TorchPolicy::act(const std::vector<float>& obs) {
  Impl& m = *impl_;
  if ((int)obs.size() != m.obs_dim)
    throw PolicyError("policy '" + m.path + "': " + std::to_string(obs.size()) + " observations, expected " +
                      std::to_string(m.obs_dim));
  torch::NoGradGuard ng;
  torch::Tensor x = torch::from_blob(const_cast<float*>(obs.data()), {1, (int64_t)obs.size()}, torch::kFloat32).clone();
  torch::Tensor y = m.module.forward({x}).toTensor().to(torch::kFloat32).contiguous().view({-1});
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
}

bool TorchPolicy::recurrent() const { return !impl_->state_buffers.empty(); }

std::string TorchPolicy::describe() const {
  const Impl& m = *impl_;
  std::string s = "TorchScript " + m.module.type()->name()->name();
  if (!m.first_layer.empty()) s += ", first layer " + m.first_layer;
  if (!m.state_buffers.empty()) {
    s += ", recurrent state in buffers";
    for (const auto& b : m.module.named_buffers(false)) {
      s += " " + b.name + "[";
      for (int64_t d = 0; d < b.value.dim(); ++d) s += (d ? "x" : "") + std::to_string(b.value.size(d));
      s += "]";
    }
    s += m.has_reset ? ", reset by its reset_memory()" : ", zeroed on reset";
  }
  return s;
}

const std::string& TorchPolicy::path() const { return impl_->path; }

}  // namespace grove::robot
