// grove pose --library DIR: every image of a folder through the pose pipeline (detect, main
// skeleton, angles, retarget onto the walk model), one library pose per image with a usable
// person (seed 001 IV.A: the reset library of the walk task). Images without a person, without a
// usable torso or that do not decode are skipped with their reason; nothing is invented.
#pragma once

#include <string>
#include <vector>

#include "engine/env/pose_library.h"
#include "engine/model/model_spec.h"
#include "engine/pose/detector.h"
#include "engine/pose/pose_pipeline.h"

namespace grove::pose {

struct LibraryImage {
  std::string path;
  bool used = false;
  std::string reason;  // why it was skipped, or a summary of the pose (angles found)
  int angles_found = 0;
};

struct LibraryBuild {
  env::PoseLibrary library;
  std::vector<LibraryImage> images;  // every file looked at, sorted by name
};

// Image files (.png .jpg .jpeg .bmp) of `dir` (not recursive), sorted. Throws
// std::invalid_argument when dir is not a folder. spec: the walk model (the joint map is its
// joint names of the seed's 16 joints; a model without them is an invalid_argument). min_angles:
// an image must give at least this many of the 16 angles (the rest are 0).
LibraryBuild build_pose_library(const std::string& dir, PoseDetector& detector, const model::ModelSpec& spec,
                                const PoseOptions& options = {}, int min_angles = 4);

}  // namespace grove::pose
