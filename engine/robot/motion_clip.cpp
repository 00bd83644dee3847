#include "engine/robot/motion_clip.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace grove::robot {

using nlohmann::json;

void write_clip(const MotionClip& c, const std::string& path) {
  json j;
  j["format"] = "grove-motion-clip";
  j["version"] = 2;
  if (c.q_target.size() != c.root_pos.size())
    throw ClipError("clip for '" + path + "' has " + std::to_string(c.q_target.size()) + " q_target rows for " +
                    std::to_string(c.root_pos.size()) + " frames");
  j["robot"] = c.robot;
  j["source"] = c.source;
  j["fps"] = c.fps;
  if (!c.command.empty()) j["command"] = c.command;
  j["joint_names"] = c.joint_names;
  j["keypoint_names"] = c.keypoint_names;
  j["descriptions"] = c.descriptions;
  if (!c.paraphrases.empty()) j["paraphrases"] = c.paraphrases;
  j["root_pos"] = c.root_pos;
  j["root_quat"] = c.root_quat;
  j["q"] = c.q;
  j["qd"] = c.qd;
  j["keypoints"] = c.keypoints;
  j["q_target"] = c.q_target;
  if (!c.pd_kp.empty()) j["pd"] = {{"kp", c.pd_kp}, {"kd", c.pd_kd}, {"pd_hz", c.pd_hz}, {"physics_hz", c.physics_hz}};
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw ClipError("cannot write clip file '" + path + "'");
    out << j.dump() << "\n";
    if (!out) throw ClipError("writing clip file '" + path + "' failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw ClipError("cannot move '" + tmp + "' to '" + path + "'");
}

void truncate_clip(MotionClip& c, int frames) {
  auto cut = [&](auto& v) {
    if ((int)v.size() > frames) v.resize((size_t)std::max(0, frames));
  };
  cut(c.root_pos), cut(c.root_quat), cut(c.q), cut(c.qd), cut(c.keypoints), cut(c.q_target);
}

namespace {

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& what) const { throw ClipError(file + ": " + what); }
  const json& key(const json& j, const char* k) const {
    auto it = j.find(k);
    if (it == j.end()) fail(std::string("missing key '") + k + "'");
    return *it;
  }
  double number(const json& v, const std::string& where) const {
    // NaN and infinity are not JSON; nlohmann writes them as null, so null means non-finite.
    if (v.is_null()) fail(where + " is not a finite number (null: NaN or infinity when written)");
    if (!v.is_number()) fail(where + " is not a number");
    double x = v.get<double>();
    if (!std::isfinite(x)) fail(where + " is not finite");
    return x;
  }
  std::vector<double> row(const json& v, size_t n, const std::string& where) const {
    if (!v.is_array()) fail(where + " is not an array");
    if (v.size() != n) fail(where + " has " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = number(v[i], where + "[" + std::to_string(i) + "]");
    return out;
  }
  std::vector<std::string> strings(const json& v, const char* k) const {
    if (!v.is_array()) fail(std::string("'") + k + "' is not an array of strings");
    std::vector<std::string> out;
    for (const auto& s : v) {
      if (!s.is_string()) fail(std::string("'") + k + "' holds a non-string");
      out.push_back(s.get<std::string>());
    }
    return out;
  }
};

}  // namespace

MotionClip read_clip(const std::string& path, int expected_joints) {
  Reader r{path};
  std::ifstream in(path);
  if (!in) throw ClipError(path + ": clip file not found");
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception& e) {
    r.fail(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) r.fail("not a JSON object");
  if (!j.contains("format") || j["format"] != "grove-motion-clip") r.fail("'format' is not \"grove-motion-clip\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || (j["version"] != 1 && j["version"] != 2))
    r.fail("unsupported 'version' (this reader knows 1 and 2)");
  const int version = j["version"].get<int>();
  MotionClip c;
  c.robot = j.value("robot", "");
  c.source = j.value("source", "");
  c.fps = r.number(r.key(j, "fps"), "'fps'");
  if (!(c.fps > 0) || c.fps > 10000) r.fail("'fps' must be in (0, 10000]");
  if (j.contains("command")) c.command = r.row(j["command"], j["command"].size(), "'command'");
  c.joint_names = r.strings(r.key(j, "joint_names"), "joint_names");
  c.keypoint_names = r.strings(r.key(j, "keypoint_names"), "keypoint_names");
  c.descriptions = r.strings(r.key(j, "descriptions"), "descriptions");
  if (c.descriptions.empty()) r.fail("'descriptions' is empty: a clip needs at least one text");
  if (j.contains("paraphrases")) c.paraphrases = r.strings(j["paraphrases"], "paraphrases");
  const size_t nj = c.joint_names.size(), nk = c.keypoint_names.size();
  if (expected_joints > 0 && (int)nj != expected_joints)
    r.fail("'joint_names' has " + std::to_string(nj) + " joints, expected " + std::to_string(expected_joints));
  const json& rp = r.key(j, "root_pos");
  if (!rp.is_array() || rp.empty()) r.fail("'root_pos' must be a non-empty array of frames");
  const size_t n = rp.size();
  for (const char* k : {"root_quat", "q", "qd", "keypoints"}) {
    const json& v = r.key(j, k);
    if (!v.is_array() || v.size() != n)
      r.fail(std::string("'") + k + "' has " + std::to_string(v.is_array() ? v.size() : 0) + " frames, 'root_pos' has " +
             std::to_string(n));
  }
  if (version >= 2) {
    const json& t = r.key(j, "q_target");
    if (!t.is_array() || t.size() != n)
      r.fail("'q_target' has " + std::to_string(t.is_array() ? t.size() : 0) + " frames, 'root_pos' has " + std::to_string(n));
    if (j.contains("pd")) {
      const json& pd = j["pd"];
      if (!pd.is_object()) r.fail("'pd' is not an object");
      c.pd_kp = r.row(r.key(pd, "kp"), nj, "'pd.kp' (one per joint_names)");
      c.pd_kd = r.row(r.key(pd, "kd"), nj, "'pd.kd' (one per joint_names)");
      c.pd_hz = r.number(r.key(pd, "pd_hz"), "'pd.pd_hz'");
      c.physics_hz = r.number(r.key(pd, "physics_hz"), "'pd.physics_hz'");
      for (size_t i = 0; i < nj; ++i)
        if (!(c.pd_kp[i] > 0)) r.fail("'pd.kp'[" + std::to_string(i) + "] must be > 0");
    }
  }
  for (size_t f = 0; f < n; ++f) {
    const std::string fr = " of frame " + std::to_string(f);
    auto p = r.row(rp[f], 3, "'root_pos'" + fr);
    c.root_pos.push_back({p[0], p[1], p[2]});
    auto qq = r.row(j["root_quat"][f], 4, "'root_quat'" + fr);
    if (std::sqrt(qq[0] * qq[0] + qq[1] * qq[1] + qq[2] * qq[2] + qq[3] * qq[3]) < 1e-9)
      r.fail("'root_quat'" + fr + " is a zero quaternion");
    c.root_quat.push_back({qq[0], qq[1], qq[2], qq[3]});
    c.q.push_back(r.row(j["q"][f], nj, "'q'" + fr + " (one per joint_names)"));
    c.qd.push_back(r.row(j["qd"][f], nj, "'qd'" + fr + " (one per joint_names)"));
    c.q_target.push_back(version >= 2 ? r.row(j["q_target"][f], nj, "'q_target'" + fr + " (one per joint_names)") : c.q.back());
    const json& kp = j["keypoints"][f];
    if (!kp.is_array() || kp.size() != nk)
      r.fail("'keypoints'" + fr + " has " + std::to_string(kp.is_array() ? kp.size() : 0) + " points, expected " +
             std::to_string(nk) + " (keypoint_names)");
    std::vector<std::array<double, 3>> pts;
    for (size_t k = 0; k < nk; ++k) {
      auto v = r.row(kp[k], 3, "'keypoints'" + fr + " point " + std::to_string(k));
      pts.push_back({v[0], v[1], v[2]});
    }
    c.keypoints.push_back(std::move(pts));
  }
  c.targets_recorded = version >= 2;
  return c;
}

}  // namespace grove::robot
