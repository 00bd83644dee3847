#include "engine/model/mesh_loader.h"

#include <cmath>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <unordered_map>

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
// A binary STL is an 80-byte header, a uint32 triangle count n and 50 bytes per triangle:
// exactly 84 + 50 n bytes. The header is free text and often begins with "solid" (the
// ASCII keyword), so the size, not the first word, tells the two apart.
bool is_binary_stl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  return bytes.size() == 84 + 50 * uint64_t(n);
}

// Reads a binary STL, merging bit-identical vertices (STL stores 3 per triangle) so the
// mesh is connected for collision and smooth normals.
void read_binary_stl(const std::string& bytes, MeshData* out) {
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  struct Key {
    float v[3];
    bool operator==(const Key& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint32_t b[3];
      std::memcpy(b, k.v, sizeof b);
      return (size_t(b[0]) * 73856093u) ^ (size_t(b[1]) * 19349663u) ^ (size_t(b[2]) * 83492791u);
    }
  };
  std::unordered_map<Key, unsigned, Hash> index;
  index.reserve(size_t(n) * 2);
  out->indices.reserve(size_t(n) * 3);
  for (uint32_t t = 0; t < n; ++t) {
    const char* tri = bytes.data() + 84 + size_t(t) * 50 + 12;  // skip the facet normal
    for (int k = 0; k < 3; ++k) {
      Key key;
      std::memcpy(key.v, tri + 12 * k, 12);
      auto [it, fresh] = index.emplace(key, unsigned(out->vertices.size() / 3));
      if (fresh) out->vertices.insert(out->vertices.end(), key.v, key.v + 3);
      out->indices.push_back(it->second);
    }
  }
}

void read_with_assimp(const std::string& path, const SourceLocation& where, MeshData* out) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw ModelError(where, "mesh file '" + path + "' cannot be read: " + importer.GetErrorString());
  collect(scene, scene->mRootNode, aiMatrix4x4(), out, 0);
}

bool has_stl_extension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = char(std::tolower((unsigned char)c));
  return ext == ".stl";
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
  MeshData out;
  out.name = name;
  out.path = path;
  if (has_stl_extension(path) && is_binary_stl(bytes)) {
    read_binary_stl(bytes, &out);
  } else {
    read_with_assimp(path, where, &out);
  }
  if (out.indices.empty()) throw ModelError(where, "mesh file '" + path + "' has no triangles (empty mesh)");
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    out.vertices[i] *= static_cast<float>(scale[i % 3]);
    if (!std::isfinite(out.vertices[i]))
      throw ModelError(where, "mesh file '" + path + "' has non-finite vertex coordinates");
  }
  return out;
}

}  // namespace grove::model
