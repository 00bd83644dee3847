// URDF -> ModelSpec.
//
// Links become bodies, the root link first, then parents-first (depth-first in joint
// document order). A joint becomes a JointSpec on its child body, anchored at the child
// link origin (the joint frame), axis in that frame:
//   revolute -> hinge (limited, <limit lower upper> required), continuous -> hinge
//   (unlimited), prismatic -> slide (limited), fixed -> no joint (welded),
//   floating -> free (only where the parent is the world), planar -> warning, welded.
// <origin xyz rpy> uses fixed-axis roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)).
// <dynamics damping> -> damping; friction and <mimic> give warnings.
// A root link called "world" without inertia or geometry stands for the world: its
// children become root bodies (so a "floating" joint from it gives a free root).
// LoadOptions::urdf_floating_base adds a free joint to a root link that has none.
//
// Geometry: <collision> -> colliding geoms; <visual> -> visual_only geoms (contype and
// conaffinity 0, rgba from the material). box size (full lengths) -> half sizes,
// cylinder (along local z, like MJCF) radius/length -> {r, length/2}, sphere, mesh
// (filename, scale). Mesh paths: package://PKG/rest tries, in order, DIR/../rest,
// DIR/rest, and for every search path S: S/PKG/rest, S/rest (DIR = the URDF's
// directory); relative paths try DIR/path then S/path; file:// is stripped.
//
// Inertia comes only from <inertial> (URDF semantics); a moving body without mass (its own and
// its lumped links' together) fails validation, naming the link.
//
// Actuators: every revolute, continuous or prismatic joint whose <limit effort> is > 0
// gets one actuator named after the joint: gear 1, ctrl range [-effort, effort] (a
// torque/force in Torque mode), force_limit = effort, and DEFAULT PD GAINS
// kp = kUrdfKpPerEffort * effort, kd = kUrdfKdPerKp * kp (so a 1 rad error saturates).
#pragma once

#include <string>

#include "engine/model/model_loader.h"

namespace tinyxml2 { class XMLDocument; }

namespace grove::model {

inline constexpr double kUrdfKpPerEffort = 1.0;
inline constexpr double kUrdfKdPerKp = 0.1;

ModelSpec import_urdf(const tinyxml2::XMLDocument& doc, const std::string& file, const LoadOptions& options);

}  // namespace grove::model
