// OpenPose BODY_25: the heatmap + PAF decoding on synthetic maps of two people, and the OpenCV
// DNN path on small weight-free caffe networks the test writes (no OpenPose weights ship).
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "engine/pose/openpose_caffe_detector.h"
#include "engine/pose/openpose_decode.h"
#include "tests/engine/pose/pose_test_util.h"

namespace grove::pose {
namespace {

namespace fs = std::filesystem;

// A BODY_25 skeleton in map pixels: standing, arms out a little, feet forward.
std::array<cv::Point2f, kBody25Count> skeleton(float ox, float oy, float s) {
  std::array<cv::Point2f, kBody25Count> p;
  auto at = [&](int i, float x, float y) { p[i] = {ox + s * x, oy + s * y}; };
  at(kNose, 0, -9), at(kNeck, 0, -7), at(kRShoulder, -2, -7), at(kRElbow, -3, -4.5f), at(kRWrist, -3.5f, -2);
  at(kLShoulder, 2, -7), at(kLElbow, 3, -4.5f), at(kLWrist, 3.5f, -2), at(kMidHip, 0, -1), at(kRHip, -1.2f, -1);
  at(kRKnee, -1.3f, 3), at(kRAnkle, -1.4f, 7), at(kLHip, 1.2f, -1), at(kLKnee, 1.3f, 3), at(kLAnkle, 1.4f, 7);
  at(kREye, -0.6f, -9.6f), at(kLEye, 0.6f, -9.6f), at(kREar, -1.2f, -9.2f), at(kLEar, 1.2f, -9.2f);
  at(kLBigToe, 2.0f, 8.6f), at(kLSmallToe, 3.2f, 7.6f), at(kLHeel, 0.9f, 8.2f);
  at(kRBigToe, -2.0f, 8.6f), at(kRSmallToe, -3.2f, 7.6f), at(kRHeel, -0.9f, 8.2f);
  return p;
}

std::vector<cv::Mat> maps_for(const std::vector<std::array<cv::Point2f, kBody25Count>>& people, int w, int h) {
  std::vector<cv::Mat> maps(78);
  for (cv::Mat& m : maps) m = cv::Mat::zeros(h, w, CV_32F);
  for (const auto& sk : people) {
    for (int p = 0; p < kBody25Count; ++p)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float d2 = (x - sk[p].x) * (x - sk[p].x) + (y - sk[p].y) * (y - sk[p].y);
          maps[p].at<float>(y, x) = std::max(maps[p].at<float>(y, x), std::exp(-d2 / 2.0f));
        }
    const auto& limbs = openpose_body25_limbs();
    const auto& pafs = openpose_body25_paf_channels();
    for (size_t k = 0; k < limbs.size(); ++k) {
      const cv::Point2f a = sk[limbs[k].first], b = sk[limbs[k].second];
      const cv::Point2f d = b - a;
      const float len = std::hypot(d.x, d.y);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const cv::Point2f v(x - a.x, y - a.y);
          const float t = (v.x * d.x + v.y * d.y) / (len * len);
          const float perp = std::fabs(v.x * d.y - v.y * d.x) / len;
          if (t < -0.05f || t > 1.05f || perp > 1.5f) continue;
          maps[26 + pafs[k].first].at<float>(y, x) = d.x / len;
          maps[26 + pafs[k].second].at<float>(y, x) = d.y / len;
        }
    }
  }
  return maps;
}

TEST(OpenPoseDecode, TwoPeopleKeepTheirOwnParts) {
  const auto a = skeleton(40, 50, 4.0f), b = skeleton(120, 52, 3.6f);
  std::vector<Person> people = decode_openpose_body25(maps_for({a, b}, 170, 100), 2.0, 2.0);
  ASSERT_EQ(people.size(), 2u);
  for (const Person& p : people) {
    const auto& truth = p.kp[kNeck].x < 160 ? a : b;  // image pixels are map pixels x 2
    int found = 0;
    for (int q = 0; q < kBody25Count; ++q) {
      if (p.kp[q].c <= 0) {
        std::cout << "[ decode  ] not linked: " << body25_name(q) << "\n";
        continue;
      }
      ++found;
      EXPECT_NEAR(p.kp[q].x, (truth[q].x + 0.5f) * 2 - 0.5f, 2.0f) << body25_name(q);
      EXPECT_NEAR(p.kp[q].y, (truth[q].y + 0.5f) * 2 - 0.5f, 2.0f) << body25_name(q);
    }
    EXPECT_GE(found, 23) << "nearly every part linked";
  }
}

TEST(OpenPoseDecode, NoPeaksNoPeopleAndWrongChannelCount) {
  std::vector<cv::Mat> maps(78, cv::Mat::zeros(20, 20, CV_32F));
  EXPECT_TRUE(decode_openpose_body25(maps, 1, 1).empty());
  maps.resize(57);
  EXPECT_THROW(decode_openpose_body25(maps, 1, 1), std::invalid_argument);
}

// A caffe network without weights: the input image concatenated `copies` times along channels.
std::string concat_net(int copies) {
  std::string s = "name: \"tiny\"\nlayer { name: \"data\" type: \"Input\" top: \"data\" "
                  "input_param { shape { dim: 1 dim: 3 dim: 64 dim: 64 } } }\n"
                  "layer { name: \"cat\" type: \"Concat\" top: \"out\" concat_param { axis: 1 }";
  for (int i = 0; i < copies; ++i) s += " bottom: \"data\"";
  return s + " }\n";
}

TEST(OpenPoseCaffe, RunsASmallNetworkThroughOpenCvDnn) {
  fs::path d = posetest::temp_dir("caffe");
  posetest::write_file(d / "ok.prototxt", concat_net(26));  // 78 channels
  posetest::write_file(d / "short.prototxt", concat_net(10));
  OpenPoseCaffeDetector det((d / "ok.prototxt").string(), "", 64);
  cv::Mat img(96, 128, CV_8UC3, cv::Scalar(0, 0, 0));
  // Every heatmap sees the same blob and every PAF points the same way: parts coincide, no
  // limb has a length, so nobody is assembled; what is tested is the DNN and map plumbing.
  cv::circle(img, {64, 48}, 6, cv::Scalar(255, 255, 255), -1);
  EXPECT_TRUE(det.detect(img).empty());
  OpenPoseCaffeDetector bad((d / "short.prototxt").string(), "", 64);
  try {
    bad.detect(img);
    FAIL() << "30 channels accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs 78"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OpenPoseCaffeDetector((d / "none.prototxt").string(), ""), DetectorUnavailable);
  posetest::write_file(d / "junk.prototxt", "layer { this is not a prototxt");
  EXPECT_THROW(OpenPoseCaffeDetector((d / "junk.prototxt").string(), ""), std::runtime_error);
  DetectorOptions o;
  o.openpose_dir = d.string();
  EXPECT_THROW(make_detector("openpose-caffe", o), DetectorUnavailable);
}

}  // namespace
}  // namespace grove::pose
