// The support polygon: the convex hull of the floor contact points and whether a point (the
// centre of mass projected on the floor) lies inside it. Plain 2-D geometry in the floor plane.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace grove::render {

// Counter-clockwise convex hull (Andrew's monotone chain); duplicate and collinear points
// dropped. 0, 1 or 2 points for degenerate inputs (nothing, one point, points on a line).
std::vector<Eigen::Vector2f> convex_hull(std::vector<Eigen::Vector2f> points);

// Distance from p to the hull's region: 0 inside (or on the edge), else to the nearest edge or
// point; infinity for an empty hull.
float distance_outside(const std::vector<Eigen::Vector2f>& hull, const Eigen::Vector2f& p);

}  // namespace grove::render
