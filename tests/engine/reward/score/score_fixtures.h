// Shared test fixtures: a 3-body toy character, a forward function, a fake
// frame source that draws one blob per body, and the tiny BPE vocabulary.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/reward/frame_source.h"
#include "engine/reward/score/clip_tokenizer.h"
#include "engine/reward/score/pose_angles.h"
#include "tests/temp_cleanup.h"
#include "engine/model/body_state.h"

namespace grove::test {

inline model::ModelSpec toy_spec() {
  model::ModelSpec s;
  s.name = "toy3";
  const char* names[] = {"pelvis", "torso", "head"};
  for (int b = 0; b < 3; ++b) {
    model::BodySpec body;
    body.name = names[b];
    body.parent = b - 1;
    body.mass = 1.0;
    s.bodies.push_back(body);
  }
  for (int j = 0; j < 2; ++j) {
    model::JointSpec joint;
    joint.name = std::string("j") + std::to_string(j);
    joint.axis = {1, 0, 0};
    joint.limited = true;
    joint.range_lo = -1.5;
    joint.range_hi = 1.5;
    s.joints.push_back(joint);
    s.bodies[j + 1].joints.push_back(j);
  }
  return s;
}

using Q = std::array<double, 4>;  // x y z w
inline Q qmul(const Q& a, const Q& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}
inline std::array<double, 3> qrot(const Q& q, const std::array<double, 3>& v) {
  Q p{v[0], v[1], v[2], 0};
  Q r = qmul(qmul(q, p), {-q[0], -q[1], -q[2], q[3]});
  return {r[0], r[1], r[2]};
}

// Chain of 3 bodies, each hinge about x, 0.3 m segments; root at z = 1 turned by yaw.
inline std::vector<float> toy_forward(const std::vector<double>& q, double yaw = 0.0) {
  std::vector<float> s(3 * model::kBodyStateWidth, 0.0f);
  Q rot = reward::score::euler_xyz_to_quat(0, 0, yaw);
  std::array<double, 3> pos{0, 0, 1};
  for (int b = 0; b < 3; ++b) {
    if (b > 0) {
      rot = qmul(rot, reward::score::euler_xyz_to_quat(q[b - 1], 0, 0));
      auto off = qrot(rot, {0, 0, 0.3});
      for (int k = 0; k < 3; ++k) pos[k] += off[k];
    }
    for (int k = 0; k < 3; ++k) s[model::body_index(b, model::body_state::kPos + k)] = static_cast<float>(pos[k]);
    for (int k = 0; k < 4; ++k) s[model::body_index(b, model::body_state::kQuat + k)] = static_cast<float>(rot[k]);
  }
  return s;
}

// Draws a soft blob per body (colour by body index) projected on a ring camera.
class BlobFrames : public reward::FrameSource {
 public:
  int calls = 0;
  reward::Image render(const model::ModelSpec& spec, const std::vector<float>& st,
                       const reward::FrameRequest& req) override {
    ++calls;
    reward::Image img;
    img.width = req.width;
    img.height = req.height;
    img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 20);
    const double ang = 2 * M_PI * req.view / 5.0;
    for (size_t b = 0; b < spec.bodies.size(); ++b) {
      double x = st[model::body_index(b, model::body_state::kPos)], y = st[model::body_index(b, model::body_state::kPos + 1)], z = st[model::body_index(b, model::body_state::kPos + 2)];
      double u = (std::cos(ang) * x + std::sin(ang) * y) * 0.35 + 0.5;
      double v = 1.0 - (z - 0.5) / 1.2;
      int cx = static_cast<int>(u * img.width), cy = static_cast<int>(v * img.height);
      int r = img.width / 8;
      for (int py = std::max(0, cy - r); py < std::min(img.height, cy + r); ++py)
        for (int px = std::max(0, cx - r); px < std::min(img.width, cx + r); ++px) {
          double d2 = double((px - cx) * (px - cx) + (py - cy) * (py - cy)) / (r * r);
          if (d2 > 1) continue;
          uint8_t* p = &img.rgb[(static_cast<size_t>(py) * img.width + px) * 3];
          p[b % 3] = static_cast<uint8_t>(std::min(255.0, p[b % 3] + 235 * (1 - d2)));
        }
    }
    return img;
  }
};

inline const char* tiny_merges() {
  return "#version: 0.2\nh e\nl l\nhe ll\nhell o</w>\nw o\nwo r\nwor l\nworl d</w>\na r\nar m\narm s</w>\nu p</w>\n";
}

inline std::string temp_dir(const std::string& name) {
  // Per process: CTest runs test cases of one binary in parallel.
  auto p = std::filesystem::temp_directory_path() /
           ("grove_score_" + name + "_" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  TempCleanup::remove_at_exit(p);
  return p.string();
}

}  // namespace grove::test
