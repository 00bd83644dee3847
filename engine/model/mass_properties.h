// Mass and inertia of geoms (MuJoCo semantics) and their combination into a body.
#pragma once

#include <array>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/model/spatial.h"

namespace grove::model {

struct MassProps {
  double mass = 0.0;
  Vec3 com{0, 0, 0};   // in the body frame
  Mat3 inertia{};      // about com, body-frame axes, row-major
};

// Volume of a geom's shape (0 for planes). Meshes need `mesh`.
double geom_volume(const GeomSpec& g, const MeshData* mesh);
// Mass properties of one geom in its body frame: mass = geom.mass when >= 0, else
// density * volume; inertia of the solid shape (MuJoCo's formulas: capsule =
// cylinder + two hemispheres; meshes by the divergence theorem, as solids).
MassProps geom_mass_props(const GeomSpec& g, const MeshData* mesh);
// Sum of several parts, combined with the parallel axis theorem.
MassProps combine(const std::vector<MassProps>& parts);
// Inertia of a MassProps about its com, rotated: R I R^T.
Mat3 rotate_inertia(const Mat3& inertia, const Quat& q);
// Stores a MassProps into a BodySpec (mass, com, inertia Ixx Iyy Izz Ixy Ixz Iyz).
void store(const MassProps& mp, BodySpec* body);
// The 3x3 tensor from a BodySpec's 6 values.
Mat3 inertia_matrix(const std::array<double, 6>& i6);

}  // namespace grove::model
