// Loading a model file (MJCF or URDF, decided by the root element) into a validated ModelSpec.
//
//   ModelSpec spec = load_model("models/humanoid15.xml");
//
// Every failure throws ModelError ("file:line: element: message"). Unsupported
// features that would change the physics are reported in ModelSpec::warnings
// (or thrown, with LoadOptions::strict). Nothing here aborts the process.
#pragma once

#include <string>
#include <vector>

#include "engine/model/model_error.h"
#include "engine/model/model_spec.h"

namespace grove::model {

struct LoadOptions {
  bool strict = false;                    // warnings become ModelErrors
  std::vector<std::string> search_paths;  // for package:// and relative mesh paths (after the model's dir)
  // URDF only: give the root link a free joint (a floating base) when it has none.
  // Off by default: a URDF's root link is welded to the world unless the file has a
  // floating joint from a "world" link.
  bool urdf_floating_base = false;
  int max_body_depth = 1000;              // deeper body nesting is an error
};

ModelSpec load_model(const std::string& path, const LoadOptions& options = {});
// `virtual_name` stands in for the file name in messages; relative mesh and include
// paths resolve against its directory (and the search paths).
ModelSpec load_model_from_string(const std::string& text, const std::string& virtual_name,
                                 const LoadOptions& options = {});

}  // namespace grove::model
