// MoveNet: letterbox to the model's square input, run, map (y, x, score) back to pixels.
#include "engine/pose/movenet_detector.h"

#include <opencv2/imgproc.hpp>

namespace grove::pose {

NdArray letterbox_input(const cv::Mat& bgr, int width, int height, bool as_float01, Letterbox* box) {
  const double s = std::min(double(width) / bgr.cols, double(height) / bgr.rows);
  const int w = std::max(1, int(std::lround(bgr.cols * s))), h = std::max(1, int(std::lround(bgr.rows * s)));
  cv::Mat resized, rgb;
  cv::resize(bgr, resized, cv::Size(w, h), 0, 0, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat canvas = cv::Mat::zeros(height, width, CV_8UC3);
  resized.copyTo(canvas(cv::Rect(0, 0, std::min(w, width), std::min(h, height))));
  cv::cvtColor(canvas, rgb, cv::COLOR_BGR2RGB);
  NdArray a;
  a.shape = {1, height, width, 3};
  a.is_int = !as_float01;
  const size_t n = size_t(width) * height * 3;
  if (a.is_int) a.i.resize(n); else a.f.resize(n);
  const uint8_t* p = rgb.ptr<uint8_t>(0);
  for (size_t k = 0; k < n; ++k) {
    if (a.is_int) a.i[k] = p[k]; else a.f[k] = p[k] / 255.0f;
  }
  if (box) *box = {s, width, height};
  return a;
}

MoveNetDetector::MoveNetDetector(const std::string& variant, const std::string& model_json, float min_person_score)
    : variant_(variant), graph_(TfjsGraph::load(model_json)), min_person_score_(min_person_score) {
  size_ = variant == "lightning" ? 192 : 256;
}

std::vector<Person> MoveNetDetector::detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument(name() + ": needs an 8-bit BGR image");
  Letterbox lb;
  int w = size_, h = size_;
  // Multipose's graph would take any multiple of 32, but its signature pins 256 x 256: the
  // image is letterboxed into that square like the single-pose models.
  NdArray in = letterbox_input(bgr, w, h, false, &lb);
  const std::string input_key = graph_.inputs().empty() ? "input" : graph_.inputs()[0].key;
  auto out = graph_.run({{input_key, in}});
  const NdArray& o = out.begin()->second;
  std::vector<Person> people;
  auto keypoints = [&](int64_t base) {
    std::array<Keypoint, 17> coco;
    for (int k = 0; k < 17; ++k) {
      coco[k].y = float(o.at(base + 3 * k) * h / lb.scale);
      coco[k].x = float(o.at(base + 3 * k + 1) * w / lb.scale);
      coco[k].c = o.at(base + 3 * k + 2);
    }
    return coco;
  };
  if (variant_ == "multipose") {
    // [1, 6, 56]: 17 x (y, x, score), then box (ymin, xmin, ymax, xmax, score).
    if (o.shape.size() != 3 || o.shape[2] != 56) throw std::runtime_error(name() + ": unexpected output shape");
    for (int64_t p = 0; p < o.shape[1]; ++p) {
      const int64_t base = p * 56;
      const float score = o.at(base + 55);
      if (score < min_person_score_) continue;
      Person person = from_coco17(keypoints(base));
      person.score = score;
      people.push_back(person);
    }
  } else {
    if (o.numel() != 51) throw std::runtime_error(name() + ": unexpected output size " + std::to_string(o.numel()));
    Person person = from_coco17(keypoints(0));
    float sum = 0;
    for (int k = 0; k < 17; ++k) sum += o.at(3 * k + 2);
    person.score = sum / 17;
    // Single-pose MoveNet always answers; a mean keypoint score this low is no person (a
    // grey frame scores ~0.05, a coffee cup 0.18, people in photos 0.4 and more).
    if (person.score >= min_person_score_) people.push_back(person);
  }
  return people;
}

}  // namespace grove::pose
