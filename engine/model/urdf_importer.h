// URDF -> ModelSpec.
//
// Links become bodies (root link first, then parents-first in joint order), joints
// become a JointSpec on the child body: revolute/continuous -> hinge (continuous
// unlimited), prismatic -> slide, fixed -> no joint (welded), floating -> free
// (root link only). <origin xyz rpy> (fixed-axis roll-pitch-yaw), <axis>,
// <limit lower upper effort velocity>, <dynamics damping>. <collision> geoms collide;
// <visual> geoms that are not also collision geoms are visual_only. Box, cylinder
// (along local z, like MJCF), sphere, mesh (scale; package:// and relative paths
// resolved against the URDF's directory, then LoadOptions::search_paths, where
// package://NAME/rest tries SEARCH/NAME/rest and SEARCH/rest).
//
// Inertia comes only from <inertial> (a link without it has no mass). A non-fixed
// URDF joint whose link tree moves needs mass > 0 (validation).
//
// Actuators: every revolute, continuous or prismatic joint with effort > 0 gets an
// actuator: gear 1, ctrl range [-effort, effort] (torque mode), force_limit = effort,
// and the DEFAULT PD GAINS kp = 10 * effort [per rad or m], kd = 0.1 * kp^0.5 ... see
// kDefaultUrdf* below (documented, deterministic).
#pragma once

#include <string>

#include "engine/model/model_loader.h"

namespace tinyxml2 { class XMLDocument; }

namespace grove::model {

// Default PD gains of URDF actuators: kp = kUrdfKpPerEffort * effort, kd = kUrdfKdPerKp * kp.
inline constexpr double kUrdfKpPerEffort = 1.0;
inline constexpr double kUrdfKdPerKp = 0.1;

ModelSpec import_urdf(const tinyxml2::XMLDocument& doc, const std::string& file, const LoadOptions& options);

}  // namespace grove::model
