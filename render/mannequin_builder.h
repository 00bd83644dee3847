// Builds the studio mannequin from a humanoid15 model: a smooth implicit body (ellipsoids and
// tapered capsules placed on the skeleton's joints, smoothly joined parent to child), turned
// into a mesh with surface nets, skinned to the 15 bones, written as glTF 2.0 (.gltf + .bin).
// Run by `grove render --build-mannequin [MODEL]`; the result is committed under assets/.
#pragma once

#include <string>

#include "engine/model/model_spec.h"
#include "render/mannequin.h"

namespace grove::render {

struct MannequinBuildOptions {
  float cell = 0.011f;  // grid spacing (m): smaller = smoother and heavier
};

// The bind pose is the model's defined pose (every joint at zero). Throws std::invalid_argument
// when a humanoid15 body is missing.
MannequinMesh build_mannequin(const model::ModelSpec& spec, const MannequinBuildOptions& options = {});

// Writes path (.gltf) and its buffer next to it (same stem, .bin).
void write_gltf(const MannequinMesh& mesh, const std::vector<Bone>& bind_bones, const std::string& path);

}  // namespace grove::render
