// Main-skeleton selection (seed 001 Task 1.3.1): per person, the box over keypoints with
// confidence >= threshold; the largest box area wins, the confidence sum breaks ties.
#pragma once

#include <optional>
#include <vector>

#include "engine/pose/body25.h"

namespace grove::pose {

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float area() const { return (x1 - x0) * (y1 - y0); }
};

struct MainSkeleton {
  int index = -1;           // into the detector's people
  Person person;
  Box box;
  float confidence_sum = 0;  // over all 25 points (the seed's C_p)
  int confident_points = 0;
};

// nullopt when nobody has a point at or above the threshold.
std::optional<MainSkeleton> select_main_skeleton(const std::vector<Person>& people, float threshold = 0.1f);

}  // namespace grove::pose
