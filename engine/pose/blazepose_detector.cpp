// BlazePose: crop around the MoveNet person, run the landmark model, map back to pixels.
#include "engine/pose/blazepose_detector.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace grove::pose {

namespace {
float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }
constexpr int kInput = 256;
}  // namespace

BlazePoseDetector::BlazePoseDetector(const std::string& variant, const std::string& model_json,
                                     const std::string& movenet_json)
    : variant_(variant), graph_(TfjsGraph::load(model_json)), box_finder_("lightning", movenet_json) {}

std::array<Keypoint, 33> BlazePoseDetector::landmarks(const cv::Mat& crop, float* pose_flag) {
  Letterbox lb;
  NdArray in = letterbox_input(crop, kInput, kInput, true, &lb);
  auto out = graph_.run({{graph_.inputs().at(0).key, in}}, {"ld_3d", "output_poseflag"});
  const NdArray& ld = out.at("ld_3d");
  if (ld.numel() < 33 * 5) throw std::runtime_error(name() + ": ld_3d has " + std::to_string(ld.numel()) + " values");
  std::array<Keypoint, 33> k;
  for (int i = 0; i < 33; ++i)
    k[i] = {float(ld.at(5 * i) / lb.scale), float(ld.at(5 * i + 1) / lb.scale), sigmoid(ld.at(5 * i + 3))};
  if (pose_flag) *pose_flag = out.at("output_poseflag").at(0);
  return k;
}

std::vector<Person> BlazePoseDetector::detect(const cv::Mat& bgr) {
  std::vector<Person> found = box_finder_.detect(bgr);
  if (found.empty()) return {};
  // Square box around the confident MoveNet points, enlarged by 1.4 (limbs reach past them).
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  int n = 0;
  for (const Keypoint& q : found[0].kp)
    if (q.c >= 0.2f) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y), ++n;
  if (n < 4) return {};
  const float cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, side = std::max(x1 - x0, y1 - y0) * 1.4f + 16;
  const int sx = int(std::floor(cx - side / 2)), sy = int(std::floor(cy - side / 2)), s = int(std::ceil(side));
  cv::Mat crop = cv::Mat::zeros(s, s, CV_8UC3);
  cv::Rect src = cv::Rect(sx, sy, s, s) & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (src.area() <= 0) return {};
  bgr(src).copyTo(crop(cv::Rect(src.x - sx, src.y - sy, src.width, src.height)));
  float flag = 0;
  std::array<Keypoint, 33> k = landmarks(crop, &flag);
  for (Keypoint& q : k) q.x += float(sx), q.y += float(sy);
  Person p = from_blazepose33(k);
  p.score = flag;
  if (flag < 0.5f) return {};
  return {p};
}

}  // namespace grove::pose
