#include "render/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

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
  cv::Mat m = cv::imread(path, cv::IMREAD_COLOR);
  if (m.empty()) throw std::runtime_error("cannot read image " + path);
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
