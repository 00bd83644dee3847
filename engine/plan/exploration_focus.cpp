#include "engine/plan/exploration_focus.h"

#include <algorithm>

namespace grove::plan {

namespace {
// A joint on the chain that swings more than this share of the body (the waist under the
// arms and the head) moves the centre of mass: it is explored like the background.
constexpr double kHeavyFraction = 0.25;
}  // namespace

std::vector<double> exploration_focus(const model::ModelSpec& spec, const std::vector<int>& bodies, bool all,
                                      double background) {
  std::vector<double> scale(spec.actuators.size(), 1.0);
  const bool reads_root = std::find(bodies.begin(), bodies.end(), 0) != bodies.end();
  if (all || reads_root || spec.bodies.empty()) return scale;
  // Bodies on the chain from the root to each body read.
  std::vector<char> on_chain(spec.bodies.size(), 0);
  for (int b : bodies)
    for (int i = b; i > 0 && i < static_cast<int>(spec.bodies.size()); i = spec.bodies[static_cast<size_t>(i)].parent)
      on_chain[static_cast<size_t>(i)] = 1;
  // The body each joint moves.
  std::vector<int> joint_body(spec.joints.size(), -1);
  for (size_t b = 0; b < spec.bodies.size(); ++b)
    for (int j : spec.bodies[b].joints)
      if (j >= 0 && j < static_cast<int>(joint_body.size())) joint_body[static_cast<size_t>(j)] = static_cast<int>(b);
  // Mass each joint swings: its body and everything below it (children come after parents).
  std::vector<double> subtree(spec.bodies.size(), 0.0);
  for (size_t b = spec.bodies.size(); b-- > 0;) {
    subtree[b] += spec.bodies[b].mass;
    const int p = spec.bodies[b].parent;
    if (p >= 0) subtree[static_cast<size_t>(p)] += subtree[b];
  }
  const double heavy = kHeavyFraction * spec.total_mass();
  for (size_t a = 0; a < spec.actuators.size(); ++a) {
    const int j = spec.actuators[a].joint;
    const int b = j >= 0 && j < static_cast<int>(joint_body.size()) ? joint_body[static_cast<size_t>(j)] : -1;
    if (b < 0 || !on_chain[static_cast<size_t>(b)] || subtree[static_cast<size_t>(b)] > heavy) scale[a] = background;
  }
  return scale;
}

}  // namespace grove::plan
