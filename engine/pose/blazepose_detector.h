// BlazePose (lite/full/heavy, 33 landmarks incl. heels and big toes) over TfjsGraph. It needs
// a person crop: a MoveNet lightning pass gives the box (confident keypoints, enlarged, square).
#pragma once

#include <memory>
#include <string>

#include "engine/pose/movenet_detector.h"

namespace grove::pose {

class BlazePoseDetector : public PoseDetector {
 public:
  BlazePoseDetector(const std::string& variant, const std::string& model_json, const std::string& movenet_json);
  std::string name() const override { return "blazepose-" + variant_; }
  std::vector<Person> detect(const cv::Mat& bgr) override;
  // The landmark pass alone on a square crop already at the model's size (tests, bench).
  std::array<Keypoint, 33> landmarks(const cv::Mat& crop_bgr, float* pose_flag);

 private:
  std::string variant_;
  TfjsGraph graph_;
  MoveNetDetector box_finder_;
};

}  // namespace grove::pose
