// Real photographs shipped by Debian (python3-skimage's data: astronaut.png, Eileen Collins, NASA,
// public domain; camera.png, CC0 by Lav Varshney), downscaled copies in tests/testdata/pose.
// Several people: the two photographs side by side, through MoveNet multipose.
#include <opencv2/imgproc.hpp>

#include "engine/pose/image_load.h"
#include "engine/pose/pose_pipeline.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

TEST(RealPhoto, AstronautUpperBodyFrontView) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  auto det = make_detector("movenet-lightning");
  cv::Mat img = load_image(posetest::testdata("astronaut_256.png"));
  PoseResult r = estimate_pose(img, *det, nullptr);
  ASSERT_EQ(r.people.size(), 1u);
  const Person& p = r.main.person;
  for (int k : {kNose, kLShoulder, kRShoulder, kRElbow})
    EXPECT_GT(p.kp[k].c, 0.3f) << body25_name(k);
  // Head above the shoulders, shoulders apart: an upright person seen from the front.
  EXPECT_LT(p.kp[kNose].y, p.kp[kNeck].y);
  EXPECT_GT(std::fabs(p.kp[kLShoulder].x - p.kp[kRShoulder].x), 0.25f * img.cols);
  ASSERT_TRUE(r.angles.frame);
  EXPECT_EQ(r.angles.frame->view, "front");
  // The photo ends at the hips: no knee angles.
  EXPECT_FALSE(r.angles.radians.count("right_knee"));
}

TEST(RealPhoto, CameramanFullBody) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  auto det = make_detector("movenet-thunder");
  cv::Mat img = load_image(posetest::testdata("cameraman_320.png"));
  PoseResult r = estimate_pose(img, *det, nullptr);
  EXPECT_GE(r.main.confident_points, 12);
  ASSERT_TRUE(r.angles.frame) << r.angles.failure;
  EXPECT_GT(r.main.box.y1 - r.main.box.y0, 0.5f * img.rows);  // a standing figure
}

TEST(RealPhoto, TwoPeopleSideBySideMultiposeAndMainSelection) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  cv::Mat a = load_image(posetest::testdata("astronaut_256.png"));
  cv::Mat b = load_image(posetest::testdata("cameraman_320.png"));
  cv::Mat pad = cv::Mat::zeros(b.rows, a.cols, CV_8UC3);
  a.copyTo(pad(cv::Rect(0, b.rows - a.rows, a.cols, a.rows)));
  cv::Mat both;
  cv::hconcat(pad, b, both);
  auto det = make_detector("movenet-multipose");
  PoseResult r = estimate_pose(both, *det, nullptr);
  ASSERT_GE(r.people.size(), 2u);
  bool left = false, right = false;
  for (const Person& p : r.people) {
    const float x = p.kp[kNeck].c > 0 ? p.kp[kNeck].x : p.kp[kNose].x;
    (x < a.cols ? left : right) = true;
  }
  EXPECT_TRUE(left && right) << "one person in each half";
  // The main skeleton is the one with the largest box.
  for (size_t i = 0; i < r.people.size(); ++i) {
    auto alone = select_main_skeleton({r.people[i]});
    if (alone) {
      EXPECT_LE(alone->box.area(), r.main.box.area() + 1e-3f);
    }
  }
}

TEST(RealPhoto, NoPersonInAGreyFrame) {
  GROVE_REQUIRE_POSE_MODELS("movenet");
  auto det = make_detector("movenet-lightning");
  cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  EXPECT_TRUE(det->detect(grey).empty());
  EXPECT_THROW(estimate_pose(grey, *det, nullptr), NoPersonError);
}

TEST(RealPhoto, BlazePoseGivesFeetOnTheCameraman) {
  GROVE_REQUIRE_POSE_MODELS("blazepose");
  auto det = make_detector("blazepose-full");
  cv::Mat img = load_image(posetest::testdata("cameraman_320.png"));
  std::vector<Person> people = det->detect(img);
  ASSERT_EQ(people.size(), 1u);
  int present = 0;
  for (const Keypoint& k : people[0].kp) present += k.c > 0;
  EXPECT_EQ(present, 23);  // 33 landmarks cover all of BODY_25 but the two small toes
  EXPECT_EQ(people[0].kp[kLSmallToe].c, 0);
  for (const Keypoint& k : people[0].kp)
    if (k.c > 0.5f) {
      EXPECT_TRUE(k.x > -20 && k.x < img.cols + 20 && k.y > -20 && k.y < img.rows + 20);
    }
}

}  // namespace
}  // namespace grove::pose
