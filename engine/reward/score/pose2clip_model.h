// Pose2CLIP (seed 000 D, E.2): an MLP from pose angles to CLIP image features.
//
// Architecture: input -> Linear(256) -> GELU -> Linear(1024) -> GELU -> Linear(D),
// inputs scaled by 1/pi (angles) before the first layer. Trained with Adam
// (lr 1e-4), batch 512, a cosine learning-rate schedule with linear warm-up over
// the first 10% of steps, loss 1 - cos(pred, target). The model file is a torch
// archive (weights + metadata JSON); beside it FILE.json holds the metadata and
// the file's SHA-256, which load() checks.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/reward/score/pose2clip_dataset.h"

namespace grove::reward::score {

struct Pose2ClipTrainOptions {
  std::vector<int> hidden{256, 1024};
  double lr = 1e-4;
  int batch_size = 512;
  int epochs = 50;
  double warmup_fraction = 0.1;
  double val_fraction = 0.1;
  uint64_t seed = 1;
  bool progress = true;

  template <class V>
  void visit(V& v) {
    v.field("lr", lr, "Adam learning rate");
    v.field("batch_size", batch_size, "mini-batch size");
    v.field("epochs", epochs, "passes over the training split");
    v.field("warmup_fraction", warmup_fraction, "share of steps with linear warm-up");
    v.field("val_fraction", val_fraction, "share of pairs held out for validation");
    v.field("progress", progress, "progress bar on stderr");
  }
};

struct Pose2ClipTrainReport {
  int train_pairs = 0;
  int val_pairs = 0;
  int steps = 0;
  double final_train_loss = 0.0;
  double val_cosine = 0.0;    // mean cos(pred, target) on the validation split (GROVE: 0.86)
  int64_t parameters = 0;
  std::string model_path;
  std::string sha256;
};

// Trains on a dataset folder and writes the model file (+ FILE.json).
Pose2ClipTrainReport train_pose2clip(const Pose2ClipData& data, const std::string& out_path,
                                     const Pose2ClipTrainOptions& options);

class Pose2ClipModel {
 public:
  // Throws std::runtime_error when missing, corrupt (checksum) or not a Pose2CLIP file.
  static std::unique_ptr<Pose2ClipModel> load(const std::string& path);
  ~Pose2ClipModel();
  // inputs [n, input_dim] -> unit features [n, feature_dim]; batched, no autograd.
  std::vector<float> predict(const std::vector<float>& inputs, int n) const;
  int input_dim() const { return input_dim_; }
  int feature_dim() const { return feature_dim_; }
  const std::string& variant() const { return variant_; }
  const std::string& model_name() const { return model_name_; }
  const std::string& metadata_json() const { return metadata_; }

 private:
  Pose2ClipModel();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int input_dim_ = 0;
  int feature_dim_ = 0;
  std::string variant_;
  std::string model_name_;
  std::string metadata_;
};

}  // namespace grove::reward::score
