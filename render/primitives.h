// Unit meshes for the geom primitives (CPU side, no GL). Interleaved position + normal.
#pragma once

#include <vector>

namespace grove::render {

struct CpuMesh {
  std::vector<float> vertices;  // px py pz nx ny nz
  std::vector<unsigned> indices;
};

CpuMesh unit_sphere(int slices = 24, int stacks = 16);
// Unit sphere split at the equator (z = +-1e-4) with a wall between: the vertex shader moves
// each half by +-half_length (see shaders_common.h, uCapsule).
CpuMesh unit_capsule(int slices = 24, int stacks = 16);
CpuMesh unit_cylinder(int slices = 24);  // radius 1, z in [-1, 1], capped
CpuMesh unit_box();                      // [-1, 1]^3
CpuMesh unit_cone(int slices = 16);      // base radius 1 at z = 0, apex at z = 1, capped
CpuMesh unit_quad();                     // [0, 1]^2 at z = 0, normal +z
// Smooth per-vertex normals for an indexed triangle soup (xyz per vertex).
CpuMesh mesh_with_normals(const std::vector<float>& xyz, const std::vector<unsigned>& indices);

}  // namespace grove::render
