// OpenPose BODY_25 output decoding: part heatmaps + part affinity fields -> people. The maps
// are the network's [78, h, w] output (25 parts, background, 26 PAFs x (x, y)), already
// resampled to image pixels by the caller or not (scale maps back).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "engine/pose/body25.h"

namespace grove::pose {

struct OpenPoseDecodeOptions {
  float peak_threshold = 0.1f;   // heatmap peaks below are ignored
  float paf_threshold = 0.05f;   // a sample along a limb counts when its PAF projection exceeds this
  float min_sample_fraction = 0.8f;  // of the 10 samples along a candidate limb
  int min_parts = 3;             // people with fewer parts are dropped
  float min_mean_score = 0.2f;   // people whose mean part score is lower are dropped
};

// maps: 78 channels (CV_32F each), all the same size; scale: image pixels per map pixel.
std::vector<Person> decode_openpose_body25(const std::vector<cv::Mat>& maps, double scale_x, double scale_y,
                                           const OpenPoseDecodeOptions& options = {});

// The 26 BODY_25 limbs OpenPose links and their PAF channel pairs (offsets after the 26 heatmaps).
const std::vector<std::pair<int, int>>& openpose_body25_limbs();
const std::vector<std::pair<int, int>>& openpose_body25_paf_channels();

}  // namespace grove::pose
