#include "render/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grove::render {

namespace {

float cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

float segment_distance(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& p) {
  const Eigen::Vector2f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm();
}

}  // namespace

std::vector<Eigen::Vector2f> convex_hull(std::vector<Eigen::Vector2f> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  // Points closer than 0.1 mm are one (contact points of one foot often coincide).
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) { return (a - b).norm() < 1e-4f; }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2f> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-9f) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-9f) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  if (h.size() < 3) return {pts.front(), pts.back()};  // every point on one line
  return h;
}

float distance_outside(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& p) {
  if (hull.empty()) return std::numeric_limits<float>::infinity();
  if (hull.size() == 1) return (hull[0] - p).norm();
  if (hull.size() >= 3) {
    bool inside = true;
    for (size_t i = 0; i < hull.size() && inside; ++i) inside = cross(hull[i], hull[(i + 1) % hull.size()], p) >= 0;
    if (inside) return 0.0f;
  }
  float d = std::numeric_limits<float>::infinity();
  const size_t edges = hull.size() == 2 ? 1 : hull.size();
  for (size_t i = 0; i < edges; ++i) d = std::min(d, segment_distance(hull[i], hull[(i + 1) % hull.size()], p));
  return d;
}

}  // namespace grove::render
