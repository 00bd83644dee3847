// PNG in and out (OpenCV), and conversions between reward::Image (RGB) and cv::Mat (BGR).
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "engine/reward/frame_source.h"

namespace grove::render {

cv::Mat to_bgr(const reward::Image& img);
reward::Image from_bgr(const cv::Mat& bgr);
// Writes a PNG (creating parent folders); throws std::runtime_error when it cannot.
void write_png(const std::string& path, const reward::Image& img);
void write_png(const std::string& path, const cv::Mat& bgr);
// Reads a PNG; throws std::runtime_error when missing or unreadable.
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
