#include <cmath>
#include <sstream>

#include "engine/sim/world.h"

namespace grove::sim {

std::string check_world_options(const WorldOptions& o) {
  if (o.solver_iterations < 1 || o.solver_iterations > 1000)
    return "solver_iterations = " + std::to_string(o.solver_iterations) + ": must be in [1, 1000]";
  if (!std::isfinite(o.divergence_bound) || o.divergence_bound <= 0) {
    std::ostringstream s;
    s << "divergence_bound = " << o.divergence_bound << ": must be a finite number > 0";
    return s.str();
  }
  return {};
}

}  // namespace grove::sim
