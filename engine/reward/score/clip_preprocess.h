// CLIP image preprocessing (OpenAI's transform): resize the short side to `size`
// with bicubic interpolation (OpenCV INTER_CUBIC), centre crop size x size, RGB,
// scale to [0, 1], normalise with CLIP's mean and std. Output is CHW float32.
#pragma once

#include <vector>

#include "engine/reward/frame_source.h"

namespace grove::reward::score {

inline constexpr float kClipMean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
inline constexpr float kClipStd[3] = {0.26862954f, 0.26130258f, 0.27577711f};

// Appends 3 * size * size floats (channel-major) to out. Throws on an empty image.
void clip_preprocess(const Image& image, int size, std::vector<float>& out);
std::vector<float> clip_preprocess(const Image& image, int size = 224);

// Resizes an RGB image so that its longer side is at most max_side (INTER_AREA);
// unchanged when already small enough.
Image downscale_to_fit(const Image& image, int max_side);
// PNG bytes of an RGB image (OpenCV imencode).
std::vector<unsigned char> encode_png(const Image& image);

}  // namespace grove::reward::score
