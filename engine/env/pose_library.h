// A pose library (seed 001 IV.A): image-derived start poses for the walk task, one joint vector
// per image, in the order of a joint map (the seed's 16 logical joints mapped to model joint
// names). `grove pose --library DIR` writes it; WalkEnv reads it and draws one pose per reset.
//
// File (JSON, format "grove.pose_library", version 1):
//   { "format": "grove.pose_library", "version": 1, "model": "walker16",
//     "joint_map": ["right_knee", ...],                 // model joint names, index = pose index t
//     "poses": [ { "source": "photo.png", "detector": "movenet-thunder",
//                  "theta": [16 radians, clamped, model convention],
//                  "theta_raw": [16 radians before clamping],
//                  "present": [16 booleans: the angle came from the image (else 0)] }, ... ] }
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace grove::env {

struct LibraryPose {
  std::string source;
  std::string detector;
  std::vector<double> theta;      // applied (clamped) values, joint_map order
  std::vector<double> theta_raw;  // as measured
  std::vector<bool> present;
};

struct PoseLibrary {
  std::string model;
  std::vector<std::string> joint_map;
  std::vector<LibraryPose> poses;
};

// Malformed file: the message names the file and the key (and the pose index).
struct PoseLibraryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads and validates (lengths equal to the joint map, finite values, at least one pose,
// file at most 16 MB). Throws PoseLibraryError.
PoseLibrary read_pose_library(const std::string& path);
std::string pose_library_json(const PoseLibrary& library);
// Atomic (PATH.tmp then rename): no half-written library. Throws std::runtime_error.
void write_pose_library(const PoseLibrary& library, const std::string& path);

}  // namespace grove::env
