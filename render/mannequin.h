// The studio-style mannequin: a smooth skinned human mesh for the humanoid15 skeleton.
// The asset is made by the project itself (render/mannequin_builder.h) and stored as
// glTF 2.0 under assets/mannequin/; at run time it is read through assimp.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "render/scene.h"

namespace grove::render {

// A required asset is missing or unreadable.
struct AssetError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The 15 bones in SMPL bone order (seed 000 B.1); each is bound to the body of the same name.
const std::vector<std::string>& humanoid15_bones();

struct MannequinMesh {
  std::string path;
  std::vector<float> positions;   // xyz per vertex, bind pose, world frame
  std::vector<float> normals;     // xyz per vertex
  std::vector<float> joints;      // 4 bone indices per vertex (as floats for the shader)
  std::vector<float> weights;     // 4 weights per vertex, summing to 1
  std::vector<unsigned> indices;  // 3 per triangle
  std::vector<std::string> bone_names;
  std::vector<Mat4f> inverse_bind;  // per bone: world -> bone frame at the bind pose
  size_t vertex_count() const { return positions.size() / 3; }
};

// Where the mannequin lives: $GROVE_ASSETS_DIR/mannequin/mannequin.gltf if that variable is
// set, else the source tree's assets/mannequin/mannequin.gltf.
std::string default_mannequin_path();
std::string assets_dir();

// Loads through assimp. Throws AssetError naming the file (and what to run to make it).
MannequinMesh load_mannequin(const std::string& path);

// Maps mesh bones to model bodies by name; empty when some bone has no body (not a humanoid15).
std::vector<int> bind_bones_to_bodies(const MannequinMesh& mesh, const std::vector<Bone>& bodies);

// Linear blend skinning on the CPU (the renderer does the same on the GPU): skinned positions.
std::vector<float> skin_positions(const MannequinMesh& mesh, const std::vector<Mat4f>& bone_world);

}  // namespace grove::render
