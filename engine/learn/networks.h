// INTERNAL to engine/learn: includes LibTorch (~20 s per translation unit), so
// only engine/learn/*.cpp files that already need torch include it. Everything
// outside engine/learn talks to the torch-free Algorithm interface.
//
// Networks (torch::nn): MLP with configurable hidden sizes and activation (elu
// default), a Gaussian policy head with a state-independent log std, value / Q
// heads (MLPs with one or act_dim*bins outputs), and a running observation
// normaliser (Welford / Chan merge of batch moments, mean/var, clip). Plus the
// serialisation helpers the algorithms use for resume state.
#pragma once

#include <torch/torch.h>

#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace grove::learn::nets {

// Linear layers with `activation` between them; the last layer has no activation.
// The output layer's weights are scaled by `out_scale` (small for policy means).
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, const std::vector<int>& hidden, int out, const std::string& activation, double out_scale = 1.0);
  torch::Tensor forward(torch::Tensor x);
  torch::nn::Sequential seq{nullptr};
};
TORCH_MODULE(Mlp);

// Running mean / variance of observations, updated with batch moments:
//   delta = mean_b - mean; n' = n + n_b; mean += delta n_b / n'
//   M2' = var n + var_b n_b + delta^2 n n_b / n';  var = M2' / n'
// normalize(x) = clamp((x - mean) / sqrt(var + 1e-8), -clip, clip).
struct RunningNormImpl : torch::nn::Module {
  RunningNormImpl(int dim, double clip);
  void update(const torch::Tensor& x);  // x [B, dim]
  // The same merge from a batch's moments (mean_b, biased var_b [dim], float64; n_b rows):
  // how distributed PPO applies the moments summed over every rank.
  void update_moments(const torch::Tensor& mean_b, const torch::Tensor& var_b, double n_b);
  torch::Tensor normalize(const torch::Tensor& x) const;
  torch::Tensor mean, var, count;  // buffers (float64 for the moments)
  double clip;

 private:
  void merge(const double* mean_b, const double* var_b, double n_b);
};
TORCH_MODULE(RunningNorm);

// a ~ N(mu(s), exp(log_std)^2), log_std a learned vector independent of s.
// experts > 0: mu is a mixture of experts (seed 002 Table 6, 12 experts): K expert MLPs and a
// gating MLP of the same hidden sizes, mu(s) = sum_k softmax(gate(s))_k mu_k(s).
struct GaussianPolicyImpl : torch::nn::Module {
  GaussianPolicyImpl(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& activation,
                     double init_log_std, int experts = 0);
  torch::Tensor forward(torch::Tensor obs);  // the mean
  torch::Tensor log_prob(const torch::Tensor& action, const torch::Tensor& mu) const;  // [B]
  Mlp mu{nullptr};                      // experts == 0
  Mlp gate{nullptr};                    // experts > 0
  std::vector<Mlp> expert;
  torch::Tensor log_std;
};
TORCH_MODULE(GaussianPolicy);

// Seeds the global generator while building networks, so initial weights depend
// only on `seed`; serialises concurrent constructions in one process.
class InitGuard {
 public:
  explicit InitGuard(uint64_t seed);
  ~InitGuard();
 private:
  std::unique_lock<std::mutex> lock_;
};

// Copy parameters and buffers of `from` into `to` (same architecture).
void hard_update(torch::nn::Module& to, const torch::nn::Module& from);
// to = (1 - tau) to + tau from.
void soft_update(torch::nn::Module& to, const torch::nn::Module& from, double tau);

// [rows, cols] float32 tensor copied from row-major data, and back.
torch::Tensor to_tensor(const std::vector<float>& v, int64_t rows, int64_t cols);
torch::Tensor to_tensor(const float* data, int64_t rows, int64_t cols);
std::vector<float> to_vector(const torch::Tensor& t);

// ---- resume-state serialisation ----
std::string archive_bytes(torch::serialize::OutputArchive& a);
void load_archive(torch::serialize::InputArchive& a, const std::string& bytes, const char* what);
void write_bytes(torch::serialize::OutputArchive& a, const std::string& key, const std::string& bytes);
std::string read_bytes(torch::serialize::InputArchive& a, const std::string& key);
void write_i64(torch::serialize::OutputArchive& a, const std::string& key, int64_t v);
int64_t read_i64(torch::serialize::InputArchive& a, const std::string& key);
void write_f64(torch::serialize::OutputArchive& a, const std::string& key, double v);
double read_f64(torch::serialize::InputArchive& a, const std::string& key);
void write_tensor(torch::serialize::OutputArchive& a, const std::string& key, const torch::Tensor& t);
torch::Tensor read_tensor(torch::serialize::InputArchive& a, const std::string& key);
void write_module(torch::serialize::OutputArchive& a, const std::string& key, const torch::nn::Module& m);
void read_module(torch::serialize::InputArchive& a, const std::string& key, torch::nn::Module& m);
template <class Opt>
void write_optimizer(torch::serialize::OutputArchive& a, const std::string& key, const Opt& opt) {
  torch::serialize::OutputArchive sub;
  opt.save(sub);
  a.write(key, sub);
}
template <class Opt>
void read_optimizer(torch::serialize::InputArchive& a, const std::string& key, Opt& opt) {
  torch::serialize::InputArchive sub;
  a.read(key, sub);
  opt.load(sub);
}
void write_generator(torch::serialize::OutputArchive& a, const std::string& key, at::Generator& g);
void read_generator(torch::serialize::InputArchive& a, const std::string& key, at::Generator& g);
std::string rng_state(const std::mt19937_64& rng);
void set_rng_state(std::mt19937_64& rng, const std::string& state);

// Checks the "algorithm" / dims header of a state blob; throws std::runtime_error.
void write_header(torch::serialize::OutputArchive& a, const std::string& name, int obs_dim, int act_dim,
                  int num_envs);
int check_header(torch::serialize::InputArchive& a, const std::string& name, int obs_dim, int act_dim);

void set_learning_rate(torch::optim::Adam& opt, double lr);

}  // namespace grove::learn::nets
