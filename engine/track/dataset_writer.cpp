#include "engine/track/dataset_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"

namespace grove::track {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<float> dataset_row(const TrackEnv& env, const std::vector<float>& a) {
  std::vector<float> r;
  r.reserve(kDatasetRowWidth);
  const robot::RobotRig& rig = env.rig();
  const robot::RootState root = rig.root();
  const std::vector<float> st = rig.world().body_states();
  for (int k = 0; k < 3; ++k) r.push_back((float)root.pos[k]);
  for (int k = 0; k < 4; ++k) r.push_back((float)root.quat[k]);
  for (int k = 0; k < 3; ++k) r.push_back(st[model::body_state::kLinVel + k]);
  for (int k = 0; k < 3; ++k) r.push_back((float)root.angvel_body[k]);
  for (int k = 0; k < 3; ++k) r.push_back((float)root.gravity_body[k]);
  for (double x : rig.q()) r.push_back((float)x);
  for (double x : rig.qd()) r.push_back((float)x);
  const std::vector<double>& qt = env.last_q_target();
  const double alpha = rig.robot().config.action_scale;
  for (size_t i = 0; i < qt.size(); ++i) r.push_back((float)((qt[i] - env.q_bar((int)i)) / alpha));
  for (double x : qt) r.push_back((float)x);
  static const char* kKeys[4] = {"left_wrist_yaw_link", "right_wrist_yaw_link", "left_ankle_roll_link", "right_ankle_roll_link"};
  for (const char* k : kKeys) {
    const int b = rig.spec().body_index(k);
    const float* s = st.data() + model::body_index((size_t)b) + model::body_state::kPos;
    const Vec3 p = to_local(root.quat, root.pos, {s[0], s[1], s[2]});
    for (int c = 0; c < 3; ++c) r.push_back((float)p[c]);
  }
  r.push_back((float)env.frame());
  r.push_back((float)rig.time());
  (void)a;
  if ((int)r.size() != kDatasetRowWidth) throw std::logic_error("dataset_row: " + std::to_string(r.size()) + " values");
  return r;
}

DatasetWriter::DatasetWriter(std::string dir, const TrackEnv& env, double fps)
    : dir_(std::move(dir)), joints_(env.rig().robot().joints), robot_(env.rig().spec().name), fps_(fps) {
  fs::create_directories(fs::path(dir_) / "rollouts");
}

void DatasetWriter::add(const Reference& clip, int rollout, uint64_t seed, const ClipOutcome& o, const RolloutTrace& t) {
  summary_.rollouts += 1;
  if (!o.success) return;
  summary_.successes += 1;
  summary_.kept_seconds += o.seconds;
  char name[64];
  std::snprintf(name, sizeof name, "_r%02d.f32", rollout);
  const std::string rel = "rollouts/" + clip.name + name;
  const std::string path = (fs::path(dir_) / rel).string(), tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    for (const auto& row : t.rows) out.write(reinterpret_cast<const char*>(row.data()), (std::streamsize)(row.size() * sizeof(float)));
    if (!out) throw std::runtime_error("writing '" + tmp + "' failed");
  }
  fs::rename(tmp, path);
  json e = {{"file", rel},           {"clip", clip.name},       {"source", clip.source},
            {"descriptions", clip.descriptions}, {"rollout", rollout}, {"seed", seed},
            {"frames", (int)t.rows.size()}, {"mean_keypoint_m", o.mean_keypoint_m}};
  episodes_.push_back(e.dump());
}

DatasetSummary DatasetWriter::finish(const std::vector<std::pair<std::string, std::string>>& settings) {
  summary_.success_rate = summary_.rollouts ? (double)summary_.successes / summary_.rollouts : 0.0;
  summary_.kept_hours = summary_.kept_seconds / 3600.0;
  json j;
  j["format"] = "grove-language-action";
  j["version"] = 1;
  j["robot"] = robot_;
  j["fps"] = fps_;
  j["joint_names"] = joints_;
  j["keypoint_names"] = {"left_wrist", "right_wrist", "left_ankle", "right_ankle"};
  j["row_width"] = kDatasetRowWidth;
  j["dtype"] = "float32 little-endian, row-major";
  j["columns"] = {{"root_pos", {0, 3}},     {"root_quat_wxyz", {3, 4}}, {"root_linvel_world", {7, 3}},
                  {"root_angvel_root", {10, 3}}, {"gravity_root", {13, 3}}, {"q", {16, 29}},  // lint: not a body state
                  {"qd", {45, 29}},          {"action", {74, 29}},       {"q_target", {103, 29}},
                  {"keypoints_root", {132, 12}}, {"ref_frame", {144, 1}}, {"time", {145, 1}}};
  j["action_definition"] = "q_target = action * action_scale + q_bar (seed 002 eq. 10)";
  json s = {{"clips", summary_.clips},       {"clips_with_success", summary_.clips_with_success},
            {"rollouts", summary_.rollouts}, {"successes", summary_.successes},
            {"success_rate", summary_.success_rate}, {"kept_seconds", summary_.kept_seconds},
            {"kept_hours", summary_.kept_hours}};
  for (const auto& kv : settings) s[kv.first] = kv.second;
  j["summary"] = s;
  json eps = json::array();
  for (const auto& e : episodes_) eps.push_back(json::parse(e));
  j["episodes"] = eps;
  const std::string path = (fs::path(dir_) / "index.json").string(), tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << j.dump(1) << "\n";
  }
  fs::rename(tmp, path);
  return summary_;
}

}  // namespace grove::track
