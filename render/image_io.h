// PNG in and out (OpenCV), and conversions between reward::Image (RGB) and cv::Mat (BGR).
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <string>

#include "engine/reward/frame_source.h"

namespace grove::render {

cv::Mat to_bgr(const reward::Image& img);
reward::Image from_bgr(const cv::Mat& bgr);
// Writes a PNG (creating parent folders); throws std::runtime_error when it cannot.
void write_png(const std::string& path, const reward::Image& img);
void write_png(const std::string& path, const cv::Mat& bgr);
// Limits of read_png (issue #21): a regular file of at most 64 MiB whose PNG header declares at
// most 16384 pixels a side and 64 M pixels in all, checked before anything is decoded.
inline constexpr std::size_t kMaxImageFileBytes = 64u << 20;
inline constexpr long long kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 64ll << 20;
// Reads a PNG within those limits. Throws std::runtime_error "PATH: reason" when it is missing,
// not a regular file, too large, not a PNG, declares too many pixels or does not decode.
reward::Image read_png(const std::string& path);

// Image comparison for golden tests: mean absolute difference over all channels (0..255) and
// the fraction of pixels whose largest channel difference exceeds `pixel_threshold`.
struct ImageDiff {
  double mean_abs = 0;
  double differing_fraction = 0;
  bool same_size = true;
};
ImageDiff compare_images(const reward::Image& a, const reward::Image& b, int pixel_threshold = 24);

}  // namespace grove::render
