// The LibTorch translation unit of Pose2CLIP (network, trainer, loader).
#include "engine/reward/score/pose2clip_model.h"

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/reward/score/model_store.h"

namespace fs = std::filesystem;

namespace grove::reward::score {
namespace {

constexpr double kInputScale = 1.0 / M_PI;

torch::nn::Sequential make_mlp(int in, const std::vector<int>& hidden, int out) {
  torch::nn::Sequential net;
  int prev = in;
  for (int h : hidden) {
    net->push_back(torch::nn::Linear(prev, h));
    net->push_back(torch::nn::GELU());
    prev = h;
  }
  net->push_back(torch::nn::Linear(prev, out));
  return net;
}

}  // namespace

struct Pose2ClipModel::Impl {
  torch::nn::Sequential net{nullptr};
};

Pose2ClipModel::Pose2ClipModel() : impl_(std::make_unique<Impl>()) {}
Pose2ClipModel::~Pose2ClipModel() = default;

Pose2ClipTrainReport train_pose2clip(const Pose2ClipData& data, const std::string& out_path,
                                     const Pose2ClipTrainOptions& o) {
  if (data.n < 2) throw std::runtime_error("Pose2CLIP training needs at least 2 pairs, the dataset has " +
                                           std::to_string(data.n));
  torch::manual_seed(o.seed);
  torch::Tensor x = torch::from_blob(const_cast<float*>(data.inputs.data()), {data.n, data.input_dim}).clone() *
                    kInputScale;
  torch::Tensor y = torch::from_blob(const_cast<float*>(data.features.data()), {data.n, data.feature_dim}).clone();
  y = torch::nn::functional::normalize(y, torch::nn::functional::NormalizeFuncOptions().dim(1));
  torch::Tensor perm = torch::randperm(data.n, torch::kLong);
  int n_val = std::max(1, static_cast<int>(std::round(data.n * o.val_fraction)));
  if (n_val >= data.n) n_val = 1;
  const int n_train = data.n - n_val;
  torch::Tensor xv = x.index_select(0, perm.slice(0, 0, n_val)), yv = y.index_select(0, perm.slice(0, 0, n_val));
  torch::Tensor xt = x.index_select(0, perm.slice(0, n_val)), yt = y.index_select(0, perm.slice(0, n_val));

  torch::nn::Sequential net = make_mlp(data.input_dim, o.hidden, data.feature_dim);
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr));
  const int batch = std::max(1, o.batch_size);
  const int per_epoch = (n_train + batch - 1) / batch;
  const int total_steps = std::max(1, per_epoch * std::max(1, o.epochs));
  const int warmup = static_cast<int>(std::ceil(total_steps * o.warmup_fraction));
  Pose2ClipTrainReport rep;
  int step = 0;
  double last_loss = 0;
  for (int epoch = 0; epoch < std::max(1, o.epochs); ++epoch) {
    torch::Tensor order = torch::randperm(n_train, torch::kLong);
    double epoch_loss = 0;
    for (int b = 0; b < per_epoch; ++b) {
      // Linear warm-up, then cosine decay to 0.
      double lr = step < warmup ? o.lr * (step + 1) / warmup
                                : 0.5 * o.lr * (1 + std::cos(M_PI * (step - warmup) / std::max(1, total_steps - warmup)));
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      torch::Tensor idx = order.slice(0, b * batch, std::min(n_train, (b + 1) * batch));
      torch::Tensor pred = net->forward(xt.index_select(0, idx));
      torch::Tensor loss = 1.0 - torch::cosine_similarity(pred, yt.index_select(0, idx), 1).mean();
      opt.zero_grad();
      loss.backward();
      opt.step();
      epoch_loss += loss.item<double>();
      ++step;
    }
    last_loss = epoch_loss / per_epoch;
    if (o.progress) {
      char label[96];
      std::snprintf(label, sizeof(label), "epochs, loss %.4f", last_loss);
      print_progress(label, epoch + 1, std::max(1, o.epochs));
    }
  }
  net->eval();
  {
    torch::NoGradGuard ng;
    rep.val_cosine = torch::cosine_similarity(net->forward(xv), yv, 1).mean().item<double>();
  }
  rep.train_pairs = n_train;
  rep.val_pairs = n_val;
  rep.steps = step;
  rep.final_train_loss = last_loss;
  for (const auto& p : net->parameters()) rep.parameters += p.numel();

  nlohmann::json meta = {{"format", "grove-pose2clip"},  {"version", 1},
                         {"variant", data.variant},      {"model", data.model_name},
                         {"input_dim", data.input_dim},  {"feature_dim", data.feature_dim},
                         {"hidden", o.hidden},           {"input_scale", kInputScale},
                         {"activation", "gelu"},         {"lr", o.lr},
                         {"batch_size", o.batch_size},   {"epochs", o.epochs},
                         {"warmup_fraction", o.warmup_fraction}, {"train_pairs", n_train},
                         {"val_pairs", n_val},           {"val_cosine", rep.val_cosine},
                         {"parameters", rep.parameters}};
  torch::serialize::OutputArchive ar;
  net->save(ar);
  ar.write("metadata", c10::IValue(meta.dump()));
  fs::path tmp = out_path + ".tmp";
  ar.save_to(tmp.string());
  fs::rename(tmp, out_path);
  rep.sha256 = sha256_file(out_path);
  rep.model_path = out_path;
  nlohmann::json side = meta;
  side["sha256"] = rep.sha256;
  side["file"] = fs::path(out_path).filename().string();
  std::ofstream(out_path + ".json") << side.dump(2) << "\n";
  return rep;
}

std::unique_ptr<Pose2ClipModel> Pose2ClipModel::load(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("Pose2CLIP model '" + path + "' not found");
  fs::path side = path + ".json";
  if (fs::exists(side)) {
    std::ifstream in(side);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("sha256") && j["sha256"].get<std::string>() != sha256_file(path))
      throw std::runtime_error("Pose2CLIP model '" + path + "' failed its SHA-256 check (" + side.string() + ")");
  }
  std::unique_ptr<Pose2ClipModel> m(new Pose2ClipModel());
  nlohmann::json meta;
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path);
    c10::IValue v;
    if (!ar.try_read("metadata", v) || !v.isString()) throw std::runtime_error("no metadata");
    meta = nlohmann::json::parse(v.toStringRef());
  } catch (const std::exception& e) {
    throw std::runtime_error("'" + path + "' is not a Pose2CLIP model file: " + e.what());
  }
  if (meta.value("format", "") != "grove-pose2clip")
    throw std::runtime_error("'" + path + "' is not a Pose2CLIP model file");
  m->input_dim_ = meta.value("input_dim", 0);
  m->feature_dim_ = meta.value("feature_dim", 0);
  m->variant_ = meta.value("variant", "pose2clip");
  m->model_name_ = meta.value("model", "");
  m->metadata_ = meta.dump();
  std::vector<int> hidden = meta.value("hidden", std::vector<int>{256, 1024});
  m->impl_->net = make_mlp(m->input_dim_, hidden, m->feature_dim_);
  try {
    m->impl_->net->load(ar);
  } catch (const c10::Error& e) {
    throw std::runtime_error("Pose2CLIP model '" + path + "': " + e.what_without_backtrace());
  }
  m->impl_->net->eval();
  return m;
}

std::vector<float> Pose2ClipModel::predict(const std::vector<float>& inputs, int n) const {
  if (n <= 0) return {};
  if (inputs.size() != static_cast<size_t>(n) * input_dim_)
    throw std::runtime_error("Pose2CLIP: expected " + std::to_string(n) + " x " + std::to_string(input_dim_) + " inputs");
  torch::NoGradGuard ng;
  torch::Tensor x = torch::from_blob(const_cast<float*>(inputs.data()), {n, input_dim_}) * kInputScale;
  torch::Tensor y = impl_->net->forward(x);
  y = torch::nn::functional::normalize(y, torch::nn::functional::NormalizeFuncOptions().dim(1)).contiguous();
  return std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
}

}  // namespace grove::reward::score
