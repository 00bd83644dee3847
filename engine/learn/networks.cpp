#include "engine/learn/networks.h"

#include <ATen/CPUGeneratorImpl.h>
#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "engine/learn/algorithm.h"

namespace grove::learn {

void set_torch_deterministic(uint64_t seed) {
  at::set_num_threads(1);
  torch::manual_seed(seed);
}

void set_torch_threads(int threads) { at::set_num_threads(std::max(1, threads)); }

CollectionThreads::CollectionThreads() : saved_(at::get_num_threads()) {
  if (saved_ != 1) at::set_num_threads(1);
}
CollectionThreads::~CollectionThreads() {
  if (saved_ != 1) at::set_num_threads(saved_);
}

namespace nets {

namespace {
std::mutex& init_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

InitGuard::InitGuard(uint64_t seed) : lock_(init_mutex()) { torch::manual_seed(seed); }
InitGuard::~InitGuard() = default;

MlpImpl::MlpImpl(int in, const std::vector<int>& hidden, int out, const std::string& activation, double out_scale) {
  seq = torch::nn::Sequential();
  int prev = in;
  for (int h : hidden) {
    seq->push_back(torch::nn::Linear(prev, h));
    if (activation == "elu") seq->push_back(torch::nn::ELU());
    else if (activation == "relu") seq->push_back(torch::nn::ReLU());
    else if (activation == "tanh") seq->push_back(torch::nn::Tanh());
    else throw std::invalid_argument("unknown activation '" + activation + "' (elu, relu, tanh)");
    prev = h;
  }
  torch::nn::Linear last(prev, out);
  if (out_scale != 1.0) {
    torch::NoGradGuard ng;
    last->weight.mul_(out_scale);
    last->bias.zero_();
  }
  seq->push_back(last);
  register_module("seq", seq);
}

torch::Tensor MlpImpl::forward(torch::Tensor x) { return seq->forward(x); }

RunningNormImpl::RunningNormImpl(int dim, double clip_) : clip(clip_) {
  mean = register_buffer("mean", torch::zeros({dim}, torch::kFloat64));
  var = register_buffer("var", torch::ones({dim}, torch::kFloat64));
  count = register_buffer("count", torch::zeros({1}, torch::kFloat64));
}

// update / update_moments / normalize are loops over the float64 buffers, not ATen ops: the
// collection calls them every step on a few hundred numbers, where ~20 ops' dispatch cost
// far more than the arithmetic.
void RunningNormImpl::update(const torch::Tensor& x) {
  torch::NoGradGuard ng;
  const int64_t nb = x.size(0), dim = mean.numel();
  if (nb == 0) return;
  auto xd = x.to(torch::kFloat64).contiguous();
  const double* p = xd.data_ptr<double>();
  std::vector<double> mb(dim, 0.0), vb(dim, 0.0);
  for (int64_t i = 0; i < nb; ++i)
    for (int64_t j = 0; j < dim; ++j) mb[j] += p[i * dim + j];
  for (int64_t j = 0; j < dim; ++j) mb[j] /= static_cast<double>(nb);
  for (int64_t i = 0; i < nb; ++i)
    for (int64_t j = 0; j < dim; ++j) {
      const double d = p[i * dim + j] - mb[j];
      vb[j] += d * d;
    }
  for (int64_t j = 0; j < dim; ++j) vb[j] /= static_cast<double>(nb);  // biased, as var(0, false)
  merge(mb.data(), vb.data(), static_cast<double>(nb));
}

void RunningNormImpl::update_moments(const torch::Tensor& mb, const torch::Tensor& vb, double nb) {
  torch::NoGradGuard ng;
  auto m = mb.to(torch::kFloat64).contiguous(), v = vb.to(torch::kFloat64).contiguous();
  merge(m.data_ptr<double>(), v.data_ptr<double>(), nb);
}

void RunningNormImpl::merge(const double* mb, const double* vb, double nb) {
  if (nb <= 0) return;
  double* mn = mean.data_ptr<double>();
  double* vr = var.data_ptr<double>();
  double* cnt = count.data_ptr<double>();
  const double n = cnt[0];
  const double tot = n + nb;
  for (int64_t j = 0; j < mean.numel(); ++j) {
    const double delta = mb[j] - mn[j];
    const double m2 = vr[j] * n + vb[j] * nb + delta * delta * (n * nb / tot);
    mn[j] += delta * (nb / tot);
    vr[j] = m2 / tot;
  }
  cnt[0] = tot;
}

torch::Tensor RunningNormImpl::normalize(const torch::Tensor& x) const {
  // ((x - mean) / sqrt(var + 1e-8)).clamp(-clip, clip) in float32, as the ATen expression
  // with mean and the std rounded to float32.
  auto xf = x.to(torch::kFloat32).contiguous();
  auto out = torch::empty_like(xf);
  const int64_t dim = mean.numel(), n = xf.numel();
  if (n == 0) return out;
  if (n % dim != 0) throw std::invalid_argument("RunningNorm::normalize: input does not have the normaliser's width");
  const double* mn = mean.data_ptr<double>();
  const double* vr = var.data_ptr<double>();
  std::vector<float> m(dim), sd(dim);
  for (int64_t j = 0; j < dim; ++j) {
    m[j] = static_cast<float>(mn[j]);
    sd[j] = static_cast<float>(std::sqrt(vr[j] + 1e-8));
  }
  const float lo = static_cast<float>(-clip), hi = static_cast<float>(clip);
  const float* src = xf.data_ptr<float>();
  float* dst = out.data_ptr<float>();
  for (int64_t k = 0; k < n; ++k) dst[k] = std::min(std::max((src[k] - m[k % dim]) / sd[k % dim], lo), hi);
  return out;
}

GaussianPolicyImpl::GaussianPolicyImpl(int obs_dim, int act_dim, const std::vector<int>& hidden,
                                       const std::string& activation, double init_log_std, int experts) {
  if (experts < 0) throw std::invalid_argument("net.experts must be >= 0");
  if (experts == 0) {
    mu = register_module("mu", Mlp(obs_dim, hidden, act_dim, activation, 0.01));
  } else {
    gate = register_module("gate", Mlp(obs_dim, hidden, experts, activation, 0.01));
    for (int k = 0; k < experts; ++k)
      expert.push_back(register_module("expert" + std::to_string(k), Mlp(obs_dim, hidden, act_dim, activation, 0.01)));
  }
  log_std = register_parameter("log_std", torch::full({act_dim}, init_log_std));
}

torch::Tensor GaussianPolicyImpl::forward(torch::Tensor obs) {
  if (expert.empty()) return mu->forward(obs);
  auto w = torch::softmax(gate->forward(obs), -1);  // [B, K]
  std::vector<torch::Tensor> outs;
  for (auto& e : expert) outs.push_back(e->forward(obs));
  return (torch::stack(outs, 1) * w.unsqueeze(-1)).sum(1);  // [B, A]
}

torch::Tensor GaussianPolicyImpl::log_prob(const torch::Tensor& a, const torch::Tensor& m) const {
  auto z = (a - m) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - 0.5 * std::log(2.0 * M_PI)).sum(-1);
}

void hard_update(torch::nn::Module& to, const torch::nn::Module& from) {
  torch::NoGradGuard ng;
  auto tp = to.parameters(), fp = from.parameters();
  for (size_t i = 0; i < tp.size(); ++i) tp[i].copy_(fp[i]);
  auto tb = to.buffers(), fb = from.buffers();
  for (size_t i = 0; i < tb.size(); ++i) tb[i].copy_(fb[i]);
}

void soft_update(torch::nn::Module& to, const torch::nn::Module& from, double tau) {
  torch::NoGradGuard ng;
  auto tp = to.parameters(), fp = from.parameters();
  for (size_t i = 0; i < tp.size(); ++i) tp[i].mul_(1.0 - tau).add_(fp[i], tau);
}

torch::Tensor to_tensor(const float* data, int64_t rows, int64_t cols) {
  return torch::from_blob(const_cast<float*>(data), {rows, cols}, torch::kFloat32).clone();
}
torch::Tensor to_tensor(const std::vector<float>& v, int64_t rows, int64_t cols) {
  if (static_cast<int64_t>(v.size()) != rows * cols) throw std::invalid_argument("to_tensor: size mismatch");
  return to_tensor(v.data(), rows, cols);
}
std::vector<float> to_vector(const torch::Tensor& t) {
  auto c = t.detach().to(torch::kFloat32).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

std::string archive_bytes(torch::serialize::OutputArchive& a) {
  std::ostringstream os;
  a.save_to(os);
  return os.str();
}

void load_archive(torch::serialize::InputArchive& a, const std::string& bytes, const char* what) {
  std::istringstream is(bytes);
  try {
    a.load_from(is);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(what) + " state is not a readable LibTorch archive: " + e.what());
  }
}

void write_tensor(torch::serialize::OutputArchive& a, const std::string& key, const torch::Tensor& t) {
  a.write(key, t.detach().clone(), /*is_buffer=*/true);
}

torch::Tensor read_tensor(torch::serialize::InputArchive& a, const std::string& key) {
  torch::Tensor t;
  if (!a.try_read(key, t, /*is_buffer=*/true)) throw std::runtime_error("state has no entry '" + key + "'");
  return t;
}

void write_bytes(torch::serialize::OutputArchive& a, const std::string& key, const std::string& bytes) {
  auto t = torch::empty({static_cast<int64_t>(bytes.size())}, torch::kUInt8);
  if (!bytes.empty()) std::memcpy(t.data_ptr<uint8_t>(), bytes.data(), bytes.size());
  a.write(key, t, true);
}

std::string read_bytes(torch::serialize::InputArchive& a, const std::string& key) {
  auto t = read_tensor(a, key).contiguous();
  return std::string(reinterpret_cast<const char*>(t.data_ptr<uint8_t>()), static_cast<size_t>(t.numel()));
}

void write_i64(torch::serialize::OutputArchive& a, const std::string& key, int64_t v) {
  a.write(key, torch::tensor({v}, torch::kInt64), true);
}
int64_t read_i64(torch::serialize::InputArchive& a, const std::string& key) {
  return read_tensor(a, key).item<int64_t>();
}
void write_f64(torch::serialize::OutputArchive& a, const std::string& key, double v) {
  a.write(key, torch::tensor({v}, torch::kFloat64), true);
}
double read_f64(torch::serialize::InputArchive& a, const std::string& key) {
  return read_tensor(a, key).item<double>();
}

void write_module(torch::serialize::OutputArchive& a, const std::string& key, const torch::nn::Module& m) {
  torch::serialize::OutputArchive sub;
  m.save(sub);
  a.write(key, sub);
}

void read_module(torch::serialize::InputArchive& a, const std::string& key, torch::nn::Module& m) {
  torch::serialize::InputArchive sub;
  if (!a.try_read(key, sub)) throw std::runtime_error("state has no module '" + key + "'");
  m.load(sub);
}

void write_generator(torch::serialize::OutputArchive& a, const std::string& key, at::Generator& g) {
  std::lock_guard<std::mutex> lock(g.mutex());
  write_tensor(a, key, g.get_state());
}

void read_generator(torch::serialize::InputArchive& a, const std::string& key, at::Generator& g) {
  auto t = read_tensor(a, key);
  std::lock_guard<std::mutex> lock(g.mutex());
  g.set_state(t);
}

std::string rng_state(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

void set_rng_state(std::mt19937_64& rng, const std::string& state) {
  std::istringstream is(state);
  is >> rng;
  if (!is) throw std::runtime_error("random generator state is malformed");
}

void write_header(torch::serialize::OutputArchive& a, const std::string& name, int obs_dim, int act_dim,
                  int num_envs) {
  write_bytes(a, "algorithm", name);
  write_i64(a, "obs_dim", obs_dim);
  write_i64(a, "act_dim", act_dim);
  write_i64(a, "num_envs", num_envs);
}

int check_header(torch::serialize::InputArchive& a, const std::string& name, int obs_dim, int act_dim) {
  const std::string got = read_bytes(a, "algorithm");
  if (got != name) throw std::runtime_error("state is for algorithm '" + got + "', not '" + name + "'");
  const int64_t od = read_i64(a, "obs_dim"), ad = read_i64(a, "act_dim");
  if (od != obs_dim || ad != act_dim)
    throw std::runtime_error("state has obs_dim " + std::to_string(od) + ", act_dim " + std::to_string(ad) +
                             "; this " + name + " has " + std::to_string(obs_dim) + ", " + std::to_string(act_dim));
  return static_cast<int>(read_i64(a, "num_envs"));
}

void set_learning_rate(torch::optim::Adam& opt, double lr) {
  for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

}  // namespace nets
}  // namespace grove::learn
