// The photo as the instruction source (task.pose_image): the photo -> detector -> main person ->
// angles -> retarget onto the project's model -> the "hold this pose" reward program
// (engine/pose/pose_reward.h). Used by setup_reward in place of an author.
#pragma once

#include <string>

#include "engine/project/project_file.h"

namespace grove::model { struct ModelSpec; }

namespace grove::project {

struct PoseSource {
  std::string source;      // the reward program
  std::string provenance;  // photo, detector, person, angles used
};

// Throws ProjectError (task.pose_image named: a missing, undecodable or too large image, nobody
// in it, no angle that maps) or ResourceUnavailable (the detector's model files missing).
PoseSource pose_reward_source(const Project& project, const model::ModelSpec& spec);

}  // namespace grove::project
