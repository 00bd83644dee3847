// ClipModel: a CLIP TorchScript archive behind a torch-free interface.
//
// Any TorchScript module with methods encode_image(Tensor[B,3,S,S]) -> [B,D] and
// encode_text(LongTensor[B,77]) -> [B,D] works: OpenAI's released JIT archives
// (ViT-B-32.pt; their CUDA device constants and half-precision casts are patched
// to CPU/float32 on load, as clip.load(jit=True, device="cpu") does) or the tiny
// model that write_tiny_clip_model() builds for tests and benchmarks.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace grove::reward::score {

class ClipModel {
 public:
  // Loads with torch::jit::load on CPU. Throws std::runtime_error naming the file
  // when it cannot be loaded or lacks encode_image/encode_text.
  static std::unique_ptr<ClipModel> load(const std::string& path);
  ~ClipModel();

  // images: n * 3 * S * S floats (clip_preprocess output); returns [n, D] features
  // (not normalised). Runs without autograd.
  std::vector<float> encode_images(const std::vector<float>& images, int n);
  // tokens: n * 77 ids (ClipTokenizer::tokenize); returns [n, D].
  std::vector<float> encode_text(const std::vector<int64_t>& tokens, int n);

  int input_resolution() const { return input_resolution_; }
  int feature_dim() const { return feature_dim_; }  // known after load (probed with one text)
  const std::string& path() const { return path_; }

 private:
  ClipModel();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int input_resolution_ = 224;
  int feature_dim_ = 0;
};

// A CLIP-shaped TorchScript module with small dimensions, saved with Module::save.
// encode_image: average pool to 4x4, linear to feature_dim; encode_text: mean of
// token embeddings over non-padding tokens (ids modulo vocab_size). Deterministic
// for a seed. It scores nothing meaningful: it exercises the real loader and chain.
struct TinyClipOptions {
  int feature_dim = 32;
  int vocab_size = 49408;
  int input_resolution = 224;
  uint64_t seed = 7;
};
void write_tiny_clip_model(const std::string& path, const TinyClipOptions& options = {});

// L2-normalises each row of a [n, d] matrix in place (zero rows stay zero).
void normalize_rows(std::vector<float>& m, int d);

}  // namespace grove::reward::score
