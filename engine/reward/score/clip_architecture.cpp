// CLIP-architecture TorchScript with random weights (see clip_architecture.h).
// The graph is generated as TorchScript source: one shared `block` method for
// every residual attention layer of both towers, the per-layer parameters
// passed in, so the saved archive reads like clip/model.py.
#include "engine/reward/score/clip_architecture.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace grove::reward::score {
namespace {

int64_t layer_params(int64_t w) { return 12 * w * w + 13 * w; }  // lint: not a body state

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("CLIP architecture: " + what);
}

const char* kBlock = R"(
def block(self, x, ln1w, ln1b, inw, inb, outw, outb, ln2w, ln2b, fcw, fcb, pw, pb, heads: int, scale: float, mask):
    b = x.size(0)
    t = x.size(1)
    w = x.size(2)
    h = torch.layer_norm(x, [w], ln1w, ln1b, 1e-5)
    qkv = torch.linear(h, inw, inb).reshape([b, t, 3, heads, w // heads]).permute([2, 0, 3, 1, 4])
    a = torch.matmul(qkv[0] * scale, qkv[1].transpose(-2, -1)) + mask
    o = torch.matmul(torch.softmax(a, -1), qkv[2]).permute([0, 2, 1, 3]).reshape([b, t, w])
    x = x + torch.linear(o, outw, outb)
    h = torch.linear(torch.layer_norm(x, [w], ln2w, ln2b, 1e-5), fcw, fcb)
    h = h * torch.sigmoid(1.702 * h)
    return x + torch.linear(h, pw, pb)
)";

// Registers one layer's parameters under prefix and returns the call of `block`.
std::string add_layer(torch::jit::Module& m, const std::string& p, int64_t w, int heads, const std::string& mask) {
  auto param = [&](const std::string& name, torch::Tensor t) { m.register_parameter(p + name, t, false); };
  const double s = 0.02;
  param("ln1w", torch::ones({w}));
  param("ln1b", torch::zeros({w}));
  param("inw", torch::randn({3 * w, w}) * s);
  param("inb", torch::zeros({3 * w}));
  param("outw", torch::randn({w, w}) * s);
  param("outb", torch::zeros({w}));
  param("ln2w", torch::ones({w}));
  param("ln2b", torch::zeros({w}));
  param("fcw", torch::randn({4 * w, w}) * s);
  param("fcb", torch::zeros({4 * w}));
  param("pw", torch::randn({w, 4 * w}) * s);
  param("pb", torch::zeros({w}));
  std::ostringstream c;
  c << "    x = self.block(x";
  for (const char* n : {"ln1w", "ln1b", "inw", "inb", "outw", "outb", "ln2w", "ln2b", "fcw", "fcb", "pw", "pb"})
    c << ", self." << p << n;
  c << ", " << heads << ", " << 1.0 / std::sqrt(static_cast<double>(w / heads)) << ", " << mask << ")\n";
  return c.str();
}

}  // namespace

int64_t ClipArchitecture::parameter_count() const {
  const int64_t wv = vision_width, wt = text_width, g = image_resolution / patch_size;
  const int64_t vision = 3LL * patch_size * patch_size * wv + wv + (g * g + 1) * wv + 2 * wv +
                         vision_layers * layer_params(wv) + 2 * wv + wv * embed_dim;
  const int64_t text = static_cast<int64_t>(vocab_size) * wt + context_length * wt + text_layers * layer_params(wt) +
                       2 * wt + wt * embed_dim;
  return vision + text;
}

std::string ClipArchitecture::describe() const {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << "ViT " << vision_width << "x" << vision_layers << " patch " << patch_size << " @" << image_resolution
    << " / text " << text_width << "x" << text_layers << ", embed " << embed_dim << ", "
    << parameter_count() / 1e6 << "M parameters";
  return s.str();
}

void validate(const ClipArchitecture& a) {
  auto positive = [](int v, const char* name) { require(v > 0, std::string(name) + " must be > 0"); };
  positive(a.image_resolution, "image_resolution");
  positive(a.patch_size, "patch_size");
  positive(a.vision_width, "vision_width");
  positive(a.vision_layers, "vision_layers");
  positive(a.vision_heads, "vision_heads");
  positive(a.embed_dim, "embed_dim");
  positive(a.text_width, "text_width");
  positive(a.text_layers, "text_layers");
  positive(a.text_heads, "text_heads");
  require(a.context_length == 77, "context_length must be 77 (the tokenizer's)");
  require(a.vocab_size >= 49408, "vocab_size must hold the start/end tokens 49406/49407");
  require(a.image_resolution % a.patch_size == 0, "image_resolution must be a multiple of patch_size");
  require(a.vision_width % a.vision_heads == 0, "vision_width must be a multiple of vision_heads");
  require(a.text_width % a.text_heads == 0, "text_width must be a multiple of text_heads");
}

void write_random_clip_model(const std::string& path, const ClipArchitecture& a) {
  validate(a);
  torch::NoGradGuard no_grad;
  torch::manual_seed(a.seed);
  const int64_t wv = a.vision_width, wt = a.text_width, g = a.image_resolution / a.patch_size;
  torch::jit::Module m("ClipArchitecture");
  auto param = [&](const std::string& name, torch::Tensor t) { m.register_parameter(name, t, false); };
  m.register_attribute("input_resolution", c10::IntType::get(), c10::IValue(int64_t{a.image_resolution}));

  // Image tower: patch conv, class token, positions, ln_pre, blocks, ln_post on the class token, projection.
  param("v_conv", torch::randn({wv, 3, a.patch_size, a.patch_size}) * 0.02);
  param("v_cls", torch::randn({wv}) * 0.02);
  param("v_pos", torch::randn({g * g + 1, wv}) * 0.01);
  param("v_ln_pre_w", torch::ones({wv}));
  param("v_ln_pre_b", torch::zeros({wv}));
  param("v_ln_post_w", torch::ones({wv}));
  param("v_ln_post_b", torch::zeros({wv}));
  param("v_proj", torch::randn({wv, a.embed_dim}) * 0.02);
  m.register_buffer("v_mask", torch::zeros({g * g + 1, g * g + 1}));
  std::ostringstream img;
  img << "def encode_image(self, x):\n"
      << "    x = torch.conv2d(x, self.v_conv, None, [" << a.patch_size << ", " << a.patch_size << "])\n"
      << "    b = x.size(0)\n"
      << "    x = x.reshape([b, " << wv << ", -1]).permute([0, 2, 1])\n"
      << "    x = torch.cat([self.v_cls.reshape([1, 1, " << wv << "]).expand([b, 1, " << wv << "]), x], 1) + self.v_pos\n"
      << "    x = torch.layer_norm(x, [" << wv << "], self.v_ln_pre_w, self.v_ln_pre_b, 1e-5)\n";
  for (int l = 0; l < a.vision_layers; ++l) img << add_layer(m, "v" + std::to_string(l) + "_", wv, a.vision_heads, "self.v_mask");
  img << "    x = torch.layer_norm(x[:, 0, :], [" << wv << "], self.v_ln_post_w, self.v_ln_post_b, 1e-5)\n"
      << "    return torch.matmul(x, self.v_proj)\n";

  // Text tower: token + position embeddings, causal blocks, ln_final at the end token, projection.
  param("t_tok", torch::randn({a.vocab_size, wt}) * 0.02);
  param("t_pos", torch::randn({a.context_length, wt}) * 0.01);
  param("t_ln_w", torch::ones({wt}));
  param("t_ln_b", torch::zeros({wt}));
  param("t_proj", torch::randn({wt, a.embed_dim}) * 0.02);
  m.register_buffer("t_mask", torch::full({a.context_length, a.context_length}, -INFINITY).triu(1));
  std::ostringstream txt;
  txt << "def encode_text(self, text):\n"
      << "    x = self.t_tok[text] + self.t_pos\n";
  for (int l = 0; l < a.text_layers; ++l) txt << add_layer(m, "t" + std::to_string(l) + "_", wt, a.text_heads, "self.t_mask");
  txt << "    x = torch.layer_norm(x, [" << wt << "], self.t_ln_w, self.t_ln_b, 1e-5)\n"
      << "    x = x[torch.arange(x.size(0)), text.argmax(-1)]\n"
      << "    return torch.matmul(x, self.t_proj)\n";

  try {
    m.define(std::string(kBlock) + "\n" + img.str() + "\n" + txt.str());
    m.save(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot write CLIP architecture model '" + path + "': " + e.what_without_backtrace());
  }
}

}  // namespace grove::reward::score
