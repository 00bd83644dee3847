// The annotated debug image: every person's BODY_25 pairs (the main one in colour, others
// grey), its box, the body frame axes, and the angles in degrees beside their joints. Pictures
// smaller than 640 px on the long side come back enlarged to it (legible labels).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "engine/pose/joint_angles.h"
#include "engine/pose/skeleton_select.h"

namespace grove::pose {

cv::Mat draw_debug_image(const cv::Mat& bgr, const std::vector<Person>& people, const MainSkeleton* main,
                         const JointAngles* angles, float threshold);

}  // namespace grove::pose
