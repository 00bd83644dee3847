#include "engine/reward/score/clip_preprocess.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace grove::reward::score {
namespace {

cv::Mat as_mat(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw std::runtime_error("clip_preprocess: empty or inconsistent image (" + std::to_string(image.width) +
                             "x" + std::to_string(image.height) + ", " + std::to_string(image.rgb.size()) +
                             " bytes)");
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
}

}  // namespace

void clip_preprocess(const Image& image, int size, std::vector<float>& out) {
  cv::Mat src = as_mat(image);
  // Short side -> size, like torchvision Resize(size): the long side is truncated.
  int w = image.width, h = image.height;
  int nw, nh;
  if (w <= h) {
    nw = size;
    nh = static_cast<int>(static_cast<double>(size) * h / w);
  } else {
    nh = size;
    nw = static_cast<int>(static_cast<double>(size) * w / h);
  }
  cv::Mat resized;
  if (nw == w && nh == h) resized = src;
  else cv::resize(src, resized, cv::Size(nw, nh), 0, 0, cv::INTER_CUBIC);
  // Centre crop (torchvision CenterCrop rounding).
  int top = static_cast<int>(std::round((nh - size) / 2.0));
  int left = static_cast<int>(std::round((nw - size) / 2.0));
  cv::Mat crop = resized(cv::Rect(left, top, size, size));
  size_t base = out.size();
  out.resize(base + static_cast<size_t>(3) * size * size);
  float* dst = out.data() + base;
  const size_t plane = static_cast<size_t>(size) * size;
  for (int y = 0; y < size; ++y) {
    const uint8_t* row = crop.ptr<uint8_t>(y);
    for (int x = 0; x < size; ++x) {
      for (int c = 0; c < 3; ++c) {
        float v = row[3 * x + c] / 255.0f;
        dst[c * plane + static_cast<size_t>(y) * size + x] = (v - kClipMean[c]) / kClipStd[c];
      }
    }
  }
}

std::vector<float> clip_preprocess(const Image& image, int size) {
  std::vector<float> out;
  clip_preprocess(image, size, out);
  return out;
}

Image downscale_to_fit(const Image& image, int max_side) {
  if (max_side <= 0 || (image.width <= max_side && image.height <= max_side)) return image;
  cv::Mat src = as_mat(image);
  double s = static_cast<double>(max_side) / std::max(image.width, image.height);
  int nw = std::max(1, static_cast<int>(std::lround(image.width * s)));
  int nh = std::max(1, static_cast<int>(std::lround(image.height * s)));
  cv::Mat dst;
  cv::resize(src, dst, cv::Size(nw, nh), 0, 0, cv::INTER_AREA);
  Image out;
  out.width = nw;
  out.height = nh;
  out.rgb.assign(dst.data, dst.data + static_cast<size_t>(nw) * nh * 3);
  return out;
}

std::vector<unsigned char> encode_png(const Image& image) {
  cv::Mat rgb = as_mat(image);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw std::runtime_error("PNG encoding failed");
  return png;
}

}  // namespace grove::reward::score
