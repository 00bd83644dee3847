#include "render/mannequin.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdlib>
#include <filesystem>

namespace grove::render {

const std::vector<std::string>& humanoid15_bones() {
  static const std::vector<std::string> names{
      "pelvis",     "torso",     "head",      "right_upper_arm", "right_lower_arm",
      "right_hand", "left_upper_arm", "left_lower_arm", "left_hand", "right_thigh",
      "right_shin", "right_foot", "left_thigh", "left_shin",     "left_foot"};
  return names;
}

std::string assets_dir() {
  const char* env = std::getenv("GROVE_ASSETS_DIR");
  if (env && *env) return env;
  return std::string(GROVE_SOURCE_DIR) + "/assets";
}

std::string default_mannequin_path() { return assets_dir() + "/mannequin/mannequin.gltf"; }

MannequinMesh load_mannequin(const std::string& path) {
  const std::string remedy = " (regenerate it with `grove render --build-mannequin`)";
  if (!std::filesystem::exists(path)) throw AssetError("mannequin asset not found: " + path + remedy);
  Assimp::Importer importer;
  const aiScene* sc = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_LimitBoneWeights);
  if (!sc || !sc->mRootNode || sc->mNumMeshes == 0)
    throw AssetError("cannot read mannequin asset " + path + ": " + importer.GetErrorString() + remedy);
  const aiMesh* am = sc->mMeshes[0];
  if (!am->HasNormals() || am->mNumBones == 0)
    throw AssetError("mannequin asset " + path + " has no normals or no bones" + remedy);
  MannequinMesh m;
  m.path = path;
  const unsigned nv = am->mNumVertices;
  m.positions.resize(size_t(nv) * 3);
  m.normals.resize(size_t(nv) * 3);
  for (unsigned v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) {
      m.positions[3 * v + k] = am->mVertices[v][k];
      m.normals[3 * v + k] = am->mNormals[v][k];
    }
  for (unsigned f = 0; f < am->mNumFaces; ++f)
    if (am->mFaces[f].mNumIndices == 3)
      for (int k = 0; k < 3; ++k) m.indices.push_back(am->mFaces[f].mIndices[k]);
  m.joints.assign(size_t(nv) * 4, 0.0f);
  m.weights.assign(size_t(nv) * 4, 0.0f);
  std::vector<int> used(nv, 0);
  for (unsigned b = 0; b < am->mNumBones; ++b) {
    const aiBone* bone = am->mBones[b];
    m.bone_names.push_back(bone->mName.C_Str());
    Mat4f off;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) off(r, c) = bone->mOffsetMatrix[r][c];
    m.inverse_bind.push_back(off);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      unsigned v = bone->mWeights[w].mVertexId;
      if (v >= nv || used[v] >= 4) continue;
      m.joints[4 * v + used[v]] = float(b);
      m.weights[4 * v + used[v]] = bone->mWeights[w].mWeight;
      ++used[v];
    }
  }
  for (unsigned v = 0; v < nv; ++v) {
    float s = 0;
    for (int k = 0; k < 4; ++k) s += m.weights[4 * v + k];
    if (s <= 0) throw AssetError("mannequin asset " + path + ": vertex " + std::to_string(v) + " has no bone weight");
    for (int k = 0; k < 4; ++k) m.weights[4 * v + k] /= s;
  }
  return m;
}

std::vector<int> bind_bones_to_bodies(const MannequinMesh& mesh, const std::vector<Bone>& bodies) {
  std::vector<int> map;
  for (const auto& name : mesh.bone_names) {
    int found = -1;
    for (size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == name) found = int(i);
    if (found < 0) return {};
    map.push_back(found);
  }
  return map;
}

std::vector<float> skin_positions(const MannequinMesh& m, const std::vector<Mat4f>& bone_world) {
  std::vector<Mat4f> skin(m.bone_names.size());
  for (size_t b = 0; b < skin.size(); ++b) skin[b] = bone_world[b] * m.inverse_bind[b];
  std::vector<float> out(m.positions.size());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    Eigen::Vector4f p(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1.0f);
    Eigen::Vector4f acc = Eigen::Vector4f::Zero();
    for (int k = 0; k < 4; ++k) acc += m.weights[4 * v + k] * (skin[size_t(m.joints[4 * v + k])] * p);
    for (int k = 0; k < 3; ++k) out[3 * v + k] = acc[k];
  }
  return out;
}

}  // namespace grove::render
