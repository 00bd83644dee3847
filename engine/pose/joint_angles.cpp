// compute_joint_angles: the body frame, the facing estimate and the 16 seed angles.
#include "engine/pose/joint_angles.h"

#include <cmath>

namespace grove::pose {

namespace {

struct V2 {
  double x = 0, y = 0;
};
V2 sub(const Keypoint& a, const Keypoint& b) { return {double(a.x) - b.x, double(a.y) - b.y}; }
double signed_angle(V2 a, V2 b) { return std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y); }
int sign_of(double v) { return v < 0 ? -1 : 1; }

}  // namespace

const std::vector<std::string>& seed_joint_order() {
  static const std::vector<std::string> order = {
      "right_knee",          "left_knee",          "right_hip_pitch",  "left_hip_pitch",
      "right_ankle",         "left_ankle",         "right_shoulder_pitch", "left_shoulder_pitch",
      "right_elbow",         "left_elbow",         "right_wrist_pitch", "left_wrist_pitch",
      "right_hip_abd",       "left_hip_abd",       "right_shoulder_abd", "left_shoulder_abd"};
  return order;
}

JointAngles compute_joint_angles(const Person& p, float thr) {
  JointAngles out;
  const auto& k = p.kp;
  auto ok = [&](int i) { return k[i].c >= thr; };
  if (!ok(kNeck) || !ok(kMidHip)) {
    out.failure = std::string("torso not confident (Neck ") + std::to_string(k[kNeck].c) + ", MidHip " +
                  std::to_string(k[kMidHip].c) + ", threshold " + std::to_string(thr) + ")";
    return out;
  }
  V2 t = sub(k[kNeck], k[kMidHip]);
  const double len = std::hypot(t.x, t.y);
  if (len < 1e-3) {
    out.failure = "Neck and MidHip coincide (torso length " + std::to_string(len) + " px)";
    return out;
  }
  BodyFrame f;
  f.origin_x = k[kMidHip].x, f.origin_y = k[kMidHip].y;
  f.up_x = float(t.x / len), f.up_y = float(t.y / len);
  f.lat_x = -f.up_y, f.lat_y = f.up_x;
  f.torso_length = float(len);
  // Project once into (lateral, up): the only projection of each limb vector.
  auto local = [&](V2 v) { return V2{v.x * f.lat_x + v.y * f.lat_y, v.x * f.up_x + v.y * f.up_y}; };
  auto lat_of = [&](int a, int b) { return local(sub(k[a], k[b])).x; };

  // The person's left: where the left shoulder/hip lie relative to the right ones.
  double lr = 0;
  if (ok(kLShoulder) && ok(kRShoulder)) lr += lat_of(kLShoulder, kRShoulder);
  if (ok(kLHip) && ok(kRHip)) lr += lat_of(kLHip, kRHip);
  f.left_side = sign_of(lr);
  if (ok(kLShoulder) && ok(kRShoulder)) f.frontalness = float(std::fabs(lat_of(kLShoulder, kRShoulder)) / len);
  // Facing: nose ahead of the ears, toes ahead of the heels, nose ahead of the neck.
  double vote = 0;
  for (int ear : {kLEar, kREar})
    if (ok(kNose) && ok(ear)) vote += lat_of(kNose, ear);
  for (auto [toe, heel] : {std::pair<int, int>{kLBigToe, kLHeel}, {kRBigToe, kRHeel}})
    if (ok(toe) && ok(heel)) vote += lat_of(toe, heel);
  if (vote == 0 && ok(kNose)) vote = lat_of(kNose, kNeck);
  f.facing = sign_of(vote);
  f.view = f.frontalness > 0.35f ? (f.left_side > 0 ? "front" : "back") : "side";
  out.frame = f;

  const V2 down{0, -1};
  auto add = [&](const std::string& name, std::initializer_list<int> pts, auto fn) {
    for (int i : pts)
      if (!ok(i)) {
        out.omitted[name] = std::string(body25_name(i)) + " below confidence " + std::to_string(thr);
        return;
      }
    out.radians[name] = fn();
  };
  struct Side {
    const char* n;
    int hip, knee, ankle, big_toe, small_toe, shoulder, elbow, wrist, away;
  };
  const Side sides[2] = {{"right", kRHip, kRKnee, kRAnkle, kRBigToe, kRSmallToe, kRShoulder, kRElbow, kRWrist, -f.left_side},
                         {"left", kLHip, kLKnee, kLAnkle, kLBigToe, kLSmallToe, kLShoulder, kLElbow, kLWrist, f.left_side}};
  const double s = f.facing;
  for (const Side& d : sides) {
    const std::string n = d.n;
    auto vec = [&](int a, int b) { return local(sub(k[b], k[a])); };  // a -> b
    add(n + "_knee", {d.hip, d.knee, d.ankle}, [&] { return std::fabs(signed_angle(vec(d.hip, d.knee), vec(d.knee, d.ankle))); });
    add(n + "_hip_pitch", {d.hip, d.knee}, [&] { return s * signed_angle(down, vec(d.hip, d.knee)); });
    // Foot direction: ankle -> big toe, else small toe; never the heel (it points backwards)
    // and never the other foot.
    const int toe = ok(d.big_toe) ? d.big_toe : ok(d.small_toe) ? d.small_toe : -1;
    if (toe < 0) {
      out.omitted[n + "_ankle"] = "no confident toe point";
    } else {
      add(n + "_ankle", {d.knee, d.ankle}, [&] {
        double a = s * signed_angle(vec(d.knee, d.ankle), vec(d.ankle, toe)) - M_PI / 2;
        return std::remainder(a, 2 * M_PI);
      });
    }
    add(n + "_shoulder_pitch", {d.shoulder, d.elbow}, [&] { return s * signed_angle(down, vec(d.shoulder, d.elbow)); });
    add(n + "_elbow", {d.shoulder, d.elbow, d.wrist},
        [&] { return std::fabs(signed_angle(vec(d.shoulder, d.elbow), vec(d.elbow, d.wrist))); });
    add(n + "_wrist_pitch", {d.elbow, d.wrist}, [&] { return s * signed_angle(down, vec(d.elbow, d.wrist)); });
    // Abduction: atan2(lateral away from the midline, downward) of the limb vector.
    add(n + "_hip_abd", {d.hip, d.knee}, [&] {
      V2 v = vec(d.hip, d.knee);
      return std::atan2(d.away * v.x, -v.y);
    });
    add(n + "_shoulder_abd", {d.shoulder, d.elbow}, [&] {
      V2 v = vec(d.shoulder, d.elbow);
      return std::atan2(d.away * v.x, -v.y);
    });
  }
  return out;
}

}  // namespace grove::pose
