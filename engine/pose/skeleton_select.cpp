#include "engine/pose/skeleton_select.h"

#include <algorithm>

namespace grove::pose {

std::optional<MainSkeleton> select_main_skeleton(const std::vector<Person>& people, float threshold) {
  std::optional<MainSkeleton> best;
  for (size_t p = 0; p < people.size(); ++p) {
    MainSkeleton s;
    s.index = int(p);
    s.person = people[p];
    s.box = {1e30f, 1e30f, -1e30f, -1e30f};
    for (const Keypoint& k : people[p].kp) {
      s.confidence_sum += k.c;
      if (k.c < threshold) continue;
      ++s.confident_points;
      s.box.x0 = std::min(s.box.x0, k.x), s.box.y0 = std::min(s.box.y0, k.y);
      s.box.x1 = std::max(s.box.x1, k.x), s.box.y1 = std::max(s.box.y1, k.y);
    }
    if (s.confident_points == 0) continue;
    // argmax over (area, confidence sum), lexicographic as the seed's tuple comparison.
    if (!best || s.box.area() > best->box.area() ||
        (s.box.area() == best->box.area() && s.confidence_sum > best->confidence_sum))
      best = s;
  }
  return best;
}

}  // namespace grove::pose
