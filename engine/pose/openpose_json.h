// OpenPose JSON keypoint files ({"people": [{"pose_keypoints_2d": [x, y, c] x 25}, ...]}),
// the format OpenPose writes with --write_json; a detector whose "image" is the file.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/pose/body25.h"

namespace grove::pose {

struct KeypointFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws KeypointFileError naming the file, person and field for wrong shapes (not 75 numbers
// or 54 for the 18-point COCO layout), non-numbers, NaNs or confidences outside [0, 1].
std::vector<Person> parse_openpose_json(const std::string& text, const std::string& name);
std::vector<Person> read_openpose_json(const std::string& path);
// The same format back (pose_keypoints_2d only), for --json and tests.
std::string write_openpose_json(const std::vector<Person>& people);

}  // namespace grove::pose
