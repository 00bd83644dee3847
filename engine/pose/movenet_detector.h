// MoveNet single-pose (lightning 192, thunder 256) and multipose detectors over TfjsGraph.
#pragma once

#include <memory>
#include <string>

#include "engine/pose/detector.h"
#include "engine/pose/tfjs_graph.h"

namespace grove::pose {

// Letterboxing: the image is padded (black, bottom/right) to the model's aspect and resized.
struct Letterbox {
  double scale = 1;  // model pixels per image pixel
  int width = 0, height = 0;  // model input size
};
// RGB int32 NHWC [1, h, w, 3] of the letterboxed image.
NdArray letterbox_input(const cv::Mat& bgr, int width, int height, bool as_float01, Letterbox* box);

class MoveNetDetector : public PoseDetector {
 public:
  // variant: "lightning" | "thunder" | "multipose"; model_json: its graph file.
  MoveNetDetector(const std::string& variant, const std::string& model_json, float min_person_score = 0.25f);
  std::string name() const override { return "movenet-" + variant_; }
  std::vector<Person> detect(const cv::Mat& bgr) override;
  const TfjsGraph& graph() const { return graph_; }

 private:
  std::string variant_;
  TfjsGraph graph_;
  int size_ = 192;
  float min_person_score_;
};

}  // namespace grove::pose
