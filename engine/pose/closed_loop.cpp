// run_closed_loop: draw known poses, detect, retarget, compare.
#include "engine/pose/closed_loop.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <optional>

#include "engine/model/kinematics.h"
#include "engine/pose/joint_angles.h"
#include "engine/pose/pose_pipeline.h"

namespace grove::pose {

namespace fs = std::filesystem;

namespace {

// Ring cameras orbit from +x (the character's front) counter-clockwise seen from above, so a
// view with the eye on +y sees the character's left side.
bool left_side_near(const std::string& camera, int view) {
  const int n = std::stoi(camera.substr(5));
  const double yaw = 2 * M_PI * view / n;
  return std::sin(yaw) > 0;
}

std::vector<std::string> side_scored(bool left) {
  const std::string s = left ? "left_" : "right_";
  return {s + "knee", s + "hip_pitch", s + "shoulder_pitch", s + "elbow"};
}

}  // namespace

std::vector<LoopCase> humanoid15_loop_cases() {
  using J = std::map<std::string, double>;
  const std::vector<std::pair<std::string, J>> side = {
      {"stride", {{"right_hip_y", -30}, {"left_hip_y", 20}, {"right_knee", 20}, {"left_knee", 45},
                  {"right_shoulder_y", 35}, {"left_shoulder_y", -35}, {"right_elbow", 25}, {"left_elbow", 40}}},
      {"arms_forward", {{"right_shoulder_y", -90}, {"left_shoulder_y", -90}}},
      {"right_knee_up", {{"right_hip_y", -80}, {"right_knee", 90}, {"right_elbow", 90}, {"left_elbow", 90},
                         {"right_shoulder_y", -20}, {"left_shoulder_y", -20}}},
      {"left_knee_up", {{"left_hip_y", -80}, {"left_knee", 90}, {"right_elbow", 90}, {"left_elbow", 90},
                        {"right_shoulder_y", -20}, {"left_shoulder_y", -20}}},
      {"reach_up", {{"right_shoulder_y", -150}, {"left_shoulder_y", -150}, {"right_elbow", 10}, {"left_elbow", 10}}},
      {"kick", {{"right_hip_y", -55}, {"left_hip_y", 10}, {"left_knee", 30}, {"right_shoulder_y", 30}, {"left_shoulder_y", -40}}},
      {"elbows_bent", {{"right_shoulder_y", -45}, {"left_shoulder_y", -45}, {"right_elbow", 110}, {"left_elbow", 110}}},
      {"lunge", {{"right_hip_y", -70}, {"right_knee", 70}, {"left_hip_y", 15}, {"left_knee", 20},
                 {"right_shoulder_y", 20}, {"left_shoulder_y", 20}}},
      {"arms_back", {{"right_shoulder_y", 45}, {"left_shoulder_y", 45}, {"right_elbow", 20}, {"left_elbow", 20}}},
      {"seated", {{"right_hip_y", -90}, {"left_hip_y", -90}, {"right_knee", 90}, {"left_knee", 90},
                  {"right_shoulder_y", -60}, {"left_shoulder_y", -60}, {"right_elbow", 30}, {"left_elbow", 30}}},
      {"guard", {{"right_shoulder_y", -60}, {"left_shoulder_y", -60}, {"right_elbow", 130}, {"left_elbow", 130},
                 {"right_knee", 15}, {"left_knee", 15}, {"right_hip_y", -15}, {"left_hip_y", -15}}},
      {"mixed", {{"right_shoulder_y", -120}, {"left_shoulder_y", 30}, {"right_hip_y", -40}, {"left_hip_y", 10},
                 {"right_knee", 60}, {"left_knee", 10}, {"right_elbow", 50}, {"left_elbow", 70}}},
  };
  const std::vector<std::pair<std::string, int>> side_cams = {
      {"ring:8", 2}, {"ring:8", 6}, {"ring:12", 3}, {"ring:12", 9}, {"ring:16", 4}, {"ring:16", 12},
      {"ring:10", 2}, {"ring:10", 8}, {"ring:16", 5}, {"ring:16", 11}, {"ring:12", 3}, {"ring:12", 9}};
  const std::vector<std::pair<std::string, J>> front = {
      {"t_pose", {{"right_shoulder_x", -90}, {"left_shoulder_x", 90}}},
      {"v_arms", {{"right_shoulder_x", -140}, {"left_shoulder_x", 140}}},
      {"asym_arms", {{"right_shoulder_x", -45}, {"left_shoulder_x", 120}}},
      {"star", {{"right_shoulder_x", -60}, {"left_shoulder_x", 60}, {"right_hip_x", -25}, {"left_hip_x", 25}}},
      {"legs_apart", {{"right_hip_x", -35}, {"left_hip_x", 35}, {"right_shoulder_x", -20}, {"left_shoulder_x", 20}}},
      {"one_arm_up", {{"right_shoulder_x", -160}, {"left_shoulder_x", 10}}},
      {"lean_left", {{"right_shoulder_x", -30}, {"left_shoulder_x", 75}, {"right_hip_x", -10}, {"left_hip_x", 30}}},
      {"wide_right", {{"right_shoulder_x", -110}, {"left_shoulder_x", 45}, {"right_hip_x", -40}, {"left_hip_x", 5}}},
      {"half_t", {{"right_shoulder_x", -75}, {"left_shoulder_x", 75}, {"right_hip_x", -20}, {"left_hip_x", 20}}},
      {"left_up", {{"right_shoulder_x", -10}, {"left_shoulder_x", 150}}},
      {"big_star", {{"right_shoulder_x", -135}, {"left_shoulder_x", 135}, {"right_hip_x", -30}, {"left_hip_x", 30}}},
      {"mixed_front", {{"right_shoulder_x", -50}, {"left_shoulder_x", 100}, {"right_hip_x", -15}, {"left_hip_x", 40}}},
  };
  const std::vector<std::pair<std::string, int>> front_cams = {
      {"ring:8", 0}, {"ring:8", 4}, {"ring:12", 0}, {"ring:12", 6}, {"ring:16", 1}, {"ring:16", 15},
      {"ring:10", 0}, {"ring:10", 5}, {"ring:16", 0}, {"ring:16", 8}, {"ring:12", 1}, {"ring:12", 11}};
  std::vector<LoopCase> out;
  for (size_t i = 0; i < side.size(); ++i) {
    LoopCase c{side[i].first, side[i].second, side_cams[i].first, side_cams[i].second, {}};
    c.scored = side_scored(left_side_near(c.camera, c.view));
    out.push_back(c);
  }
  for (size_t i = 0; i < front.size(); ++i) {
    LoopCase c{front[i].first, front[i].second, front_cams[i].first, front_cams[i].second,
               {"right_hip_abd", "left_hip_abd", "right_shoulder_abd", "left_shoulder_abd"}};
    out.push_back(c);
  }
  return out;
}

std::vector<LoopCase> loop_cases_for(const model::ModelSpec& spec) {
  if (model::dof_index(spec, "right_hip_y") >= 0) return humanoid15_loop_cases();
  if (model::dof_index(spec, "right_hip_pitch") < 0)
    throw std::invalid_argument("closed loop: model '" + spec.name +
                                "' has neither humanoid15's joints nor the seed's (right_hip_pitch, ...)");
  // humanoid15 joint -> seed joint and the sign between their conventions.
  auto convert = [](const std::string& j, double deg) -> std::pair<std::string, double> {
    const bool right = j.rfind("right_", 0) == 0;
    const std::string side = right ? "right_" : "left_", what = j.substr(side.size());
    if (what == "hip_y") return {side + "hip_pitch", -deg};
    if (what == "shoulder_y") return {side + "shoulder_pitch", -deg};
    if (what == "hip_x") return {side + "hip_roll", right ? -deg : deg};
    if (what == "shoulder_x") return {side + "shoulder_roll", right ? -deg : deg};
    if (what == "ankle_y") return {side + "ankle", -deg};
    return {j, deg};  // knee, elbow
  };
  std::vector<LoopCase> out = humanoid15_loop_cases();
  for (LoopCase& c : out) {
    std::map<std::string, double> j;
    for (const auto& [name, deg] : c.joints_deg) {
      auto [n, d] = convert(name, deg);
      j[n] = d;
    }
    c.joints_deg = j;
  }
  return out;
}

LoopReport run_closed_loop(const model::ModelSpec& spec, const std::vector<LoopCase>& cases, reward::FrameSource& frames,
                           PoseDetector& detector, const LoopOptions& o) {
  LoopReport rep;
  rep.detector = detector.name();
  std::map<std::string, JointError> acc;
  double sum = 0;
  if (!o.out_dir.empty()) fs::create_directories(o.out_dir);
  int done = 0;
  for (const LoopCase& c : cases) {
    LoopCaseResult res;
    res.name = c.name, res.camera = c.camera, res.view = c.view;
    std::vector<double> q = model::default_dof_positions(spec);
    for (const auto& [joint, deg] : c.joints_deg) {
      const int k = model::dof_index(spec, joint);
      if (k < 0) throw std::invalid_argument("closed loop case '" + c.name + "': model has no joint '" + joint + "'");
      q[k] = deg * M_PI / 180.0;
    }
    reward::FrameRequest req;
    req.style = o.style, req.camera = c.camera, req.view = c.view, req.width = o.size, req.height = o.size;
    reward::Image img = frames.render(spec, model::forward_kinematics(spec, q), req);
    cv::Mat rgb(img.height, img.width, CV_8UC3, img.rgb.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    PoseOptions po;
    po.draw = !o.out_dir.empty();
    try {
      PoseResult pr = pose_from_people(detector.detect(bgr), bgr, &spec, po, c.name, detector.name());
      res.detected = true;
      if (!pr.angles.frame) res.error = pr.angles.failure;
      // Recovered values in the model's convention, per logical joint (absent = omitted).
      auto found_of = [&](const std::string& logical, bool mirrored) -> std::optional<double> {
        std::string name = logical;
        if (mirrored) name = logical.rfind("right_", 0) == 0 ? "left_" + logical.substr(6) : "right_" + logical.substr(5);
        for (const RetargetEntry& x : pr.retarget.entries)
          if (x.logical == name && x.present && !x.model_joint.empty()) {
            // A mirrored label: same anatomical angle, written into this side's joint.
            const RetargetEntry* own = nullptr;
            for (const RetargetEntry& y : pr.retarget.entries)
              if (y.logical == logical) own = &y;
            const double sign = own ? own->sign : x.sign;
            double v = sign * x.raw;
            if (own && own->limited) v = std::clamp(v, own->lo, own->hi);
            return v * 180 / M_PI;
          }
        return std::nullopt;
      };
      auto truth_of = [&](const std::string& logical) -> std::optional<std::pair<std::string, double>> {
        for (const RetargetEntry& x : pr.retarget.entries)
          if (x.logical == logical && !x.model_joint.empty())
            return std::make_pair(x.model_joint, q[model::dof_index(spec, x.model_joint)] * 180 / M_PI);
        return std::nullopt;
      };
      // The studio mannequin has no face: a detector may label it as seen from the other
      // side. When allowed, a case is scored with its left/right labels swapped if that fits
      // better, and counted as mirrored.
      auto total = [&](bool mirrored) {
        double t = 0;
        for (const std::string& l : c.scored) {
          auto f = found_of(l, mirrored);
          auto tr = truth_of(l);
          if (f && tr) t += std::fabs(*f - tr->second);
        }
        return t;
      };
      res.mirrored = o.mirror_tolerant && total(true) < total(false);
      if (res.mirrored) ++rep.mirrored_cases;
      for (const std::string& logical : c.scored) {
        JointError& je = acc[logical];
        je.logical = logical;
        auto tr = truth_of(logical);
        if (!tr) continue;
        je.model_joint = tr->first;
        res.truth_deg[logical] = tr->second;
        auto f = found_of(logical, res.mirrored);
        if (!f) {
          ++je.missing;
          continue;
        }
        res.found_deg[logical] = *f;
        const double err = std::fabs(*f - tr->second);
        je.mean_abs_deg += err;
        je.max_abs_deg = std::max(je.max_abs_deg, err);
        ++je.scored;
        sum += err;
        ++rep.comparisons;
        // The strict score (labels as detected) is kept beside it.
        if (auto fs = found_of(logical, false)) rep.strict_sum_deg += std::fabs(*fs - tr->second), ++rep.strict_comparisons;
      }
      if (!o.out_dir.empty()) {
        res.debug_png = (fs::path(o.out_dir) / (std::to_string(done) + "_" + c.name + ".png")).string();
        cv::imwrite(res.debug_png, pr.debug);
        cv::imwrite((fs::path(o.out_dir) / (std::to_string(done) + "_" + c.name + "_render.png")).string(), bgr);
      }
    } catch (const NoPersonError& e) {
      res.error = e.what();
      for (const std::string& logical : c.scored) acc[logical].logical = logical, ++acc[logical].missing;
    }
    if (!res.detected || !res.error.empty()) ++rep.failed_cases;
    rep.cases.push_back(res);
    if (o.progress) o.progress(++done, int(cases.size()));
  }
  for (const std::string& n : seed_joint_order()) {
    auto it = acc.find(n);
    if (it == acc.end()) continue;
    JointError je = it->second;
    if (je.scored) je.mean_abs_deg /= je.scored;
    rep.joints.push_back(je);
  }
  rep.mean_abs_deg = rep.comparisons ? sum / rep.comparisons : 0;
  return rep;
}

std::string loop_report_json(const LoopReport& r) {
  nlohmann::json j;
  j["detector"] = r.detector;
  j["cases"] = nlohmann::json::array();
  for (const LoopCaseResult& c : r.cases) {
    nlohmann::json x = {{"name", c.name}, {"camera", c.camera}, {"view", c.view}, {"detected", c.detected},
                        {"truth_deg", c.truth_deg}, {"found_deg", c.found_deg}};
    if (!c.error.empty()) x["error"] = c.error;
    x["mirrored"] = c.mirrored;
    if (!c.debug_png.empty()) x["debug_png"] = c.debug_png;
    j["cases"].push_back(x);
  }
  j["joints"] = nlohmann::json::array();
  for (const JointError& e : r.joints)
    j["joints"].push_back({{"joint", e.logical}, {"model_joint", e.model_joint}, {"scored", e.scored},
                           {"missing", e.missing}, {"mean_abs_deg", e.mean_abs_deg}, {"max_abs_deg", e.max_abs_deg}});
  j["mean_abs_deg"] = r.mean_abs_deg;
  j["comparisons"] = r.comparisons;
  j["failed_cases"] = r.failed_cases;
  j["mirrored_cases"] = r.mirrored_cases;
  j["strict_mean_abs_deg"] = r.strict_comparisons ? r.strict_sum_deg / r.strict_comparisons : 0.0;
  j["target_deg"] = 15;
  return j.dump(2);
}

}  // namespace grove::pose
