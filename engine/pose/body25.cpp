// BODY_25 names, drawing pairs and the COCO-17 / BlazePose-33 conversions.
#include "engine/pose/body25.h"

#include <algorithm>

namespace grove::pose {

const char* body25_name(int i) {
  static const char* names[kBody25Count] = {
      "Nose",   "Neck",    "RShoulder", "RElbow",  "RWrist",    "LShoulder", "LElbow",    "LWrist",  "MidHip",
      "RHip",   "RKnee",   "RAnkle",    "LHip",    "LKnee",     "LAnkle",    "REye",      "LEye",    "REar",
      "LEar",   "LBigToe", "LSmallToe", "LHeel",   "RBigToe",   "RSmallToe", "RHeel"};
  return i >= 0 && i < kBody25Count ? names[i] : "?";
}

const std::vector<std::pair<int, int>>& body25_pairs() {
  static const std::vector<std::pair<int, int>> pairs = {
      {1, 8},   {1, 2},   {1, 5},   {2, 3},   {3, 4},   {5, 6},   {6, 7},   {8, 9},
      {9, 10},  {10, 11}, {8, 12},  {12, 13}, {13, 14}, {1, 0},   {0, 15},  {15, 17},  // lint: not a body state (keypoint index)
      {0, 16},  {16, 18}, {14, 19}, {19, 20}, {14, 21}, {11, 22}, {22, 23}, {11, 24}};
  return pairs;
}

namespace {
Keypoint midpoint(const Keypoint& a, const Keypoint& b) {
  if (a.c <= 0 || b.c <= 0) return {};
  return {(a.x + b.x) / 2, (a.y + b.y) / 2, std::min(a.c, b.c)};
}
}  // namespace

Person from_coco17(const std::array<Keypoint, 17>& k) {
  Person p;
  const int map[17] = {kNose, kLEye, kREye, kLEar, kREar, kLShoulder, kRShoulder, kLElbow, kRElbow,
                       kLWrist, kRWrist, kLHip, kRHip, kLKnee, kRKnee, kLAnkle, kRAnkle};
  for (int i = 0; i < 17; ++i) p.kp[map[i]] = k[i];
  p.kp[kNeck] = midpoint(p.kp[kLShoulder], p.kp[kRShoulder]);
  p.kp[kMidHip] = midpoint(p.kp[kLHip], p.kp[kRHip]);
  return p;
}

Person from_blazepose33(const std::array<Keypoint, 33>& k) {
  Person p;
  // BlazePose: 0 nose, 2 left eye, 5 right eye, 7/8 ears, 11/12 shoulders, 13/14 elbows,  // lint: not a body state (keypoint index)
  // 15/16 wrists, 23/24 hips, 25/26 knees, 27/28 ankles, 29/30 heels, 31/32 foot index (big toe).
  const std::pair<int, int> map[] = {{0, kNose},       {2, kLEye},       {5, kREye},    {7, kLEar},
                                     {8, kREar},       {11, kLShoulder}, {12, kRShoulder}, {13, kLElbow},  // lint: not a body state (keypoint index)
                                     {14, kRElbow},    {15, kLWrist},    {16, kRWrist}, {23, kLHip},
                                     {24, kRHip},      {25, kLKnee},     {26, kRKnee},  {27, kLAnkle},
                                     {28, kRAnkle},    {29, kLHeel},     {30, kRHeel},  {31, kLBigToe},
                                     {32, kRBigToe}};
  for (const auto& [from, to] : map) p.kp[to] = k[from];
  p.kp[kNeck] = midpoint(p.kp[kLShoulder], p.kp[kRShoulder]);
  p.kp[kMidHip] = midpoint(p.kp[kLHip], p.kp[kRHip]);
  return p;
}

}  // namespace grove::pose
