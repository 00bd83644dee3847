#include "engine/learn/flat_adam.h"

#include <cmath>
#include <stdexcept>

namespace grove::learn::nets {

namespace {

std::string state_key(const torch::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

// dst <- src unless they are already the same memory.
void copy_in(torch::Tensor dst, const torch::Tensor& src) {
  if (src.defined() && src.data_ptr() != dst.data_ptr()) dst.copy_(src.detach().reshape(dst.sizes()));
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

void FlatAdam::clip_grad_norm(double max_norm) {
  torch::NoGradGuard ng;
  std::vector<torch::Tensor> norms;
  norms.reserve(grad_views_.size());
  for (const auto& g : grad_views_) norms.push_back(g.norm(2.0));
  auto total = norms.size() == 1 ? norms[0] : torch::stack(norms).norm(2.0);
  auto coef = torch::clamp(max_norm / (total + 1e-6), c10::nullopt, 1.0);
  grads_.narrow(0, 0, numel_).mul_(coef);
}

void FlatAdam::step() {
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
  exp_avg_.mul_(beta1).add_(g, 1 - beta1);
  exp_avg_sq_.mul_(beta2).addcmul_(g, g, 1 - beta2);
  auto denom = (exp_avg_sq_.sqrt() / std::sqrt(bias_correction2)).add_(o.eps());
  values_.addcdiv_(exp_avg_, denom, -(o.lr() / bias_correction1));
}

}  // namespace grove::learn::nets
