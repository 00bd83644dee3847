// The random-weight CLIP architecture: the released ViT-B/32 shape, a graph
// that loads through the real ClipModel loader, a causal text tower, and clear
// errors for unusable dimensions.
#include <gtest/gtest.h>

#include <torch/script.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "engine/reward/score/clip_architecture.h"
#include "engine/reward/score/clip_model.h"
#include "tests/engine/reward/score/score_fixtures.h"

using namespace grove::reward::score;

namespace {

ClipArchitecture small_arch() {
  ClipArchitecture a;
  a.image_resolution = 64;
  a.patch_size = 16;
  a.vision_width = 32;
  a.vision_layers = 2;
  a.vision_heads = 4;
  a.embed_dim = 24;
  a.text_width = 16;
  a.text_layers = 2;
  a.text_heads = 2;
  return a;
}

std::vector<int64_t> prompt(std::initializer_list<int64_t> ids) {
  std::vector<int64_t> t(77, 0);
  int i = 0;
  t[i++] = 49406;
  for (int64_t id : ids) t[i++] = id;
  t[i] = 49407;
  return t;
}

}  // namespace

TEST(ClipArchitecture, Vit32ShapeHasTheReleasedParameterCount) {
  // OpenAI's ViT-B/32 has 151,277,313 parameters; one of them is logit_scale,
  // which scoring does not use.
  EXPECT_EQ(ClipArchitecture::vit_b32().parameter_count(), 151277312);
}

TEST(ClipArchitecture, SavedModuleLoadsAndMatchesItsDeclaredSize) {
  const ClipArchitecture a = small_arch();
  const std::string path = grove::test::temp_dir("clip_arch") + "/arch.pt";
  write_random_clip_model(path, a);

  torch::jit::Module raw = torch::jit::load(path);
  int64_t n = 0;
  for (const auto& p : raw.parameters()) n += p.numel();
  EXPECT_EQ(n, a.parameter_count());

  auto clip = ClipModel::load(path);
  EXPECT_EQ(clip->input_resolution(), 64);
  EXPECT_EQ(clip->feature_dim(), 24);
  std::vector<float> images(2 * 3 * 64 * 64);
  for (size_t i = 0; i < images.size(); ++i) images[i] = i < images.size() / 2 ? 0.5f : std::sin(0.01f * i);
  const std::vector<float> f = clip->encode_images(images, 2);
  ASSERT_EQ(f.size(), 48u);
  double diff = 0;
  for (int k = 0; k < 24; ++k) {
    ASSERT_TRUE(std::isfinite(f[k]) && std::isfinite(f[24 + k]));
    diff += std::abs(f[k] - f[24 + k]);
  }
  EXPECT_GT(diff, 1e-3) << "different images must give different features";
}

TEST(ClipArchitecture, TextTowerIsCausalAndReadsTheEndToken) {
  const std::string path = grove::test::temp_dir("clip_arch_text") + "/arch.pt";
  write_random_clip_model(path, small_arch());
  auto clip = ClipModel::load(path);
  std::vector<int64_t> a = prompt({320, 1125});
  std::vector<int64_t> padded = a;
  padded[10] = 555;  // after the end token: the causal mask hides it
  std::vector<int64_t> other = prompt({320, 2000});
  const auto fa = clip->encode_text(a, 1), fp = clip->encode_text(padded, 1), fo = clip->encode_text(other, 1);
  double same = 0, changed = 0;
  for (size_t k = 0; k < fa.size(); ++k) {
    same += std::abs(fa[k] - fp[k]);
    changed += std::abs(fa[k] - fo[k]);
  }
  EXPECT_LT(same, 1e-5);
  EXPECT_GT(changed, 1e-3);
}

TEST(ClipArchitecture, UnusableDimensionsAreNamed) {
  ClipArchitecture a = small_arch();
  a.vision_heads = 5;
  try {
    validate(a);
    FAIL() << "width 32 with 5 heads must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vision_width"), std::string::npos) << e.what();
  }
  a = small_arch();
  a.patch_size = 10;
  EXPECT_THROW(write_random_clip_model("/nonexistent/never.pt", a), std::invalid_argument);
  a = small_arch();
  a.text_layers = 0;
  EXPECT_THROW(validate(a), std::invalid_argument);
}
