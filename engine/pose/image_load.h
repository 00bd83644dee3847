// Loading the input image (seed 001 Task 1.1) with one error kind per failure, so the CLI can
// say what is wrong: a missing path, an empty/truncated/undecodable file, or an image too large
// to decode safely (checked from the header before any pixel is decoded).
#pragma once

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace grove::pose {

struct ImageError : std::runtime_error {
  enum class Kind { kMissing, kNotAFile, kEmpty, kTruncated, kUndecodable, kTooLarge };
  ImageError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
  Kind kind;
};

struct ImageLimits {
  int64_t max_pixels = 64LL * 1024 * 1024;  // 8192 x 8192
  int max_side = 16384;
};

// Width and height from a PNG/JPEG/BMP/GIF header; {0, 0} when the format is not one of those.
// Throws ImageError kTruncated when the header itself is cut short.
std::pair<int, int> sniff_image_size(const std::string& bytes, const std::string& path);

// BGR 8-bit image as OpenCV decodes it (no resizing, as the seed). Throws ImageError.
cv::Mat load_image(const std::string& path, const ImageLimits& limits = {});

}  // namespace grove::pose
