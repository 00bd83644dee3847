// OpenPose JSON: strict reading (every shape problem is an error, never a silent zero).
#include "engine/pose/openpose_json.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace grove::pose {

using nlohmann::json;

std::vector<Person> parse_openpose_json(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw KeypointFileError(name + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object() || !j.contains("people"))
    throw KeypointFileError(name + ": expected an object with a \"people\" array (OpenPose --write_json format)");
  if (!j["people"].is_array()) throw KeypointFileError(name + ": \"people\" must be an array");
  std::vector<Person> out;
  for (size_t p = 0; p < j["people"].size(); ++p) {
    const json& person = j["people"][p];
    const std::string where = name + ": people[" + std::to_string(p) + "]";
    if (!person.is_object() || !person.contains("pose_keypoints_2d"))
      throw KeypointFileError(where + " has no \"pose_keypoints_2d\"");
    const json& k = person["pose_keypoints_2d"];
    if (!k.is_array()) throw KeypointFileError(where + ".pose_keypoints_2d must be an array of numbers");
    if (k.size() != 75 && k.size() != 54)
      throw KeypointFileError(where + ".pose_keypoints_2d has " + std::to_string(k.size()) +
                              " numbers; BODY_25 needs 75 (25 x [x, y, confidence]) or COCO-18 54");
    std::vector<float> v;
    for (size_t i = 0; i < k.size(); ++i) {
      if (!k[i].is_number())
        throw KeypointFileError(where + ".pose_keypoints_2d[" + std::to_string(i) + "] is not a number");
      const double x = k[i].get<double>();
      if (!std::isfinite(x)) throw KeypointFileError(where + ".pose_keypoints_2d[" + std::to_string(i) + "] is not finite");
      if (i % 3 == 2 && (x < 0 || x > 1))
        throw KeypointFileError(where + ": confidence of point " + std::to_string(i / 3) + " is " + std::to_string(x) +
                                ", outside [0, 1]");
      v.push_back(float(x));
    }
    Person pr;
    if (k.size() == 75) {
      for (int i = 0; i < kBody25Count; ++i) pr.kp[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    } else {
      // COCO-18 (OpenPose's older layout) equals BODY_25's first 19 points less MidHip.
      const int map[18] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};  // lint: not a body state (keypoint index)
      for (int i = 0; i < 18; ++i) pr.kp[map[i]] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
      const Keypoint& a = pr.kp[kRHip];
      const Keypoint& b = pr.kp[kLHip];
      if (a.c > 0 && b.c > 0) pr.kp[kMidHip] = {(a.x + b.x) / 2, (a.y + b.y) / 2, std::min(a.c, b.c)};
    }
    // Absent points (confidence 0) keep their coordinates out of any box or angle.
    for (Keypoint& q : pr.kp)
      if (q.c <= 0) q = {};
    out.push_back(pr);
  }
  return out;
}

std::vector<Person> read_openpose_json(const std::string& path) {
  if (!std::filesystem::exists(path)) throw KeypointFileError("keypoint file '" + path + "' does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw KeypointFileError("cannot read keypoint file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (ss.str().empty()) throw KeypointFileError("keypoint file '" + path + "' is empty");
  return parse_openpose_json(ss.str(), path);
}

std::string write_openpose_json(const std::vector<Person>& people) {
  json j;
  j["version"] = 1.3;
  j["people"] = json::array();
  for (const Person& p : people) {
    json k = json::array();
    for (const Keypoint& q : p.kp) k.push_back(q.x), k.push_back(q.y), k.push_back(q.c);
    j["people"].push_back({{"pose_keypoints_2d", k}});
  }
  return j.dump();
}

}  // namespace grove::pose
