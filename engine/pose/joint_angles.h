// Body-centric joint angles (seed 001 Task 1.3.2-3). The frame: up = unit(Neck - MidHip),
// lateral = (-up_y, up_x); limb vectors are projected once onto (lateral, up), then signed
// angles theta(a, b) = atan2(a x b, a . b).
//
// Signs are anatomical, not the image's (the seed's depend on which way the person faces):
// flexion (knee, elbow: the magnitude of the bend), hip/shoulder pitch > 0 = limb forward,
// ankle > 0 = toes up (dorsiflexion), abduction > 0 = limb away from the midline. "Forward" is
// the facing direction estimated from the head (nose ahead of the ears) or the feet (toes
// ahead of the heels); the person's left from the shoulders and hips.
// An angle is left out when any of its points is below the confidence threshold.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/pose/body25.h"

namespace grove::pose {

struct BodyFrame {
  float origin_x = 0, origin_y = 0;  // MidHip
  float up_x = 0, up_y = -1;         // image coordinates (y down)
  float lat_x = 1, lat_y = 0;
  float torso_length = 0;            // pixels
  int facing = 1;    // +1: the person faces +lateral, -1: -lateral (pitch sign)
  int left_side = 1; // +1: the person's left is toward +lateral (camera sees the front)
  // |shoulder width along lateral| / torso length: ~0.6-0.8 front or back view, ~0 side view.
  float frontalness = 0;
  std::string view;  // "front", "back", "side" (from frontalness and left_side)
};

struct JointAngles {
  std::optional<BodyFrame> frame;   // empty when the torso is not usable
  std::string failure;              // why there is no frame
  std::map<std::string, double> radians;  // only the angles whose points are confident
  std::map<std::string, std::string> omitted;  // angle -> reason
};

JointAngles compute_joint_angles(const Person& person, float threshold = 0.2f);

// Every angle name compute_joint_angles can produce, in the seed's retarget order.
const std::vector<std::string>& seed_joint_order();

}  // namespace grove::pose
