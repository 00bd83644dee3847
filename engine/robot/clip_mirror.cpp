#include "engine/robot/clip_mirror.h"

#include <algorithm>
#include <cctype>

namespace grove::robot {

namespace {

std::string other_side(const std::string& name) {
  for (auto [a, b] : {std::pair<const char*, const char*>{"left", "right"}, {"right", "left"}}) {
    const size_t p = name.find(a);
    if (p != std::string::npos) return name.substr(0, p) + b + name.substr(p + std::string(a).size());
  }
  return name;
}

bool flips(const std::string& joint) { return joint.find("roll") != std::string::npos || joint.find("yaw") != std::string::npos; }

}  // namespace

std::string swap_left_right(const std::string& s) {
  std::string out;
  size_t i = 0;
  auto word_start = [&](size_t k) { return k == 0 || !std::isalpha((unsigned char)s[k - 1]); };
  while (i < s.size()) {
    if (word_start(i) && s.compare(i, 4, "left") == 0) {
      out += "right", i += 4;
    } else if (word_start(i) && s.compare(i, 5, "right") == 0) {
      out += "left", i += 5;
    } else {
      out += s[i++];
    }
  }
  return out;
}

MotionClip mirror_clip(const MotionClip& c) {
  MotionClip m = c;
  m.source = c.source + "_mirrored";
  const size_t nj = c.joint_names.size();
  std::vector<int> from(nj);
  std::vector<double> sign(nj);
  for (size_t j = 0; j < nj; ++j) {
    const std::string o = other_side(c.joint_names[j]);
    auto it = std::find(c.joint_names.begin(), c.joint_names.end(), o);
    from[j] = it == c.joint_names.end() ? (int)j : (int)(it - c.joint_names.begin());
    sign[j] = flips(c.joint_names[j]) ? -1.0 : 1.0;
  }
  std::vector<int> kfrom(c.keypoint_names.size());
  for (size_t k = 0; k < kfrom.size(); ++k) {
    auto it = std::find(c.keypoint_names.begin(), c.keypoint_names.end(), other_side(c.keypoint_names[k]));
    kfrom[k] = it == c.keypoint_names.end() ? (int)k : (int)(it - c.keypoint_names.begin());
  }
  for (int f = 0; f < c.frames(); ++f) {
    m.root_pos[f][1] = -c.root_pos[f][1];
    m.root_quat[f] = {c.root_quat[f][0], -c.root_quat[f][1], c.root_quat[f][2], -c.root_quat[f][3]};
    for (size_t j = 0; j < nj; ++j) m.q[f][j] = sign[j] * c.q[f][from[j]], m.qd[f][j] = sign[j] * c.qd[f][from[j]];
    if (f < (int)c.q_target.size())
      for (size_t j = 0; j < nj; ++j) m.q_target[f][j] = sign[j] * c.q_target[f][from[j]];
    for (size_t k = 0; k < kfrom.size(); ++k) {
      m.keypoints[f][k] = c.keypoints[f][kfrom[k]];
      m.keypoints[f][k][1] = -m.keypoints[f][k][1];
    }
  }
  // Gains belong to the joint: the mirrored left knee is driven by the right knee's gains.
  for (size_t j = 0; j < nj && c.pd_kp.size() == nj && c.pd_kd.size() == nj; ++j)
    m.pd_kp[j] = c.pd_kp[from[j]], m.pd_kd[j] = c.pd_kd[from[j]];
  if (m.command.size() >= 3) m.command[1] = -c.command[1], m.command[2] = -c.command[2];
  for (auto& d : m.descriptions) d = swap_left_right(d);
  for (auto& d : m.paraphrases) d = swap_left_right(d);
  return m;
}

}  // namespace grove::robot
