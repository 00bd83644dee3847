#include "engine/robot/pose_keyframes.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

namespace grove::robot {

ImagePose read_image_pose(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RobotError(path + ": pose file not found");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw RobotError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("angles") || !j["angles"].is_object())
    throw RobotError(path + ": no 'angles' object (expected the output of grove pose IMAGE --json)");
  ImagePose p;
  p.name = path.substr(path.find_last_of('/') + 1);
  if (p.name.size() > 5 && p.name.substr(p.name.size() - 5) == ".json") p.name.resize(p.name.size() - 5);
  p.view = j.contains("frame") && j["frame"].is_object() ? j["frame"].value("view", "front") : "front";
  for (auto it = j["angles"].begin(); it != j["angles"].end(); ++it) {
    if (!it.value().is_object() || !it.value().contains("rad") || !it.value()["rad"].is_number())
      throw RobotError(path + ": angles." + it.key() + " has no numeric 'rad'");
    const double v = it.value()["rad"].get<double>();
    if (!std::isfinite(v)) throw RobotError(path + ": angles." + it.key() + " is not finite");
    p.radians[it.key()] = v;
  }
  if (p.radians.empty()) throw RobotError(path + ": 'angles' is empty (nobody confident in the image)");
  return p;
}

namespace {

int idx(const ResolvedRobot& r, const std::string& j) {
  auto it = std::find(r.joints.begin(), r.joints.end(), j);
  return it == r.joints.end() ? -1 : (int)(it - r.joints.begin());
}

}  // namespace

std::vector<double> image_pose_targets(const ImagePose& p, const ResolvedRobot& r, const model::ModelSpec& spec,
                                       double amp, std::vector<std::string>* notes) {
  std::vector<double> q = r.q_bar;
  auto get = [&](const std::string& k) {
    auto it = p.radians.find(k);
    return it == p.radians.end() ? 0.0 : it->second;
  };
  auto set = [&](const std::string& joint, double v) {
    const int i = idx(r, joint);
    if (i >= 0) q[i] = v;
  };
  const bool side = p.view == "side";
  for (const char* s : {"left", "right"}) {
    const std::string S = s;
    const double lr = S == "left" ? 1.0 : -1.0;  // G1: left roll + = away from the midline
    // Arms: abduction -> shoulder roll, flexion -> elbow, pitch (side views) -> shoulder pitch.
    set(S + "_shoulder_roll_joint", lr * amp * std::max(0.0, get(S + "_shoulder_abd")));
    if (side) set(S + "_shoulder_pitch_joint", -amp * get(S + "_shoulder_pitch"));
    set(S + "_elbow_joint", amp * std::max(0.0, get(S + "_elbow")));
    // Legs: knee flexion shared by hip and ankle pitch so the torso stays over flat feet
    // (the default pose -0.1 / 0.3 / -0.2 has the same proportions).
    const double knee = 0.3 + amp * std::max(0.0, get(S + "_knee") - 0.3);
    set(S + "_knee_joint", knee);
    double hip_pitch = -0.4 * knee;
    if (side) hip_pitch += -amp * get(S + "_hip_pitch");
    set(S + "_hip_pitch_joint", hip_pitch);
    set(S + "_ankle_pitch_joint", -(hip_pitch + knee));
    const double abd = amp * std::min(0.35, std::max(0.0, get(S + "_hip_abd")));
    set(S + "_hip_roll_joint", lr * abd);
    set(S + "_ankle_roll_joint", -lr * abd);
  }
  for (size_t i = 0; i < q.size(); ++i) {
    const auto& js = spec.joints[spec.joint_index(r.joints[i])];
    if (!js.limited) continue;
    const double c = std::max(js.range_lo, std::min(js.range_hi, q[i]));
    if (c != q[i] && notes) notes->push_back(r.joints[i] + " clamped to its limit");
    q[i] = c;
  }
  return q;
}

std::vector<std::string> describe_pose_targets(const std::vector<double>& t, const ResolvedRobot& r, uint64_t seed) {
  auto d = [&](const std::string& j) {
    const int i = idx(r, j);
    return i < 0 ? 0.0 : t[i] - r.q_bar[i];
  };
  const double la = std::fabs(d("left_shoulder_roll_joint")), ra = std::fabs(d("right_shoulder_roll_joint"));
  const double le = d("left_elbow_joint"), re = d("right_elbow_joint");
  const double knee = 0.5 * (d("left_knee_joint") + d("right_knee_joint"));
  const double spread = 0.5 * (std::fabs(d("left_hip_roll_joint")) + std::fabs(d("right_hip_roll_joint")));
  std::vector<std::vector<std::string>> parts;  // alternatives per clause
  auto arm_word = [](double a) { return a > 2.0 ? "above the head" : a > 1.0 ? "out to the sides" : "a little away from the body"; };
  if (la > 0.35 && ra > 0.35) {
    const std::string w = arm_word(std::min(la, ra));
    parts.push_back({"raise both arms " + w, "lift both arms " + w, "hold both arms " + w, "bring both arms " + w});
  } else if (la > 0.35 || ra > 0.35) {
    const std::string s = la > ra ? "left" : "right";
    const std::string w = arm_word(std::max(la, ra));
    parts.push_back({"raise the " + s + " arm " + w, "lift your " + s + " arm " + w, "hold the " + s + " arm " + w,
                     "put the " + s + " arm " + w});
  }
  if (le > 1.0 && re > 1.0)
    parts.push_back({"bend both elbows", "with both elbows bent", "fold the forearms in", "keep the elbows bent"});
  else if (le > 1.0 || re > 1.0) {
    const std::string s = le > re ? "left" : "right";
    parts.push_back({"bend the " + s + " elbow", "with the " + s + " elbow bent", "fold the " + s + " forearm in",
                     "keep the " + s + " elbow bent"});
  }
  if (knee > 0.25) parts.push_back({"bend the knees", "sink down a little", "flex the knees", "lower the hips slightly"});
  if (spread > 0.1) parts.push_back({"spread the legs", "widen the stance", "step the feet apart", "stand with the legs apart"});
  if (parts.empty())
    parts.push_back({"stand with the arms relaxed", "stand still with the arms loose", "hold a relaxed standing pose",
                     "stand calmly"});
  const std::vector<std::string> endings = {", then return to standing", " and then go back to the rest pose",
                                            ", hold it, then relax", ", then come back to neutral"};
  std::vector<std::string> out;
  for (int v = 0; v < 4; ++v) {
    std::string s;
    for (size_t k = 0; k < parts.size(); ++k) {
      if (k) s += k + 1 == parts.size() ? " and " : ", ";
      s += parts[k][(seed + v + k) % parts[k].size()];
    }
    s += endings[(seed + v) % endings.size()];
    out.push_back(s);
  }
  return out;
}

}  // namespace grove::robot
