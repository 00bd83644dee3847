// OpenPose BODY_25 through OpenCV DNN, for users who have the caffe files
// (pose_deploy.prototxt + pose_iter_584000.caffemodel; none ship here): the network's heatmaps
// and part affinity fields, decoded for several people (openpose_decode.h).
#pragma once

#include <memory>
#include <string>

#include "engine/pose/detector.h"
#include "engine/pose/openpose_decode.h"

namespace grove::pose {

class OpenPoseCaffeDetector : public PoseDetector {
 public:
  // caffemodel may be empty for a network without weights (tests). Throws DetectorUnavailable
  // when a file is missing, std::runtime_error when OpenCV cannot read them.
  OpenPoseCaffeDetector(const std::string& prototxt, const std::string& caffemodel, int input_height = 368,
                        OpenPoseDecodeOptions decode = {});
  ~OpenPoseCaffeDetector() override;
  std::string name() const override { return "openpose-caffe"; }
  std::vector<Person> detect(const cv::Mat& bgr) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::pose
