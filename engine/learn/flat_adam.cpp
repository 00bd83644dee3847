#include "engine/learn/flat_adam.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grove::learn::nets {

namespace {

std::string state_key(const torch::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

// dst <- src unless they are already the same memory.
void copy_in(torch::Tensor dst, const torch::Tensor& src) {
  if (src.defined() && src.data_ptr() != dst.data_ptr()) dst.copy_(src.detach().reshape(dst.sizes()));
}

// The Adam step in one pass over the buffers (instead of eight ATen ops, each a pass over
// 1 MB+): 0.2 ms instead of 1 ms for 311k parameters. The arithmetic is ATen's, rounding for
// rounding, on CPUs with AVX2 and FMA (ATen's vectorised kernels there: add_ with alpha and
// addcmul_ are fused multiply-adds, mul_/div_/sqrt/addcdiv_ single IEEE operations), so a
// step equals torch::optim::Adam's bit for bit given the same (clipped) gradients; elsewhere
// the ATen ops run instead.
struct AdamScalars {
  float beta1, one_minus_beta1, beta2, one_minus_beta2, sqrt_bias_correction2, eps, neg_step_size, grad_scale;
};

bool fused_update_available() {
  static const bool ok = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return ok;
}

__attribute__((target("avx2,fma"))) void fused_adam_update(float* p, const float* g, float* m, float* v, int64_t n,
                                                           const AdamScalars& k, bool scale_grad) {
  int64_t i = 0;
  const __m256 b1 = _mm256_set1_ps(k.beta1), a1 = _mm256_set1_ps(k.one_minus_beta1), b2 = _mm256_set1_ps(k.beta2),
               a2 = _mm256_set1_ps(k.one_minus_beta2), bc2 = _mm256_set1_ps(k.sqrt_bias_correction2),
               eps = _mm256_set1_ps(k.eps), step = _mm256_set1_ps(k.neg_step_size), scale = _mm256_set1_ps(k.grad_scale);
  for (; i + 8 <= n; i += 8) {
    __m256 gi = _mm256_loadu_ps(g + i);
    if (scale_grad) gi = _mm256_mul_ps(gi, scale);                                     // clip_grad_norm_'s mul_
    __m256 mi = _mm256_fmadd_ps(a1, gi, _mm256_mul_ps(_mm256_loadu_ps(m + i), b1));      // mul_(b1).add_(g, 1 - b1)
    __m256 vi = _mm256_fmadd_ps(_mm256_mul_ps(a2, gi), gi, _mm256_mul_ps(_mm256_loadu_ps(v + i), b2));  // addcmul_
    __m256 d = _mm256_add_ps(_mm256_div_ps(_mm256_sqrt_ps(vi), bc2), eps);
    __m256 pi = _mm256_add_ps(_mm256_loadu_ps(p + i), _mm256_div_ps(_mm256_mul_ps(step, mi), d));  // addcdiv_
    _mm256_storeu_ps(p + i, pi);
    _mm256_storeu_ps(m + i, mi);
    _mm256_storeu_ps(v + i, vi);
  }
  for (; i < n; ++i) {
    const float gi = scale_grad ? g[i] * k.grad_scale : g[i];
    const float mi = std::fma(k.one_minus_beta1, gi, m[i] * k.beta1);
    const float vi = std::fma(k.one_minus_beta2 * gi, gi, v[i] * k.beta2);
    const float d = __builtin_sqrtf(vi) / k.sqrt_bias_correction2 + k.eps;
    p[i] = p[i] + k.neg_step_size * mi / d;
    m[i] = mi;
    v[i] = vi;
  }
}

// Sum of squares in double (four lanes of two accumulators, then a fixed order): the
// gradient norm for clipping in one pass, instead of a norm per tensor and their norm.
__attribute__((target("avx2,fma"))) double sum_of_squares_avx2(const float* g, int64_t n) {
  __m256d a0 = _mm256_setzero_pd(), a1 = _mm256_setzero_pd();
  int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 x = _mm256_loadu_ps(g + i);
    const __m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(x)), hi = _mm256_cvtps_pd(_mm256_extractf128_ps(x, 1));
    a0 = _mm256_fmadd_pd(lo, lo, a0);
    a1 = _mm256_fmadd_pd(hi, hi, a1);
  }
  double lanes[8];
  _mm256_storeu_pd(lanes, a0);
  _mm256_storeu_pd(lanes + 4, a1);
  double s = 0;
  for (double l : lanes) s += l;
  for (; i < n; ++i) s += static_cast<double>(g[i]) * g[i];
  return s;
}

double sum_of_squares(const float* g, int64_t n) {
  double s = 0;
  for (int64_t i = 0; i < n; ++i) s += static_cast<double>(g[i]) * g[i];
  return s;
}

}  // namespace

FlatAdam::FlatAdam(std::vector<torch::Tensor> params, const torch::optim::AdamOptions& options, int64_t grad_extra)
    : params_(std::move(params)) {
  if (options.weight_decay() != 0 || options.amsgrad())
    throw std::invalid_argument("FlatAdam: weight decay and amsgrad are not supported");
  offsets_.push_back(0);
  for (const auto& p : params_) offsets_.push_back(offsets_.back() + p.numel());
  numel_ = offsets_.back();
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  values_ = torch::empty({numel_}, f32);
  grads_ = torch::zeros({numel_ + grad_extra}, f32);
  exp_avg_ = torch::zeros({numel_}, f32);
  exp_avg_sq_ = torch::zeros({numel_}, f32);
  denom_ = torch::empty({numel_}, f32);
  for (size_t i = 0; i < params_.size(); ++i)
    grad_views_.push_back(grads_.slice(0, offsets_[i], offsets_[i + 1]).view(params_[i].sizes()));
  opt_ = std::make_unique<torch::optim::Adam>(params_, options);
  rebind();
}

void FlatAdam::rebind() {
  torch::NoGradGuard ng;
  for (size_t i = 0; i < params_.size(); ++i) {
    auto& p = params_[i];
    auto shape = p.sizes().vec();
    auto slot = [&](const torch::Tensor& flat) { return flat.slice(0, offsets_[i], offsets_[i + 1]).view(shape); };
    auto value = slot(values_);
    copy_in(value, p);
    p.set_data(value);
    p.mutable_grad() = grad_views_[i];

    auto& states = opt_->state();
    auto it = states.find(state_key(p));
    auto m = slot(exp_avg_), v = slot(exp_avg_sq_);
    if (it == states.end()) {
      m.zero_();
      v.zero_();
      auto s = std::make_unique<torch::optim::AdamParamState>();
      s->step(0);
      s->exp_avg(m);
      s->exp_avg_sq(v);
      states[state_key(p)] = std::move(s);
    } else {
      auto& s = static_cast<torch::optim::AdamParamState&>(*it->second);
      copy_in(m, s.exp_avg());
      copy_in(v, s.exp_avg_sq());
      s.exp_avg(m);
      s.exp_avg_sq(v);
    }
  }
}

float FlatAdam::clip_coefficient(double max_norm) const {
  const float* g = grads_.data_ptr<float>();
  const double norm = std::sqrt(fused_update_available() ? sum_of_squares_avx2(g, numel_) : sum_of_squares(g, numel_));
  return static_cast<float>(std::min(1.0, max_norm / (norm + 1e-6)));
}

void FlatAdam::step(double max_grad_norm) {
  torch::NoGradGuard ng;
  auto& states = opt_->state();
  int64_t step = 0;
  for (const auto& p : params_) {
    auto& s = static_cast<torch::optim::AdamParamState&>(*states.at(state_key(p)));
    s.step(s.step() + 1);
    step = s.step();  // every parameter steps together
  }
  const auto& o = static_cast<const torch::optim::AdamOptions&>(opt_->param_groups()[0].options());
  const double beta1 = std::get<0>(o.betas()), beta2 = std::get<1>(o.betas());
  const double bias_correction1 = 1 - std::pow(beta1, step);
  const double bias_correction2 = 1 - std::pow(beta2, step);
  auto g = grads_.narrow(0, 0, numel_);
  const bool clip = max_grad_norm > 0;
  const float coef = clip ? clip_coefficient(max_grad_norm) : 1.0f;
  if (fused_update_available()) {
    AdamScalars k;
    k.beta1 = static_cast<float>(beta1);
    k.one_minus_beta1 = static_cast<float>(1 - beta1);
    k.beta2 = static_cast<float>(beta2);
    k.one_minus_beta2 = static_cast<float>(1 - beta2);
    k.sqrt_bias_correction2 = static_cast<float>(std::sqrt(bias_correction2));
    k.eps = static_cast<float>(o.eps());
    k.neg_step_size = static_cast<float>(-(o.lr() / bias_correction1));
    k.grad_scale = coef;
    fused_adam_update(values_.data_ptr<float>(), g.data_ptr<float>(), exp_avg_.data_ptr<float>(),
                      exp_avg_sq_.data_ptr<float>(), numel_, k, clip);
    return;
  }
  if (clip) g.mul_(coef);
  exp_avg_.mul_(beta1).add_(g, 1 - beta1);
  exp_avg_sq_.mul_(beta2).addcmul_(g, g, 1 - beta2);
  // torch: denom = (exp_avg_sq.sqrt() / sqrt(bias_correction2)).add_(eps), the same kernels
  // into a kept buffer.
  at::sqrt_out(denom_, exp_avg_sq_);
  denom_.div_(std::sqrt(bias_correction2)).add_(o.eps());
  values_.addcdiv_(exp_avg_, denom_, -(o.lr() / bias_correction1));
}

}  // namespace grove::learn::nets
