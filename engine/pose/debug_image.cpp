#include "engine/pose/debug_image.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grove::pose {

namespace {

// Which joint each angle is written beside.
int anchor_of(const std::string& name) {
  const bool r = name.rfind("right_", 0) == 0;
  if (name.find("knee") != std::string::npos) return r ? kRKnee : kLKnee;
  if (name.find("hip") != std::string::npos) return r ? kRHip : kLHip;
  if (name.find("ankle") != std::string::npos) return r ? kRAnkle : kLAnkle;
  if (name.find("shoulder") != std::string::npos) return r ? kRShoulder : kLShoulder;
  if (name.find("elbow") != std::string::npos) return r ? kRElbow : kLElbow;
  return r ? kRWrist : kLWrist;
}

std::string short_name(const std::string& n) {
  std::string s = n.substr(n.find('_') + 1);
  if (s == "hip_pitch") return "hp";
  if (s == "hip_abd") return "ha";
  if (s == "shoulder_pitch") return "sp";
  if (s == "shoulder_abd") return "sa";
  if (s == "wrist_pitch") return "wp";
  return s.substr(0, 2);
}

}  // namespace

cv::Mat draw_debug_image(const cv::Mat& bgr, const std::vector<Person>& people, const MainSkeleton* main,
                         const JointAngles* angles, float thr) {
  // Small pictures are drawn enlarged (to 640 px on the long side) so the labels stay legible.
  const double up = std::max(1.0, 640.0 / std::max(bgr.cols, bgr.rows));
  cv::Mat img;
  if (up > 1) cv::resize(bgr, img, cv::Size(), up, up, cv::INTER_LINEAR); else img = bgr.clone();
  const double scale = std::max(1.0, std::max(img.cols, img.rows) / 640.0);
  const int thick = std::max(1, int(std::lround(2 * scale)));
  auto pt = [up](const Keypoint& k) { return cv::Point(int(std::lround(k.x * up)), int(std::lround(k.y * up))); };
  for (size_t p = 0; p < people.size(); ++p) {
    const bool is_main = main && int(p) == main->index;
    const Person& person = people[p];
    for (const auto& [a, b] : body25_pairs()) {
      if (person.kp[a].c < thr || person.kp[b].c < thr) continue;
      // Right side warm, left side cool, centre line green (OpenPose-like).
      const bool right = (a >= 2 && a <= 4) || (b >= 9 && b <= 11) || b == 15 || b == 17 || b >= 22 || b == 2;
      const bool left = (a >= 5 && a <= 7) || (b >= 12 && b <= 14) || b == 16 || b == 18 || (b >= 19 && b <= 21) || b == 5;
      cv::Scalar c = !is_main ? cv::Scalar(150, 150, 150)
                     : right  ? cv::Scalar(40, 80, 255)
                     : left   ? cv::Scalar(255, 140, 40)
                              : cv::Scalar(60, 220, 60);
      cv::line(img, pt(person.kp[a]), pt(person.kp[b]), c, thick, cv::LINE_AA);
    }
    for (const Keypoint& k : person.kp)
      if (k.c >= thr) cv::circle(img, pt(k), thick + 1, is_main ? cv::Scalar(0, 255, 255) : cv::Scalar(200, 200, 200), -1, cv::LINE_AA);
  }
  if (main) {
    cv::rectangle(img, cv::Point(int(main->box.x0 * up), int(main->box.y0 * up)),
                  cv::Point(int(main->box.x1 * up), int(main->box.y1 * up)),
                  cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  }
  if (main && angles) {
    if (angles->frame) {
      const BodyFrame& f = *angles->frame;
      const cv::Point o(int(f.origin_x * up), int(f.origin_y * up));
      const double L = f.torso_length * 0.4 * up;
      cv::arrowedLine(img, o, o + cv::Point(int(f.up_x * L), int(f.up_y * L)), cv::Scalar(60, 220, 60), thick, cv::LINE_AA);
      cv::arrowedLine(img, o, o + cv::Point(int(f.lat_x * L), int(f.lat_y * L)), cv::Scalar(220, 60, 220), thick, cv::LINE_AA);
    }
    // Labels stacked per joint; right-side labels to the left of their joint, left-side ones to the
    // right, so the two sides do not overprint in side views where the joints coincide.
    std::map<int, int> rows;
    const double fs = 0.4 * scale;
    for (const std::string& name : seed_joint_order()) {
      auto it = angles->radians.find(name);
      if (it == angles->radians.end()) continue;
      const bool right = name.rfind("right_", 0) == 0;
      const int j = anchor_of(name);
      const Keypoint& k = main->person.kp[j];
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s %s %+.0f", right ? "R" : "L", short_name(name).c_str(), it->second * 180.0 / M_PI);
      int base = 0;
      const cv::Size ts = cv::getTextSize(buf, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base);
      const int row = rows[j]++;
      const int x = std::clamp(right ? int(k.x * up) - 6 - ts.width : int(k.x * up) + 6, 2, std::max(2, img.cols - ts.width - 2));
      const cv::Point at(x, int(k.y * up) - 4 + int(row * (ts.height + 5)));
      cv::putText(img, buf, at, cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(0, 0, 0), thick + 2, cv::LINE_AA);
      cv::putText(img, buf, at, cv::FONT_HERSHEY_SIMPLEX, fs, right ? cv::Scalar(200, 220, 255) : cv::Scalar(255, 230, 200), 1,
                  cv::LINE_AA);
    }
    const double lfs = 0.33 * scale;
    const char* legend[2] = {"degrees: kn knee, hp/ha hip pitch/abd, an ankle,", "sp/sa shoulder pitch/abd, el elbow, wp wrist"};
    for (int l = 0; l < 2; ++l) {
      const cv::Point at(4, img.rows - 6 - int((1 - l) * 13 * scale));  // lint: not a body state (text line height)
      cv::putText(img, legend[l], at, cv::FONT_HERSHEY_SIMPLEX, lfs, cv::Scalar(0, 0, 0), thick + 2, cv::LINE_AA);
      cv::putText(img, legend[l], at, cv::FONT_HERSHEY_SIMPLEX, lfs, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  return img;
}

}  // namespace grove::pose
