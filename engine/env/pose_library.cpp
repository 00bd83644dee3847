#include "engine/env/pose_library.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/model/input_file.h"

namespace grove::env {

namespace {

using nlohmann::json;

std::vector<double> numbers(const json& j, const std::string& where, size_t n) {
  if (!j.is_array() || j.size() != n)
    throw PoseLibraryError(where + ": expected an array of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const json& x : j) {
    if (!x.is_number()) throw PoseLibraryError(where + ": not a number");
    const double d = x.get<double>();
    if (!std::isfinite(d)) throw PoseLibraryError(where + ": not finite");
    v.push_back(d);
  }
  return v;
}

}  // namespace

PoseLibrary read_pose_library(const std::string& path) {
  std::string text;
  try {
    text = model::read_input_file(path, model::kMaxTextFileBytes, "pose library");
  } catch (const model::InputFileError& e) {
    throw PoseLibraryError(e.what());
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw PoseLibraryError(path + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != "grove.pose_library")
    throw PoseLibraryError(path + ": key 'format': expected \"grove.pose_library\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    throw PoseLibraryError(path + ": key 'version': expected 1");
  PoseLibrary lib;
  if (j.contains("model") && j["model"].is_string()) lib.model = j["model"].get<std::string>();
  if (!j.contains("joint_map") || !j["joint_map"].is_array() || j["joint_map"].empty())
    throw PoseLibraryError(path + ": key 'joint_map': expected a non-empty array of joint names");
  for (const json& n : j["joint_map"]) {
    if (!n.is_string()) throw PoseLibraryError(path + ": key 'joint_map': names must be strings");
    lib.joint_map.push_back(n.get<std::string>());
  }
  const size_t n = lib.joint_map.size();
  if (!j.contains("poses") || !j["poses"].is_array() || j["poses"].empty())
    throw PoseLibraryError(path + ": key 'poses': expected a non-empty array");
  for (size_t i = 0; i < j["poses"].size(); ++i) {
    const json& p = j["poses"][i];
    const std::string where = path + ": poses[" + std::to_string(i) + "]";
    if (!p.is_object()) throw PoseLibraryError(where + ": expected an object");
    LibraryPose lp;
    lp.source = p.value("source", std::string());
    lp.detector = p.value("detector", std::string());
    if (!p.contains("theta")) throw PoseLibraryError(where + ": missing key 'theta'");
    lp.theta = numbers(p["theta"], where + ".theta", n);
    lp.theta_raw = p.contains("theta_raw") ? numbers(p["theta_raw"], where + ".theta_raw", n) : lp.theta;
    if (p.contains("present")) {
      if (!p["present"].is_array() || p["present"].size() != n)
        throw PoseLibraryError(where + ".present: expected an array of " + std::to_string(n) + " booleans");
      for (const json& b : p["present"]) {
        if (!b.is_boolean()) throw PoseLibraryError(where + ".present: expected booleans");
        lp.present.push_back(b.get<bool>());
      }
    } else {
      lp.present.assign(n, true);
    }
    lib.poses.push_back(std::move(lp));
  }
  return lib;
}

std::string pose_library_json(const PoseLibrary& lib) {
  json j;
  j["format"] = "grove.pose_library";
  j["version"] = 1;
  j["model"] = lib.model;
  j["joint_map"] = lib.joint_map;
  j["poses"] = json::array();
  for (const LibraryPose& p : lib.poses) {
    json q;
    q["source"] = p.source;
    q["detector"] = p.detector;
    q["theta"] = p.theta;
    q["theta_raw"] = p.theta_raw;
    q["present"] = p.present;
    j["poses"].push_back(q);
  }
  return j.dump(1);
}

void write_pose_library(const PoseLibrary& lib, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << pose_library_json(lib) << "\n";
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

}  // namespace grove::env
