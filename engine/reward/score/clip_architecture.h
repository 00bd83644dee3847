#pragma once
// CLIP's real architecture (ViT image tower + causal text transformer, as in
// OpenAI's clip/model.py) written as a TorchScript module with random weights.
// It scores nothing meaningful; it exists so that the cost of the real encoder
// can be measured (grove bench score) and the loader exercised on a genuine
// transformer graph when the released weights cannot be downloaded.
#include <cstdint>
#include <string>

namespace grove::reward::score {

struct ClipArchitecture {
  int image_resolution = 224;
  int patch_size = 32;
  int vision_width = 768;
  int vision_layers = 12;
  int vision_heads = 12;
  int embed_dim = 512;
  int context_length = 77;
  int vocab_size = 49408;
  int text_width = 512;
  int text_layers = 12;
  int text_heads = 8;
  uint64_t seed = 11;

  static ClipArchitecture vit_b32() { return {}; }  // the released ViT-B/32 shape
  std::string describe() const;                      // e.g. "ViT 768x12 / text 512x12, 151.3M parameters"
  int64_t parameter_count() const;
};

// Throws std::invalid_argument naming the field when a dimension is unusable
// (non-positive, width not divisible by heads, resolution not divisible by patch).
void validate(const ClipArchitecture& a);

// Writes the module with Module::save (encode_image, encode_text, input_resolution).
void write_random_clip_model(const std::string& path, const ClipArchitecture& a);

}  // namespace grove::reward::score
