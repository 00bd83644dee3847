#include "render/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "engine/model/input_file.h"

namespace grove::render {

cv::Mat to_bgr(const reward::Image& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

reward::Image from_bgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  reward::Image img;
  img.width = rgb.cols;
  img.height = rgb.rows;
  img.rgb.assign(rgb.data, rgb.data + size_t(rgb.cols) * rgb.rows * 3);
  return img;
}

void write_png(const std::string& path, const cv::Mat& bgr) {
  const std::filesystem::path p(path);
  if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path);
}

void write_png(const std::string& path, const reward::Image& img) { write_png(path, to_bgr(img)); }

reward::Image read_png(const std::string& path) {
  // Bounded: a FIFO or /dev/zero is refused, and the header's size is checked before OpenCV
  // allocates (a 30-byte PNG can declare 2^31 x 2^31 pixels).
  const std::string bytes = model::read_input_file(path, kMaxImageFileBytes, "image");
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 24 || bytes.compare(0, 8, reinterpret_cast<const char*>(kSig), 8) != 0 ||
      bytes.compare(12, 4, "IHDR") != 0)
    throw std::runtime_error(path + ": not a PNG file (no PNG signature and IHDR header)");
  auto be32 = [&](size_t at) {
    long long v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  const long long w = be32(16), h = be32(20);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels)
    throw std::runtime_error(path + ": the PNG declares " + std::to_string(w) + " x " + std::to_string(h) +
                             " pixels; at most " + std::to_string(kMaxImageSide) + " a side and " +
                             std::to_string(kMaxImagePixels) + " in all are read");
  cv::Mat m;
  try {
    const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
    m = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": the PNG does not decode (" + model::quote_for_message(e.what(), 200) + ")");
  }
  if (m.empty()) throw std::runtime_error(path + ": the PNG does not decode (truncated or corrupt)");
  return from_bgr(m);
}

ImageDiff compare_images(const reward::Image& a, const reward::Image& b, int threshold) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size()) {
    d.same_size = false;
    d.mean_abs = 255;
    d.differing_fraction = 1;
    return d;
  }
  const size_t n = size_t(a.width) * a.height;
  double sum = 0;
  size_t differing = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int v = std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c]));
      sum += v;
      worst = std::max(worst, v);
    }
    differing += worst > threshold;
  }
  d.mean_abs = n ? sum / double(3 * n) : 0;
  d.differing_fraction = n ? double(differing) / double(n) : 0;
  return d;
}

}  // namespace grove::render
