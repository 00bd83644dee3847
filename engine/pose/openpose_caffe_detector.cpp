// OpenPoseCaffeDetector: blob at the network's height (width by aspect, a multiple of 8), one
// forward pass, channels split into maps, decoded.
#include "engine/pose/openpose_caffe_detector.h"

#include <opencv2/dnn.hpp>

#include <filesystem>

namespace grove::pose {

struct OpenPoseCaffeDetector::Impl {
  cv::dnn::Net net;
  int input_height;
  OpenPoseDecodeOptions decode;
};

OpenPoseCaffeDetector::OpenPoseCaffeDetector(const std::string& prototxt, const std::string& caffemodel,
                                             int input_height, OpenPoseDecodeOptions decode)
    : impl_(std::make_unique<Impl>()) {
  for (const std::string& f : {prototxt, caffemodel})
    if (!f.empty() && !std::filesystem::exists(f))
      throw DetectorUnavailable("OpenPose caffe file '" + f + "' does not exist (OpenPose's models/pose/body_25/)");
  try {
    impl_->net = cv::dnn::readNetFromCaffe(prototxt, caffemodel);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("OpenCV cannot read the OpenPose network '" + prototxt + "': " + e.what());
  }
  if (impl_->net.empty()) throw std::runtime_error("OpenCV read an empty network from '" + prototxt + "'");
  impl_->input_height = input_height;
  impl_->decode = decode;
}

OpenPoseCaffeDetector::~OpenPoseCaffeDetector() = default;

std::vector<Person> OpenPoseCaffeDetector::detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("openpose-caffe: needs an 8-bit BGR image");
  const int h = impl_->input_height;
  const int w = std::max(8, int(std::lround(double(bgr.cols) * h / bgr.rows / 8.0)) * 8);
  cv::Mat blob = cv::dnn::blobFromImage(bgr, 1.0 / 255, cv::Size(w, h), cv::Scalar(0, 0, 0), false, false);
  cv::Mat out;
  try {
    impl_->net.setInput(blob);
    out = impl_->net.forward();
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string("openpose-caffe: forward pass failed: ") + e.what());
  }
  if (out.dims != 4 || out.size[1] < 78)
    throw std::runtime_error("openpose-caffe: the network gives " + std::to_string(out.dims == 4 ? out.size[1] : 0) +
                             " channels; BODY_25 needs 78 (25 parts, background, 26 x 2 PAFs)");
  const int C = out.size[1], mh = out.size[2], mw = out.size[3];
  std::vector<cv::Mat> maps;
  for (int c = 0; c < C; ++c) maps.emplace_back(mh, mw, CV_32F, out.ptr<float>(0, c));
  // Map pixels -> network input pixels -> image pixels.
  const double sx = double(w) / mw * bgr.cols / w, sy = double(h) / mh * bgr.rows / h;
  return decode_openpose_body25(maps, sx, sy, impl_->decode);
}

}  // namespace grove::pose
