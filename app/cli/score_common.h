// Helpers shared by the scoring commands (score, models, eval, rate, bench score).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/library_errors.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_error.h"
#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"
#include "engine/reward/score/model_store.h"
#include "render/gl_context.h"
#include "render/mannequin.h"

namespace grove::cli::score_cli {

// A model file path, or the name of a model shipped in models/ ("humanoid15").
inline std::string model_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::exists(name_or_path)) return name_or_path;
  for (const std::string& cand : {std::string(GROVE_SOURCE_DIR) + "/models/" + name_or_path + ".xml",
                                  std::string(GROVE_SOURCE_DIR) + "/models/" + name_or_path + ".urdf",
                                  std::string(GROVE_SOURCE_DIR) + "/models/" + name_or_path})
    if (fs::exists(cand)) return cand;
  throw CliError(kBadInput, "no model '" + name_or_path + "' (a file path or a name in models/)");
}

// Body states of a pose file (engine/model/pose_file.h) by forward kinematics.
inline std::vector<float> pose_states(const model::ModelSpec& spec, const std::string& path) {
  const model::Pose p = model::load_pose(path, spec);
  return model::forward_kinematics(spec, p.dofs, p.root_pos, p.root_quat);
}

// Library errors to exit codes: app/cli/library_errors.h.
using cli::guarded;

}  // namespace grove::cli::score_cli
