#include "engine/project/pose_source.h"

#include <filesystem>

#include "engine/pose/detector.h"
#include "engine/pose/image_load.h"
#include "engine/pose/pose_pipeline.h"
#include "engine/pose/pose_reward.h"
#include "engine/pose/tfjs_graph.h"
#include "engine/reward/program/reward_inputs.h"

namespace grove::project {

PoseSource pose_reward_source(const Project& p, const model::ModelSpec& spec) {
  const std::string path = p.resolve(p.task.pose_image);
  const std::string key = p.file + ": task.pose_image: ";
  pose::PoseResult r;
  try {
    cv::Mat img = pose::load_image(path);
    std::unique_ptr<pose::PoseDetector> det = pose::make_detector(p.task.pose_detector);
    pose::PoseOptions o;
    o.draw = false;
    r = pose::estimate_pose(img, *det, &spec, o, path);
  } catch (const pose::ImageError& e) {
    throw ProjectError(key + e.what());
  } catch (const pose::NoPersonError& e) {
    throw ProjectError(key + e.what());
  } catch (const pose::DetectorUnavailable& e) {
    throw ResourceUnavailable(key + e.what());
  } catch (const pose::TfjsError& e) {
    throw ResourceUnavailable(key + "pose model: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ProjectError(p.file + ": task.pose_detector: " + e.what());
  }
  PoseSource out;
  const std::string name = std::filesystem::path(path).filename().string();
  try {
    out.source = pose::pose_hold_program(r.retarget, reward::reward_model_info(spec), name);
  } catch (const std::invalid_argument& e) {
    throw ProjectError(key + e.what());
  }
  int used = 0;
  for (const auto& e : r.retarget.entries) used += e.present && !e.model_joint.empty() ? 1 : 0;
  out.provenance = "pose of " + path + " (" + p.task.pose_detector + ", " + std::to_string(r.people.size()) +
                   " people, main person " + std::to_string(r.main.confident_points) + " confident points, " +
                   std::to_string(used) + " angles on " + spec.name + ")";
  return out;
}

}  // namespace grove::project
