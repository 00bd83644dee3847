// load_image: existence, size and integrity checks around cv::imdecode.
#include "engine/pose/image_load.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/model/input_file.h"

namespace grove::pose {

namespace fs = std::filesystem;
using Kind = ImageError::Kind;
// The bound of every image file read (render/image_io.h read_png uses the same 64 MiB).
constexpr std::size_t kMaxImageFileBytes = 64u << 20;

namespace {
uint32_t be32(const std::string& b, size_t o) {
  return (uint32_t(uint8_t(b[o])) << 24) | (uint32_t(uint8_t(b[o + 1])) << 16) | (uint32_t(uint8_t(b[o + 2])) << 8) |
         uint32_t(uint8_t(b[o + 3]));
}
uint32_t le32(const std::string& b, size_t o) {
  return uint32_t(uint8_t(b[o])) | (uint32_t(uint8_t(b[o + 1])) << 8) | (uint32_t(uint8_t(b[o + 2])) << 16) |
         (uint32_t(uint8_t(b[o + 3])) << 24);
}
bool starts(const std::string& b, const char* magic, size_t n) { return b.size() >= n && b.compare(0, n, magic, n) == 0; }
}  // namespace

std::pair<int, int> sniff_image_size(const std::string& b, const std::string& path) {
  auto truncated = [&] { return ImageError(Kind::kTruncated, "'" + path + "' is truncated (its header is cut short)"); };
  if (starts(b, "\x89PNG\r\n\x1a\n", 8)) {
    if (b.size() < 24) throw truncated();
    return {int(std::min<uint32_t>(be32(b, 16), 1u << 30)), int(std::min<uint32_t>(be32(b, 20), 1u << 30))};
  }
  if (starts(b, "\xff\xd8", 2)) {
    // Walk the JPEG segments to the first start-of-frame marker.
    size_t o = 2;
    while (o + 4 <= b.size()) {
      if (uint8_t(b[o]) != 0xFF) return {0, 0};
      const uint8_t m = uint8_t(b[o + 1]);
      if (m == 0xD8 || (m >= 0xD0 && m <= 0xD7) || m == 0x01) {
        o += 2;
        continue;
      }
      const size_t len = (size_t(uint8_t(b[o + 2])) << 8) | uint8_t(b[o + 3]);
      if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
        if (o + 9 > b.size()) throw truncated();
        const int h = (uint8_t(b[o + 5]) << 8) | uint8_t(b[o + 6]);
        const int w = (uint8_t(b[o + 7]) << 8) | uint8_t(b[o + 8]);
        return {w, h};
      }
      o += 2 + len;
    }
    throw truncated();
  }
  if (starts(b, "BM", 2)) {
    if (b.size() < 26) throw truncated();
    const int32_t w = int32_t(le32(b, 18)), h = int32_t(le32(b, 22));
    return {std::abs(w), std::abs(h)};
  }
  if (starts(b, "GIF8", 4)) {
    if (b.size() < 10) throw truncated();
    return {uint8_t(b[6]) | (uint8_t(b[7]) << 8), uint8_t(b[8]) | (uint8_t(b[9]) << 8)};
  }
  return {0, 0};
}

cv::Mat load_image(const std::string& path, const ImageLimits& limits) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ImageError(Kind::kMissing, "image '" + path + "' does not exist");
  if (!fs::is_regular_file(path, ec)) throw ImageError(Kind::kNotAFile, "'" + path + "' is not a regular file");
  // Bounded like render::read_png (the same 64 MiB, through the engine's one bounded reader): a
  // huge or growing file is refused before it is read into memory.
  std::string bytes;
  try {
    bytes = model::read_input_file(path, kMaxImageFileBytes, "image");
  } catch (const model::InputFileError& e) {
    std::error_code ec2;
    const bool big = fs::is_regular_file(path, ec2) && fs::file_size(path, ec2) > kMaxImageFileBytes;
    throw ImageError(big ? Kind::kTooLarge : Kind::kMissing, e.what());
  }
  if (bytes.empty()) throw ImageError(Kind::kEmpty, "image '" + path + "' is empty (0 bytes)");
  auto [w, h] = sniff_image_size(bytes, path);
  auto check_size = [&](int64_t ww, int64_t hh) {
    if (ww > limits.max_side || hh > limits.max_side || ww * hh > limits.max_pixels)
      throw ImageError(Kind::kTooLarge, "image '" + path + "' is " + std::to_string(ww) + "x" + std::to_string(hh) +
                                            ", larger than the limit (" + std::to_string(limits.max_side) +
                                            " per side, " + std::to_string(limits.max_pixels) + " pixels)");
  };
  if (w > 0 && h > 0) check_size(w, h);
  // OpenCV decodes a cut-off JPEG or PNG silently (grey rows): require the end markers.
  if (starts(bytes, "\xff\xd8", 2) && bytes.find("\xff\xd9", bytes.size() > 64 ? bytes.size() - 64 : 0) == std::string::npos)
    throw ImageError(Kind::kTruncated, "image '" + path + "' is a truncated JPEG (no end-of-image marker)");
  if (starts(bytes, "\x89PNG\r\n\x1a\n", 8) && bytes.find("IEND", bytes.size() > 32 ? bytes.size() - 32 : 0) == std::string::npos)
    throw ImageError(Kind::kTruncated, "image '" + path + "' is a truncated PNG (no IEND chunk)");
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw ImageError(Kind::kUndecodable, "image '" + path + "' could not be decoded: " + e.what());
  }
  if (img.empty())
    throw ImageError(Kind::kUndecodable, "'" + path + "' is not an image OpenCV can decode (" +
                                             std::to_string(bytes.size()) + " bytes)");
  check_size(img.cols, img.rows);
  return img;
}

}  // namespace grove::pose
