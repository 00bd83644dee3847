// BODY_25: OpenPose's 25-point body layout, the keypoint set every detector returns.
// Absent points have confidence 0. Coordinates are image pixels (x right, y down).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace grove::pose {

enum Body25 : int {
  kNose = 0, kNeck, kRShoulder, kRElbow, kRWrist, kLShoulder, kLElbow, kLWrist, kMidHip,
  kRHip, kRKnee, kRAnkle, kLHip, kLKnee, kLAnkle, kREye, kLEye, kREar, kLEar,
  kLBigToe, kLSmallToe, kLHeel, kRBigToe, kRSmallToe, kRHeel,
  kBody25Count
};

struct Keypoint {
  float x = 0, y = 0, c = 0;
};

struct Person {
  std::array<Keypoint, kBody25Count> kp{};
  float score = 0;  // the detector's person score (0 when it has none)
};

const char* body25_name(int index);
// The limb pairs OpenPose draws for BODY_25 (24 pairs).
const std::vector<std::pair<int, int>>& body25_pairs();

// COCO-17 (MoveNet order: nose, eyes, ears, shoulders, elbows, wrists, hips, knees, ankles;
// left before right) -> BODY_25: 17 points plus Neck and MidHip as midpoints with the smaller
// of the two confidences; toes and heels absent.
Person from_coco17(const std::array<Keypoint, 17>& coco);
// BlazePose-33 -> BODY_25: 21 points plus Neck and MidHip; small toes absent.
Person from_blazepose33(const std::array<Keypoint, 33>& bp);

}  // namespace grove::pose
