// estimate_pose and its reports.
#include "engine/pose/pose_pipeline.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/pose/debug_image.h"

namespace grove::pose {

using nlohmann::json;

PoseResult pose_from_people(std::vector<Person> people, const cv::Mat& bgr, const model::ModelSpec* spec,
                            const PoseOptions& o, const std::string& source, const std::string& detector) {
  PoseResult r;
  r.source = source;
  r.detector = detector;
  r.width = bgr.cols, r.height = bgr.rows;
  r.people = std::move(people);
  std::optional<MainSkeleton> main = select_main_skeleton(r.people, o.select_threshold);
  if (!main)
    throw NoPersonError(r.people.empty() ? "no person found in '" + source + "' (detector " + detector + ")"
                                         : "no usable person in '" + source + "': " + std::to_string(r.people.size()) +
                                               " detected, none with a keypoint at confidence >= " +
                                               std::to_string(o.select_threshold));
  r.main = *main;
  r.angles = compute_joint_angles(r.main.person, o.angle_threshold);
  r.retarget = retarget(r.angles, spec);
  if (o.draw) {
    cv::Mat canvas = bgr;
    if (canvas.empty()) {
      int w = 64, h = 64;
      for (const Person& p : r.people)
        for (const Keypoint& k : p.kp)
          if (k.c > 0) w = std::max(w, int(k.x) + 32), h = std::max(h, int(k.y) + 32);
      canvas = cv::Mat(std::min(h, 4096), std::min(w, 4096), CV_8UC3, cv::Scalar(255, 255, 255));
    }
    r.debug = draw_debug_image(canvas, r.people, &r.main, &r.angles, o.select_threshold);
  }
  return r;
}

PoseResult estimate_pose(const cv::Mat& bgr, PoseDetector& detector, const model::ModelSpec* spec,
                         const PoseOptions& o, const std::string& source) {
  return pose_from_people(detector.detect(bgr), bgr, spec, o, source, detector.name());
}

std::string pose_result_json(const PoseResult& r) {
  json j;
  j["source"] = r.source;
  j["detector"] = r.detector;
  j["image"] = {{"width", r.width}, {"height", r.height}};
  j["people"] = json::array();
  for (const Person& p : r.people) {
    json k = json::array();
    for (const Keypoint& q : p.kp) k.push_back({q.x, q.y, q.c});
    j["people"].push_back({{"score", p.score}, {"body25", k}});
  }
  j["selected"] = {{"index", r.main.index},
                   {"box", {r.main.box.x0, r.main.box.y0, r.main.box.x1, r.main.box.y1}},
                   {"confidence_sum", r.main.confidence_sum},
                   {"confident_points", r.main.confident_points}};
  if (r.angles.frame) {
    const BodyFrame& f = *r.angles.frame;
    j["frame"] = {{"origin", {f.origin_x, f.origin_y}}, {"up", {f.up_x, f.up_y}}, {"lateral", {f.lat_x, f.lat_y}},
                  {"torso_length", f.torso_length}, {"facing", f.facing}, {"left_side", f.left_side},
                  {"frontalness", f.frontalness}, {"view", f.view}};
  } else {
    j["frame"] = nullptr;
    j["frame_failure"] = r.angles.failure;
  }
  j["angles"] = json::object();
  for (const auto& [n, v] : r.angles.radians) j["angles"][n] = {{"rad", v}, {"deg", v * 180.0 / M_PI}};
  j["omitted"] = r.angles.omitted;
  json ents = json::array();
  for (const RetargetEntry& e : r.retarget.entries) {
    json x = {{"name", e.logical}, {"present", e.present}, {"raw", e.raw}, {"clamped", e.clamped}};
    if (!e.model_joint.empty()) {
      x["model_joint"] = e.model_joint;
      x["model_value"] = e.model_value;
      x["was_clamped"] = e.was_clamped;
      if (e.limited) x["limits"] = {e.lo, e.hi};
    }
    ents.push_back(x);
  }
  j["retarget"] = {{"order", ents}, {"theta_raw", r.retarget.theta_raw}, {"theta", r.retarget.theta},
                   {"mapped", r.retarget.mapped}};
  return j.dump(2);
}

std::string pose_result_text(const PoseResult& r) {
  std::ostringstream s;
  char buf[256];
  s << "Detector: " << r.detector << " (" << r.people.size() << " person(s))\n";
  s << "Selected person index: " << r.main.index << "\n";
  std::snprintf(buf, sizeof buf, "BBox: %.1f, %.1f, %.1f, %.1f\n", r.main.box.x0, r.main.box.y0, r.main.box.x1, r.main.box.y1);
  s << buf;
  std::snprintf(buf, sizeof buf, "Confidence sum: %.4f (%d points >= threshold)\n", r.main.confidence_sum,
                r.main.confident_points);
  s << buf;
  if (r.angles.frame) {
    const BodyFrame& f = *r.angles.frame;
    std::snprintf(buf, sizeof buf, "Body frame: view %s (frontalness %.2f), facing %+d, torso %.1f px\n", f.view.c_str(),
                  f.frontalness, f.facing, f.torso_length);
    s << buf;
  } else {
    s << "Body frame: none (" << r.angles.failure << "); no angles\n";
  }
  s << "Estimated angles:\n";
  for (const std::string& n : seed_joint_order()) {
    auto it = r.angles.radians.find(n);
    if (it != r.angles.radians.end()) {
      std::snprintf(buf, sizeof buf, "  %-21s %+8.4f rad (%+7.1f deg)\n", n.c_str(), it->second, it->second * 180 / M_PI);
      s << buf;
    } else {
      auto om = r.angles.omitted.find(n);
      s << "  " << n << ": omitted (" << (om != r.angles.omitted.end() ? om->second : "no body frame") << ")\n";
    }
  }
  s << "Theta (raw, seed order):";
  for (float v : r.retarget.theta_raw) std::snprintf(buf, sizeof buf, " %.4f", v), s << buf;
  s << "\nTheta (clamped to the model's limits):";
  for (float v : r.retarget.theta) std::snprintf(buf, sizeof buf, " %.4f", v), s << buf;
  s << "\nModel joints (" << r.retarget.mapped << "/16 mapped):\n";
  for (const RetargetEntry& e : r.retarget.entries) {
    if (e.model_joint.empty()) {
      s << "  " << e.logical << ": not in the model\n";
      continue;
    }
    std::snprintf(buf, sizeof buf, "  %-21s -> %-17s %+7.1f deg%s\n", e.logical.c_str(), e.model_joint.c_str(),
                  e.model_value * 180 / M_PI + 0.0, e.was_clamped ? " (clamped)" : "");
    s << buf;
  }
  return s.str();
}

}  // namespace grove::pose
