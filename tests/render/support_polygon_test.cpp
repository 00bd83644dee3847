// The support polygon's geometry: hull of floor points, inside / outside distances.
#include <gtest/gtest.h>

#include <cmath>

#include "render/support_polygon.h"

using namespace grove::render;
using V = Eigen::Vector2f;

TEST(SupportPolygon, HullDropsInteriorDuplicateAndCollinearPoints) {
  // A 2 x 1 rectangle's corners, its centre, a duplicate corner and an edge midpoint.
  const auto h = convex_hull({V(0, 0), V(2, 0), V(2, 1), V(0, 1), V(1, 0.5f), V(2, 1), V(1, 0)});
  ASSERT_EQ(h.size(), 4u);
  // Counter-clockwise: positive signed area (2 m^2).
  float area = 0;
  for (size_t i = 0; i < h.size(); ++i) area += h[i].x() * h[(i + 1) % h.size()].y() - h[(i + 1) % h.size()].x() * h[i].y();
  EXPECT_NEAR(0.5f * area, 2.0f, 1e-5f);
}

TEST(SupportPolygon, DegenerateInputs) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({V(1, 1), V(1, 1)}).size(), 1u);
  // Points on one line: the segment's two ends.
  const auto seg = convex_hull({V(0, 0), V(1, 1), V(2, 2), V(0.5f, 0.5f)});
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_NEAR((seg[0] - seg[1]).norm(), std::sqrt(8.0f), 1e-5f);
}

TEST(SupportPolygon, DistanceOutside) {
  const auto h = convex_hull({V(0, 0), V(2, 0), V(2, 1), V(0, 1)});
  EXPECT_EQ(distance_outside(h, V(1, 0.5f)), 0.0f);
  EXPECT_EQ(distance_outside(h, V(2, 1)), 0.0f);  // a corner is inside
  EXPECT_NEAR(distance_outside(h, V(3, 0.5f)), 1.0f, 1e-5f);
  EXPECT_NEAR(distance_outside(h, V(-3, -4)), 5.0f, 1e-5f);
  // One foot on its edge: a segment; a point beside it is outside by its distance.
  const auto seg = convex_hull({V(0, 0), V(0, 0.2f)});
  EXPECT_NEAR(distance_outside(seg, V(0.05f, 0.1f)), 0.05f, 1e-5f);
  EXPECT_TRUE(std::isinf(distance_outside({}, V(0, 0))));
}
