// Triangle meshes (STL, OBJ, DAE, anything assimp reads) for mesh geoms.
#pragma once

#include <string>

#include "engine/model/model_error.h"
#include "engine/model/model_spec.h"

namespace grove::model {

// Loads `path`, merges all its meshes into one triangle list (node transforms
// applied), multiplies vertices by `scale`. Binary STL (80-byte header, count, 50 bytes per
// triangle: exactly 84 + 50 n bytes) is read directly with identical vertices merged, whatever
// its header says (many begin with "solid"); other files go through assimp. Throws ModelError at `referenced_by`
// (the element that named the file) when the file is missing, unreadable, or has
// no triangles. COLLADA files keep their own coordinates (the up_axis tag is not
// applied), like every other format: vertices are read as metres in the geom frame.
MeshData load_mesh(const std::string& path, const Vec3& scale, const SourceLocation& referenced_by);

}  // namespace grove::model
