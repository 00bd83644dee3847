// Mirrored motion clips (issue 16 item 3): the clip reflected through the world's x-z plane.
// Left and right joints swap; roll and yaw joints change sign (the G1's left and right joints
// share their axes, so a reflection negates rotations about x and z and keeps those about y);
// root and keypoint y flip, the root quaternion (w, x, y, z) becomes (w, -x, y, -z), the
// left/right keypoints swap, the command becomes (vx, -vy, -yaw rate) and "left"/"right" swap in
// the descriptions.
#pragma once

#include <string>

#include "engine/robot/motion_clip.h"

namespace grove::robot {

MotionClip mirror_clip(const MotionClip& clip);
// "left" <-> "right" as whole words (also "leftward", "left-hand"...).
std::string swap_left_right(const std::string& text);

}  // namespace grove::robot
