// The one LibTorch translation unit for CLIP (keep torch headers here).
#include "engine/reward/score/clip_model.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <cmath>
#include <stdexcept>

namespace grove::reward::score {
namespace {

// OpenAI's JIT archives were traced on CUDA with half precision; on CPU their
// device constants must say "cpu" and aten::to(..., dtype=half) must become float
// (clip.py patch_device / patch_float).
void patch_block(torch::jit::Block* block) {
  for (torch::jit::Node* node : block->nodes()) {
    for (torch::jit::Block* sub : node->blocks()) patch_block(sub);
    if (node->kind() == c10::prim::Constant && node->hasAttribute(c10::attr::value) &&
        node->kindOf(c10::attr::value) == torch::jit::AttributeKind::s) {
      const std::string& v = node->s(c10::attr::value);
      if (v.rfind("cuda", 0) == 0) node->s_(c10::attr::value, "cpu");
    }
    if (node->kind() == c10::aten::to) {
      auto inputs = node->inputs();
      for (size_t i = 1; i < inputs.size() && i <= 2; ++i) {
        torch::jit::Node* c = inputs[i]->node();
        if (c->kind() == c10::prim::Constant && c->hasAttribute(c10::attr::value) &&
            c->kindOf(c10::attr::value) == torch::jit::AttributeKind::i &&
            c->i(c10::attr::value) == 5 /* torch.half */)
          c->i_(c10::attr::value, 6 /* torch.float */);
      }
    }
  }
}

void patch_for_cpu(torch::jit::Module& m) {
  for (const torch::jit::Module& sub : m.modules()) {
    for (const torch::jit::Method& method : sub.get_methods()) patch_block(method.graph()->block());
  }
}

}  // namespace

struct ClipModel::Impl {
  torch::jit::Module module;
};

ClipModel::ClipModel() : impl_(std::make_unique<Impl>()) {}
ClipModel::~ClipModel() = default;

std::unique_ptr<ClipModel> ClipModel::load(const std::string& path) {
  std::unique_ptr<ClipModel> m(new ClipModel());
  m->path_ = path;
  try {
    m->impl_->module = torch::jit::load(path, torch::kCPU);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot load CLIP TorchScript model '" + path + "': " + e.what_without_backtrace());
  }
  auto& mod = m->impl_->module;
  if (!mod.find_method("encode_image") || !mod.find_method("encode_text"))
    throw std::runtime_error("'" + path + "' is a TorchScript module without encode_image/encode_text");
  mod.eval();
  try {
    patch_for_cpu(mod);
    mod.to(torch::kFloat);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot prepare CLIP model '" + path + "' for CPU: " + e.what_without_backtrace());
  }
  if (mod.hasattr("input_resolution")) {
    c10::IValue r = mod.attr("input_resolution");
    if (r.isInt()) m->input_resolution_ = static_cast<int>(r.toInt());
    else if (r.isTensor()) m->input_resolution_ = static_cast<int>(r.toTensor().item<int64_t>());
  }
  // Probe the feature size with one empty prompt (start + end tokens).
  std::vector<int64_t> probe(77, 0);
  probe[0] = 49406;
  probe[1] = 49407;
  m->feature_dim_ = static_cast<int>(m->encode_text(probe, 1).size());
  return m;
}

std::vector<float> ClipModel::encode_images(const std::vector<float>& images, int n) {
  const int s = input_resolution_;
  if (n <= 0) return {};
  if (images.size() != static_cast<size_t>(n) * 3 * s * s)
    throw std::runtime_error("encode_images: expected " + std::to_string(n) + " x 3 x " + std::to_string(s) +
                             " x " + std::to_string(s) + " floats");
  torch::NoGradGuard no_grad;
  torch::Tensor x = torch::from_blob(const_cast<float*>(images.data()), {n, 3, s, s}, torch::kFloat);
  torch::Tensor y;
  try {
    y = impl_->module.get_method("encode_image")({x}).toTensor();
  } catch (const c10::Error& e) {
    throw std::runtime_error("CLIP encode_image failed: " + std::string(e.what_without_backtrace()));
  }
  y = y.to(torch::kFloat).contiguous().reshape({n, -1});
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
}

std::vector<float> ClipModel::encode_text(const std::vector<int64_t>& tokens, int n) {
  if (n <= 0) return {};
  if (tokens.size() % n != 0) throw std::runtime_error("encode_text: token count not a multiple of n");
  const int64_t ctx = static_cast<int64_t>(tokens.size() / n);
  torch::NoGradGuard no_grad;
  torch::Tensor t = torch::from_blob(const_cast<int64_t*>(tokens.data()), {n, ctx}, torch::kLong);
  torch::Tensor y;
  try {
    y = impl_->module.get_method("encode_text")({t}).toTensor();
  } catch (const c10::Error& e) {
    throw std::runtime_error("CLIP encode_text failed: " + std::string(e.what_without_backtrace()));
  }
  y = y.to(torch::kFloat).contiguous().reshape({n, -1});
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
}

void write_tiny_clip_model(const std::string& path, const TinyClipOptions& o) {
  torch::manual_seed(o.seed);
  torch::jit::Module m("TinyClip");
  m.register_parameter("img_proj", torch::randn({48, o.feature_dim}) * 0.2, false);
  m.register_parameter("img_bias", torch::randn({o.feature_dim}) * 0.1, false);
  m.register_parameter("tok_emb", torch::randn({o.vocab_size, o.feature_dim}) * 0.2, false);
  m.register_attribute("input_resolution", c10::IntType::get(), c10::IValue(int64_t{o.input_resolution}));
  m.register_attribute("vocab_size", c10::IntType::get(), c10::IValue(int64_t{o.vocab_size}));
  m.define(R"(
def encode_image(self, x):
    p = torch.adaptive_avg_pool2d(x, [4, 4])
    f = p.reshape([p.size(0), 48])
    return torch.tanh(torch.matmul(f, self.img_proj) + self.img_bias)

def encode_text(self, text):
    ids = torch.remainder(text, self.vocab_size)
    e = self.tok_emb[ids]
    mask = (text > 0).float().unsqueeze(-1)
    return (e * mask).sum(1) / torch.clamp(mask.sum(1), min=1.0)
)");
  m.save(path);
}

void normalize_rows(std::vector<float>& m, int d) {
  if (d <= 0) return;
  for (size_t r = 0; r + d <= m.size(); r += d) {
    double s = 0;
    for (int k = 0; k < d; ++k) s += static_cast<double>(m[r + k]) * m[r + k];
    if (s <= 0) continue;
    float inv = static_cast<float>(1.0 / std::sqrt(s));
    for (int k = 0; k < d; ++k) m[r + k] *= inv;
  }
}

}  // namespace grove::reward::score
