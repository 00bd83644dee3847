// Exploration focus: which actuators the planner explores at full noise. A skill's reward
// reads some bodies (reward/program/program_bodies.h); the joints on the chain from the root to
// those bodies are the ones that can change them. The other joints (the legs, for raising
// the arms) only need to keep the character standing, and full noise on them makes a
// sampling planner over PD targets wander off balance: they get `background` x the noise.
// Joints on the chain that swing more than a quarter of the body's mass (the waist, under
// the arms and the head) count as background too: they move the centre of mass.
// When the reward reads the root (the pelvis: locomotion, turning, jumping) or the scan
// could not tell, every actuator gets full noise.
#pragma once

#include <vector>

#include "engine/model/model_spec.h"

namespace grove::plan {

// Per-actuator noise multipliers (1 or background), in actuator order.
// bodies: the body indices the reward reads; all: it reads every body (or it is unknown).
std::vector<double> exploration_focus(const model::ModelSpec& spec, const std::vector<int>& bodies, bool all,
                                      double background);

}  // namespace grove::plan
