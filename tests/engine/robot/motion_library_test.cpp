// The motion library's sources besides the walker: mirroring, WordNet paraphrases, image poses
// as key-framed clips recorded on the G1 under PD, and humanoid15 retargeting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/project/track_section.h"
#include "engine/robot/clip_mirror.h"
#include "engine/robot/h15_retarget.h"
#include "engine/robot/keyframe_clip.h"
#include "engine/robot/pose_keyframes.h"
#include "engine/robot/wordnet.h"

using namespace grove;
using namespace grove::robot;

namespace {

const std::string kRoot = GROVE_SOURCE_DIR;

struct G1 {
  project::Project p;
  track::TrackConfig track;
  model::ModelSpec spec;
  ResolvedRobot rr;
};

G1 load_track_g1() {
  G1 g;
  g.p = project::load_track_project(kRoot + "/projects/g1_track.toml").project;
  g.spec = load_robot_model(g.p.resolve(g.p.model.path), g.p.robot);
  g.rr = resolve_robot(g.p.robot, g.spec, g.p.sim.physics_hz);
  return g;
}

int joint(const ResolvedRobot& r, const std::string& n) {
  return (int)(std::find(r.joints.begin(), r.joints.end(), n) - r.joints.begin());
}

MotionClip two_frame_clip() {
  MotionClip c;
  c.robot = "g1";
  c.source = "test";
  c.joint_names = {"left_hip_roll_joint", "right_hip_roll_joint", "left_knee_joint", "right_knee_joint", "waist_yaw_joint"};
  c.keypoint_names = {"left_wrist", "right_wrist", "left_ankle", "right_ankle"};
  c.descriptions = {"raise the left arm", "step to the right"};
  c.paraphrases = {"lift the left arm"};
  c.command = {0.3, 0.2, 0.5};
  for (int f = 0; f < 2; ++f) {
    c.root_pos.push_back({1.0 + f, 0.25, 0.8});
    c.root_quat.push_back({0.9, 0.1, 0.2, 0.3});
    c.q.push_back({0.1, -0.05, 0.3 + f, 0.4, 0.2});
    c.qd.push_back({1.0, -2.0, 0.5, 0.6, 0.7});
    c.keypoints.push_back({{{0, 0.2, 1}}, {{0, -0.3, 1}}, {{0, 0.1, 0}}, {{0, -0.1, 0}}});
    c.q_target.push_back({0.15, -0.07, 0.35 + f, 0.45, 0.25});
  }
  c.pd_kp = {100, 101, 150, 151, 300};
  c.pd_kd = {2, 3, 4, 5, 6};
  return c;
}

}  // namespace

TEST(MotionLibrary, MirrorSwapsSidesFlipsRollAndYawAndIsAnInvolution) {
  const MotionClip c = two_frame_clip();
  const MotionClip m = mirror_clip(c);
  EXPECT_EQ(m.source, "test_mirrored");
  // left hip roll <- -(right hip roll); knees swap without a sign; waist yaw flips.
  EXPECT_DOUBLE_EQ(m.q[0][0], 0.05);
  EXPECT_DOUBLE_EQ(m.q[0][1], -0.1);
  EXPECT_DOUBLE_EQ(m.q[1][2], 0.4);
  EXPECT_DOUBLE_EQ(m.q[1][3], 1.3);
  EXPECT_DOUBLE_EQ(m.q[0][4], -0.2);
  EXPECT_DOUBLE_EQ(m.qd[0][0], 2.0);
  // The PD targets mirror like the angles; the gains go with the joint they came from.
  EXPECT_DOUBLE_EQ(m.q_target[0][0], 0.07);
  EXPECT_DOUBLE_EQ(m.q_target[1][3], 1.35);
  EXPECT_DOUBLE_EQ(m.q_target[0][4], -0.25);
  EXPECT_DOUBLE_EQ(m.pd_kp[0], 101);
  EXPECT_DOUBLE_EQ(m.pd_kd[3], 4);
  EXPECT_DOUBLE_EQ(m.root_pos[0][1], -0.25);
  EXPECT_DOUBLE_EQ(m.root_quat[0][1], -0.1);
  EXPECT_DOUBLE_EQ(m.root_quat[0][2], 0.2);
  EXPECT_DOUBLE_EQ(m.keypoints[0][0][1], 0.3);  // left wrist <- mirrored right wrist
  EXPECT_EQ(m.command, (std::vector<double>{0.3, -0.2, -0.5}));
  EXPECT_EQ(m.descriptions[0], "raise the right arm");
  EXPECT_EQ(m.descriptions[1], "step to the left");
  EXPECT_EQ(m.paraphrases[0], "lift the right arm");
  const MotionClip mm = mirror_clip(m);
  EXPECT_EQ(mm.q, c.q);
  EXPECT_EQ(mm.qd, c.qd);
  EXPECT_EQ(mm.q_target, c.q_target);
  EXPECT_EQ(mm.pd_kp, c.pd_kp);
  EXPECT_EQ(mm.root_pos, c.root_pos);
  EXPECT_EQ(mm.descriptions, c.descriptions);
  EXPECT_EQ(swap_left_right("leftward, not bright"), "rightward, not bright");
}

TEST(MotionLibrary, WordNetParaphrasesDifferFromTheTemplate) {
  if (!std::filesystem::exists("/usr/share/wordnet/index.verb")) GTEST_SKIP() << "wordnet-base is not installed";
  WordNet wn;
  const auto syn = wn.synonyms("raise", 'v');
  EXPECT_NE(std::find(syn.begin(), syn.end(), "lift"), syn.end());
  const auto p = wn.paraphrase("raise both arms slowly", 3, 1);
  ASSERT_FALSE(p.empty());
  for (const auto& s : p) EXPECT_NE(s, "raise both arms slowly");
  EXPECT_TRUE(wn.paraphrase("the of and", 3, 0).empty());
  EXPECT_THROW(WordNet("/nonexistent"), std::runtime_error);
}

TEST(MotionLibrary, ImagePoseBecomesAClipTheG1HoldsUnderPd) {
  G1 g = load_track_g1();
  const std::string f = ::testing::TempDir() + "/arms_out.json";
  std::ofstream(f) << R"({"angles": {"left_shoulder_abd": {"rad": 1.3}, "right_shoulder_abd": {"rad": 1.3},
                          "left_knee": {"rad": 0.2}}, "frame": {"view": "front"}})";
  ImagePose ip = read_image_pose(f);
  const std::vector<double> pose = image_pose_targets(ip, g.rr, g.spec, 1.0);
  EXPECT_NEAR(pose[joint(g.rr, "left_shoulder_roll_joint")], 1.3, 1e-9);
  EXPECT_NEAR(pose[joint(g.rr, "right_shoulder_roll_joint")], -1.3, 1e-9);
  const auto d = describe_pose_targets(pose, g.rr, 0);
  ASSERT_GE(d.size(), 3u);
  EXPECT_NE(d[0].find("both arms out to the sides"), std::string::npos) << d[0];
  RobotRig rig(g.spec, g.rr, g.p.sim.solver_iterations);
  const double fps = g.rr.physics_hz / g.rr.policy_every;
  KeyframeResult k = record_keyframe_clip(rig, ramp_hold_return(g.rr.q_bar, pose, 0.5, 0.5, fps), "image_pose", 0.5);
  ASSERT_FALSE(k.fell) << k.why;
  EXPECT_EQ(k.clip.frames(), 1 + 25 + 25 + 25);
  // At the end of the hold the arm is out, the left wrist well above its rest height.
  const int hold_end = 50;
  EXPECT_NEAR(k.clip.q[hold_end][joint(g.rr, "left_shoulder_roll_joint")], 1.3, 0.15);
  EXPECT_GT(k.clip.keypoints[hold_end][0][2], k.clip.keypoints[0][0][2] + 0.08);
  std::ofstream(f) << R"({"angles": {}})";
  EXPECT_THROW(read_image_pose(f), RobotError);
}

TEST(MotionLibrary, Humanoid15RetargetPutsTheG1WristsWhereTheHandsAre) {
  G1 g = load_track_g1();
  // A humanoid15 at rest with its right arm raised sideways (shoulder rotated -90 deg about x).
  const std::string f = ::testing::TempDir() + "/h15_states.csv";
  {
    std::ofstream o(f);
    const char* bodies[] = {"pelvis", "torso", "right_upper_arm", "right_lower_arm", "right_hand", "left_upper_arm",
                            "left_lower_arm", "left_hand", "right_thigh", "right_shin", "right_foot", "left_thigh",
                            "left_shin", "left_foot"};
    o << "# grove states v1\nstep,time";
    for (const char* b : bodies)
      for (const char* k : {"px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"}) o << "," << b << "_" << k;
    o << "\n";
    const double s = std::sqrt(0.5);
    for (int step = 0; step < 3; ++step) {
      o << step << "," << step * 0.1;
      auto body = [&](double x, double y, double z, double qx, double qw) { o << "," << x << "," << y << "," << z << "," << qx << ",0,0," << qw << ",0,0,0,0,0,0"; };
      body(0, 0, 1, 0, 1);
      body(0, 0, 1.1, 0, 1);
      body(0, -0.215, 1.41, -s, s);         // right upper arm rotated -90 deg about x: points to -y
      body(0, -0.515, 1.41, -s, s);
      body(0, -0.775, 1.41, -s, s);
      body(0, 0.215, 1.41, 0, 1);
      body(0, 0.215, 1.11, 0, 1);
      body(0, 0.215, 0.85, 0, 1);
      body(0, -0.09, 0.925, 0, 1);
      body(0, -0.09, 0.515, 0, 1);
      body(0, -0.09, 0.105, 0, 1);
      body(0, 0.09, 0.925, 0, 1);
      body(0, 0.09, 0.515, 0, 1);
      body(0, 0.09, 0.105, 0, 1);
      o << "\n";
    }
  }
  H15Trajectory t = read_states_csv(f);
  RetargetReport rep;
  const auto q = retarget_h15(t, g.rr, g.spec, 50.0, &rep);
  ASSERT_EQ((int)q.size(), rep.frames);
  EXPECT_EQ(rep.frames, 11);  // 0.2 s at 50 Hz
  // Mean over the four limbs (the legs' targets come from straight humanoid15 legs the G1's
  // zero pose only approximates).
  EXPECT_LT(rep.ik_keypoint_m, 0.10) << "mapping alone " << rep.mapped_keypoint_m;
  // The right arm goes out sideways: a large negative shoulder roll; the left stays down.
  EXPECT_LT(q[5][joint(g.rr, "right_shoulder_roll_joint")], -1.2);
  EXPECT_NEAR(q[5][joint(g.rr, "left_shoulder_roll_joint")], 0.0, 0.3);
  std::ofstream(f) << "# grove states v1\nstep,time,pelvis_px\n";
  EXPECT_THROW(read_states_csv(f), RobotError);
}
