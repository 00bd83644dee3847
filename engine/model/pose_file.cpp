#include "engine/model/pose_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/model/input_file.h"
#include "engine/model/kinematics.h"
#include "engine/model/spatial.h"
#include "engine/model/xml_util.h"

namespace grove::model {

namespace {
constexpr double kRangeTol = 1e-9;

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

template <size_t N>
std::array<double, N> read_array(const nlohmann::json& j, const char* key, const SourceLocation& w) {
  if (!j.is_array() || j.size() != N)
    throw ModelError(w, std::string("'") + key + "' must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) {
    if (!j[i].is_number()) throw ModelError(w, std::string("'") + key + "' must contain numbers only");
    out[i] = j[i].get<double>();
    if (!std::isfinite(out[i])) throw ModelError(w, std::string("'") + key + "' has a non-finite value");
  }
  return out;
}
}  // namespace

Pose default_pose(const ModelSpec& spec) {
  Pose p;
  if (!spec.bodies.empty()) {
    p.root_pos = spec.bodies[0].pos;
    p.root_quat = qnormalized(spec.bodies[0].quat);
  }
  p.dofs = default_dof_positions(spec);
  return p;
}

Pose pose_from_json(const std::string& text, const ModelSpec& spec, const std::string& name) {
  SourceLocation w{name, 0, "pose"};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (found by fuzz/fuzz_pose).
    throw ModelError(w, std::string("not valid JSON: ") + quote_for_message(e.what(), 200));
  }
  if (!j.is_object()) throw ModelError(w, "a pose file must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "root_pos" && it.key() != "root_quat_wxyz" && it.key() != "joints")
      throw ModelError(w, "unknown key '" + quote_for_message(it.key(), 60) +
                              "' (expected root_pos, root_quat_wxyz, joints)");
  Pose p = default_pose(spec);
  if (j.contains("root_pos")) p.root_pos = read_array<3>(j["root_pos"], "root_pos", w);
  if (j.contains("root_quat_wxyz")) {
    Quat q = read_array<4>(j["root_quat_wxyz"], "root_quat_wxyz", w);
    if (!(qnorm(q) > 1e-12)) throw ModelError(w, "'root_quat_wxyz' is a zero quaternion");
    p.root_quat = qnormalized(q);
  }
  if (j.contains("joints")) {
    const auto& js = j["joints"];
    if (!js.is_object()) throw ModelError(w, "'joints' must be an object {\"name\": value}");
    auto layout = dof_layout(spec);
    std::string unknown;
    int unknown_count = 0;
    for (auto it = js.begin(); it != js.end(); ++it) {
      int d = -1;
      for (size_t i = 0; i < layout.size(); ++i)
        if (layout[i].name == it.key()) d = static_cast<int>(i);
      const std::string key = quote_for_message(it.key(), 60);
      if (d < 0) {
        // At most 8 names quoted: a hostile file must not make a message of its own size.
        if (++unknown_count <= 8) unknown += (unknown.empty() ? "'" : ", '") + key + "'";
        continue;
      }
      if (!it.value().is_number()) throw ModelError(w, "joint '" + key + "': value must be a number");
      double v = it.value().get<double>();
      if (!std::isfinite(v)) throw ModelError(w, "joint '" + key + "': value is not finite");
      const DofInfo& di = layout[d];
      if (di.limited && (v < di.lo - kRangeTol || v > di.hi + kRangeTol))
        throw ModelError(w, "joint '" + key + "': value " + fmt(v) + " is outside its range [" + fmt(di.lo) +
                                ", " + fmt(di.hi) + "]");
      p.dofs[d] = v;
    }
    if (unknown_count > 8) unknown += " and " + std::to_string(unknown_count - 8) + " more";
    if (!unknown.empty()) throw ModelError(w, "unknown joint name(s) " + unknown + " for model '" + spec.name + "'");
  }
  return p;
}

Pose load_pose(const std::string& path, const ModelSpec& spec) {
  std::string text;
  try {
    text = read_input_file(path, kMaxTextFileBytes, "pose file");
  } catch (const InputFileError& e) {
    throw ModelError({}, e.what());
  }
  return pose_from_json(text, spec, path);
}

std::string pose_to_json(const ModelSpec& spec, const Pose& pose) {
  nlohmann::ordered_json j;
  j["root_pos"] = {pose.root_pos[0], pose.root_pos[1], pose.root_pos[2]};
  j["root_quat_wxyz"] = {pose.root_quat[0], pose.root_quat[1], pose.root_quat[2], pose.root_quat[3]};
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  auto layout = dof_layout(spec);
  if (pose.dofs.size() != layout.size())
    throw ModelError({spec.source_file, 0, "pose"}, "pose has " + std::to_string(pose.dofs.size()) +
                                                        " dof values, the model " + std::to_string(layout.size()));
  for (size_t i = 0; i < layout.size(); ++i) joints[layout[i].name] = pose.dofs[i];
  j["joints"] = joints;
  return j.dump(2) + "\n";
}

void save_pose(const std::string& path, const ModelSpec& spec, const Pose& pose) {
  std::string text = pose_to_json(spec, pose);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw ModelError({path, 0, "pose"}, "cannot open for writing");
  out << text;
  if (!out) throw ModelError({path, 0, "pose"}, "write failed");
}

}  // namespace grove::model
