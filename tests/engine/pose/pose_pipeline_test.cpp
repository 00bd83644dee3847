// The pipeline pieces on synthetic keypoints: BODY_25 conversion, main-skeleton selection,
// the body frame and signed angles (invariant to image rotation), omission, retargeting onto
// humanoid15 with clamping, OpenPose JSON and image loading errors.
#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "engine/model/model_loader.h"
#include "engine/pose/image_load.h"
#include "engine/pose/joint_angles.h"
#include "engine/pose/openpose_json.h"
#include "engine/pose/pose_pipeline.h"
#include "engine/pose/retarget.h"
#include "engine/pose/skeleton_select.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = M_PI / 180.0;

// A person built in a body frame (x = viewer's right, y = up, pixels), then rotated by
// `tilt` and placed in the image (y down).
struct Builder {
  Person p;
  double tilt = 0, cx = 300, cy = 300;
  void set(int i, double x, double y, float c = 0.9f) {
    const double ct = std::cos(tilt), st = std::sin(tilt);
    const double rx = x * ct - y * st, ry = x * st + y * ct;
    p.kp[i] = {float(cx + rx), float(cy - ry), c};
  }
};

// Facing the camera: the person's right on the viewer's left (-x).
Person front_person(double tilt, double r_shoulder_abd_deg, double l_shoulder_abd_deg, double l_hip_abd_deg) {
  Builder b;
  b.tilt = tilt;
  b.set(kMidHip, 0, 0);
  b.set(kNeck, 0, 100);
  b.set(kNose, 0, 125);
  b.set(kRShoulder, -30, 100);
  b.set(kLShoulder, 30, 100);
  auto arm = [&](int sh, int el, int wr, double sx, double abd, double side) {
    const double a = abd * kDeg;
    b.set(el, sx + side * 50 * std::sin(a), 100 - 50 * std::cos(a));
    b.set(wr, sx + side * 95 * std::sin(a), 100 - 95 * std::cos(a));
  };
  arm(kRShoulder, kRElbow, kRWrist, -30, r_shoulder_abd_deg, -1);
  arm(kLShoulder, kLElbow, kLWrist, 30, l_shoulder_abd_deg, +1);
  b.set(kRHip, -15, 0);
  b.set(kLHip, 15, 0);
  b.set(kRKnee, -15, -70);
  b.set(kRAnkle, -15, -140);
  const double h = l_hip_abd_deg * kDeg;
  b.set(kLKnee, 15 + 70 * std::sin(h), -70 * std::cos(h));
  b.set(kLAnkle, 15 + 140 * std::sin(h), -140 * std::cos(h));
  return b.p;
}

// Side view facing the viewer's right: right leg flexed forward at the hip and bent at the knee.
Person side_person(double tilt, double hip_deg, double knee_deg, bool with_feet) {
  Builder b;
  b.tilt = tilt;
  b.set(kMidHip, 0, 0);
  b.set(kNeck, 0, 100);
  b.set(kNose, 12, 125);
  b.set(kREar, -4, 122);
  b.set(kRShoulder, 0, 100);
  b.set(kLShoulder, 2, 100);
  b.set(kRElbow, 0, 50);
  b.set(kRWrist, 40, 50);  // elbow flexed 90, forearm forward
  b.set(kRHip, 0, 0);
  b.set(kLHip, 2, 0);
  const double h = hip_deg * kDeg, k = (hip_deg - knee_deg) * kDeg;
  const double kx = 70 * std::sin(h), ky = -70 * std::cos(h);
  b.set(kRKnee, kx, ky);
  const double ax = kx + 70 * std::sin(k), ay = ky - 70 * std::cos(k);
  b.set(kRAnkle, ax, ay);
  if (with_feet) {
    // Foot at right angles to the shin, pointing forward (ankle 0), then 20 deg toes up.
    const double fa = k + (90 + 20) * kDeg;
    b.set(kRBigToe, ax + 25 * std::sin(fa), ay - 25 * std::cos(fa));
    b.set(kRHeel, ax - 6, ay - 3);
  }
  return b.p;
}

TEST(Body25, Coco17GivesNineteenPointsWithMidpoints) {
  std::array<Keypoint, 17> c{};
  for (int i = 0; i < 17; ++i) c[i] = {float(10 * i), float(i), 0.5f + 0.02f * i};
  Person p = from_coco17(c);
  int present = 0;
  for (const Keypoint& k : p.kp) present += k.c > 0;
  EXPECT_EQ(present, 19);
  EXPECT_FLOAT_EQ(p.kp[kLShoulder].x, 50);
  EXPECT_FLOAT_EQ(p.kp[kRShoulder].x, 60);
  EXPECT_FLOAT_EQ(p.kp[kNeck].x, 55);
  EXPECT_FLOAT_EQ(p.kp[kNeck].c, std::min(c[5].c, c[6].c));
  EXPECT_FLOAT_EQ(p.kp[kMidHip].x, 115);
  EXPECT_EQ(p.kp[kLBigToe].c, 0);
}

TEST(SkeletonSelect, LargestBoxWinsThenConfidence) {
  Person small = front_person(0, 10, 10, 0), big = small;
  for (Keypoint& k : big.kp) k.x *= 2, k.y *= 2;
  auto s = select_main_skeleton({small, big, small});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 1);
  Person confident = small;
  confident.kp[kRHeel] = {small.kp[kMidHip].x, small.kp[kMidHip].y, 0.05f};  // below 0.1: adds only to the sum
  s = select_main_skeleton({small, confident});
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 1);
  Person faint;
  for (Keypoint& k : faint.kp) k = {5, 5, 0.05f};
  EXPECT_FALSE(select_main_skeleton({faint}));
  EXPECT_FALSE(select_main_skeleton({}));
}

TEST(JointAngles, FrontViewAbductionIsInvariantToImageRotation) {
  for (double tilt : {0.0, 0.5, -1.2, 2.5}) {
    JointAngles a = compute_joint_angles(front_person(tilt, 90, 40, 25));
    ASSERT_TRUE(a.frame) << a.failure;
    EXPECT_EQ(a.frame->view, "front");
    EXPECT_NEAR(a.radians.at("right_shoulder_abd"), 90 * kDeg, 1e-4) << tilt;
    EXPECT_NEAR(a.radians.at("left_shoulder_abd"), 40 * kDeg, 1e-4) << tilt;
    EXPECT_NEAR(a.radians.at("left_hip_abd"), 25 * kDeg, 1e-4) << tilt;
    EXPECT_NEAR(a.radians.at("right_hip_abd"), 0, 1e-4) << tilt;
    // Straight limbs: no flexion; both elbows measured the same way (no opposite signs).
    EXPECT_NEAR(a.radians.at("right_elbow"), 0, 1e-4);
    EXPECT_NEAR(a.radians.at("left_elbow"), 0, 1e-4);
  }
}

TEST(JointAngles, BackViewKeepsAnatomicalSigns) {
  // Mirror the front person: the viewer now sees the back (the person's left on the left).
  Person p = front_person(0, 70, 20, 0);
  for (Keypoint& k : p.kp) k.x = 600 - k.x;
  JointAngles a = compute_joint_angles(p);
  ASSERT_TRUE(a.frame);
  EXPECT_EQ(a.frame->view, "back");
  EXPECT_NEAR(a.radians.at("right_shoulder_abd"), 70 * kDeg, 1e-4);
  EXPECT_NEAR(a.radians.at("left_shoulder_abd"), 20 * kDeg, 1e-4);
}

TEST(JointAngles, SideViewPitchKneeAnkleBothFacings) {
  for (bool mirror : {false, true})
    for (double tilt : {0.0, 0.7}) {
      Person p = side_person(tilt, 40, 65, true);
      if (mirror)
        for (Keypoint& k : p.kp) k.x = 600 - k.x;
      JointAngles a = compute_joint_angles(p);
      ASSERT_TRUE(a.frame);
      EXPECT_EQ(a.frame->view, "side");
      EXPECT_NEAR(a.radians.at("right_hip_pitch"), 40 * kDeg, 1e-4) << mirror << tilt;
      EXPECT_NEAR(a.radians.at("right_knee"), 65 * kDeg, 1e-4) << mirror << tilt;
      EXPECT_NEAR(a.radians.at("right_ankle"), 20 * kDeg, 1e-4) << mirror << tilt;
      EXPECT_NEAR(a.radians.at("right_elbow"), 90 * kDeg, 1e-4);
    }
}

TEST(JointAngles, MissingPointsOmitAnglesWithoutFallingBackToTheOtherSide) {
  Person p = side_person(0, 30, 30, false);
  // The left big toe is present, the right foot is not: the right ankle must not use it.
  p.kp[kLBigToe] = {p.kp[kRAnkle].x + 20, p.kp[kRAnkle].y, 0.9f};
  p.kp[kLAnkle] = {p.kp[kRAnkle].x, p.kp[kRAnkle].y, 0.9f};
  p.kp[kLKnee] = {p.kp[kRKnee].x, p.kp[kRKnee].y, 0.9f};
  p.kp[kRElbow].c = 0.05f;
  JointAngles a = compute_joint_angles(p);
  EXPECT_FALSE(a.radians.count("right_ankle"));
  EXPECT_TRUE(a.omitted.count("right_ankle"));
  EXPECT_TRUE(a.radians.count("left_ankle"));
  EXPECT_FALSE(a.radians.count("right_elbow"));
  EXPECT_FALSE(a.radians.count("right_shoulder_pitch"));
  EXPECT_TRUE(a.radians.count("right_knee"));
  // No torso: no frame, no angles, a reason.
  p.kp[kNeck].c = 0;
  a = compute_joint_angles(p);
  EXPECT_FALSE(a.frame);
  EXPECT_TRUE(a.radians.empty());
  EXPECT_NE(a.failure.find("torso"), std::string::npos);
}

TEST(Retarget, Humanoid15SignsAndClamping) {
  const model::ModelSpec spec = model::load_model(std::string(GROVE_SOURCE_DIR) + "/models/humanoid15.xml");
  JointAngles a = compute_joint_angles(front_person(0, 90, 40, 80));
  Retarget r = retarget(a, &spec);
  ASSERT_EQ(r.entries.size(), 16u);
  ASSERT_EQ(r.theta.size(), 16u);
  auto get = [&](const std::string& n) {
    for (const RetargetEntry& e : r.entries)
      if (e.logical == n) return e;
    ADD_FAILURE() << n;
    return RetargetEntry{};
  };
  EXPECT_EQ(get("right_shoulder_abd").model_joint, "right_shoulder_x");
  EXPECT_NEAR(get("right_shoulder_abd").model_value, -90 * kDeg, 1e-4);  // right arm out = negative x rotation
  EXPECT_NEAR(get("left_shoulder_abd").model_value, 40 * kDeg, 1e-4);
  const RetargetEntry hip = get("left_hip_abd");
  EXPECT_EQ(hip.model_joint, "left_hip_x");
  EXPECT_NEAR(hip.raw, 80 * kDeg, 1e-4);
  EXPECT_TRUE(hip.was_clamped);
  EXPECT_NEAR(hip.model_value, 45 * kDeg, 1e-4);  // humanoid15 left_hip_x range -30..45
  EXPECT_NEAR(r.theta_raw[13], 80 * kDeg, 1e-4);  // seed order: index 13 = left_hip_abd; lint: not a body state
  EXPECT_NEAR(r.theta[13], 45 * kDeg, 1e-4);  // lint: not a body state
  EXPECT_TRUE(get("right_wrist_pitch").model_joint.empty());  // humanoid15 welds the hands
  EXPECT_EQ(r.mapped, 14);
  Retarget side = retarget(compute_joint_angles(side_person(0, 40, 65, true)), &spec);
  for (const RetargetEntry& e : side.entries) {
    if (e.logical == "right_hip_pitch") {
      EXPECT_NEAR(e.model_value, -40 * kDeg, 1e-4);  // hip_y < 0 = forward
    }
    if (e.logical == "right_knee") {
      EXPECT_NEAR(e.model_value, 65 * kDeg, 1e-4);
    }
    if (e.logical == "right_ankle") {
      EXPECT_NEAR(e.model_value, -20 * kDeg, 1e-4);  // ankle_y > 0 = toes down
    }
  }
}

TEST(OpenPoseJson, ReadsPeopleAndRejectsWrongShapes) {
  std::vector<Person> two = {front_person(0, 30, 30, 0), side_person(0, 10, 10, true)};
  std::vector<Person> back = parse_openpose_json(write_openpose_json(two), "mem.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[1].kp[kRBigToe].x, two[1].kp[kRBigToe].x, 1e-3);
  EXPECT_TRUE(parse_openpose_json("{\"people\": []}", "x").empty());
  auto bad = [](const std::string& text, const std::string& needle) {
    try {
      parse_openpose_json(text, "k.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const KeypointFileError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  bad("{\"people\": [{\"pose_keypoints_2d\": [1, 2, 0.5]}]}", "has 3 numbers");
  bad("{\"people\": [{\"pose_keypoints_2d\": \"x\"}]}", "must be an array");
  bad("{\"people\": {}}", "must be an array");
  bad("{\"persons\": []}", "\"people\"");
  bad("[1, 2]", "\"people\"");
  bad("{\"people\": [{}]}", "no \"pose_keypoints_2d\"");
  auto body = [](int at, const std::string& value) {
    std::string s = "{\"people\": [{\"pose_keypoints_2d\": [";
    for (int i = 0; i < 75; ++i) s += (i ? "," : "") + (i == at ? value : std::string("1"));
    return s + "]}]}";
  };
  EXPECT_EQ(parse_openpose_json(body(-1, ""), "ok.json").size(), 1u);
  bad(body(7, "\"a\""), "[7] is not a number");
  bad(body(5, "1.5"), "confidence of point 1");
  bad("{\"people\": [", "not valid JSON");
}

TEST(ImageLoad, DistinctErrorsForEachBadFile) {
  fs::path d = posetest::temp_dir("img");
  auto kind_of = [](const std::string& path) {
    try {
      load_image(path);
    } catch (const ImageError& e) {
      return e.kind;
    }
    return ImageError::Kind(-1);
  };
  using K = ImageError::Kind;
  EXPECT_EQ(kind_of((d / "nope.png").string()), K::kMissing);
  EXPECT_EQ(kind_of(d.string()), K::kNotAFile);
  posetest::write_file(d / "empty.png", "");
  EXPECT_EQ(kind_of((d / "empty.png").string()), K::kEmpty);
  posetest::write_file(d / "text.png", "this is not an image at all\n");
  EXPECT_EQ(kind_of((d / "text.png").string()), K::kUndecodable);
  cv::Mat img(40, 30, CV_8UC3, cv::Scalar(10, 200, 30));
  std::vector<uint8_t> png, jpg;
  cv::imencode(".png", img, png);
  cv::imencode(".jpg", img, jpg);
  const std::string spng(png.begin(), png.end()), sjpg(jpg.begin(), jpg.end());
  posetest::write_file(d / "ok.png", spng);
  cv::Mat back = load_image((d / "ok.png").string());
  EXPECT_EQ(back.cols, 30);
  EXPECT_EQ(back.rows, 40);
  posetest::write_file(d / "cut.png", spng.substr(0, spng.size() / 2));
  EXPECT_EQ(kind_of((d / "cut.png").string()), K::kTruncated);
  posetest::write_file(d / "cut.jpg", sjpg.substr(0, sjpg.size() * 2 / 3));
  EXPECT_EQ(kind_of((d / "cut.jpg").string()), K::kTruncated);
  posetest::write_file(d / "head.png", spng.substr(0, 12));
  EXPECT_EQ(kind_of((d / "head.png").string()), K::kTruncated);
  // A 20000 x 20000 PNG header: refused before any pixel is decoded.
  std::string huge = spng;
  const uint32_t side = 20000;
  for (int k = 0; k < 4; ++k) huge[16 + k] = char((side >> (24 - 8 * k)) & 0xFF), huge[20 + k] = huge[16 + k];
  posetest::write_file(d / "huge.png", huge);
  EXPECT_EQ(kind_of((d / "huge.png").string()), K::kTooLarge);
}

TEST(PosePipeline, ZeroPeopleIsANoPersonError) {
  cv::Mat img(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  EXPECT_THROW(pose_from_people({}, img, nullptr, {}, "grey.png", "test"), NoPersonError);
  PoseResult r = pose_from_people({front_person(0, 45, 45, 10)}, cv::Mat(), nullptr, {}, "k.json", "openpose-json");
  EXPECT_FALSE(r.debug.empty());  // drawn on a white canvas
  EXPECT_NE(pose_result_json(r).find("\"right_shoulder_abd\""), std::string::npos);
}

}  // namespace
}  // namespace grove::pose
