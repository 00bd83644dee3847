// A coarse copy of the studio mannequin for interactive frames: vertex clustering on a grid
// (vertices of one cell and one dominant bone merge, triangles that collapse are dropped).
// The silhouette and the skinning stay, at a fraction of the vertices: on a software
// rasteriser the full mesh's geometry is most of a small frame's cost.
#pragma once

#include "render/mannequin.h"

namespace grove::render {

// cell: grid spacing (m). Positions and normals are cluster means; the four bone weights are
// the cluster's strongest, renormalised. Throws std::invalid_argument for cell <= 0.
MannequinMesh simplified_mannequin(const MannequinMesh& mesh, float cell);

}  // namespace grove::render
