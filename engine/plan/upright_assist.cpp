#include "engine/plan/upright_assist.h"

namespace grove::plan {

double apply_upright_assist(sim::World& world, const UprightAssistConfig& c) {
  if (!c.enabled) return 0.0;
  return sim::apply_upright_assist(world, c.body, c.gains);
}

}  // namespace grove::plan
