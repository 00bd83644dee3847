// The seed's get_initial_pose (Task 1): load -> detect -> main skeleton -> angles -> retarget,
// returned as one PoseResult (seed 001 Task 1.E.1), with a JSON form for `grove pose --json`.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/pose/detector.h"
#include "engine/pose/joint_angles.h"
#include "engine/pose/retarget.h"
#include "engine/pose/skeleton_select.h"

namespace grove::pose {

// Nobody usable in the picture (0 people, or no point above the threshold).
struct NoPersonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PoseOptions {
  float select_threshold = 0.1f;  // main-skeleton box (the seed's c >= 0.1)
  float angle_threshold = 0.2f;   // an angle needs all its points at or above this
  bool draw = true;
};

struct PoseResult {
  std::string source;            // image or keypoint file
  std::string detector;
  int width = 0, height = 0;     // image size (0 for keypoint files without an image)
  std::vector<Person> people;
  MainSkeleton main;
  JointAngles angles;
  Retarget retarget;
  cv::Mat debug;                 // annotated image (empty when !draw)
};

// Runs the detector on an already loaded image.
PoseResult estimate_pose(const cv::Mat& bgr, PoseDetector& detector, const model::ModelSpec* spec,
                         const PoseOptions& options = {}, const std::string& source = "image");
// From detected (or read) people; bgr may be empty (the debug image is then a white canvas).
PoseResult pose_from_people(std::vector<Person> people, const cv::Mat& bgr, const model::ModelSpec* spec,
                            const PoseOptions& options, const std::string& source, const std::string& detector);

std::string pose_result_json(const PoseResult& r);
// The text report of test_module1.py: person, box, confidence sum, angles (rad, deg), vector.
std::string pose_result_text(const PoseResult& r);

}  // namespace grove::pose
