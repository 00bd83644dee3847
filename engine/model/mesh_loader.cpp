#include "engine/model/mesh_loader.h"

#include <cmath>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "engine/model/xml_util.h"

namespace grove::model {

namespace {
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, MeshData* out, int depth) {
  if (!node || depth > 256) return;
  aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (!mesh) continue;
    unsigned base = static_cast<unsigned>(out->vertices.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      aiVector3D p = m * mesh->mVertices[v];
      out->vertices.push_back(p.x);
      out->vertices.push_back(p.y);
      out->vertices.push_back(p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) continue;
      }
      out->indices.push_back(base + face.mIndices[0]);
      out->indices.push_back(base + face.mIndices[1]);
      out->indices.push_back(base + face.mIndices[2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], m, out, depth + 1);
}
}  // namespace

MeshData load_mesh(const std::string& path, const Vec3& scale, const SourceLocation& where) {
  const std::string name = xml::basename(path);
  if (!xml::file_exists(path)) throw ModelError(where, "mesh file '" + path + "' not found");
  std::string bytes = xml::read_file(path);
  if (bytes.empty()) throw ModelError(where, "mesh file '" + path + "' is empty");
  for (double s : scale)
    if (!std::isfinite(s) || s == 0.0)
      throw ModelError(where, "mesh '" + path + "': scale must be finite and non-zero");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw ModelError(where, "mesh file '" + path + "' cannot be read: " + importer.GetErrorString());
  MeshData out;
  out.name = name;
  out.path = path;
  collect(scene, scene->mRootNode, aiMatrix4x4(), &out, 0);
  if (out.indices.empty()) throw ModelError(where, "mesh file '" + path + "' has no triangles (empty mesh)");
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    out.vertices[i] *= static_cast<float>(scale[i % 3]);
    if (!std::isfinite(out.vertices[i]))
      throw ModelError(where, "mesh file '" + path + "' has non-finite vertex coordinates");
  }
  return out;
}

}  // namespace grove::model
