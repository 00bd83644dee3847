// make_detector: the one table of detector names.
#include <filesystem>

#include "engine/pose/blazepose_detector.h"
#include "engine/pose/detector.h"
#include "engine/pose/human_models.h"
#include "engine/pose/movenet_detector.h"
#include "engine/pose/openpose_caffe_detector.h"
#include "engine/reward/score/model_store.h"

namespace grove::pose {

namespace fs = std::filesystem;

std::vector<std::string> detector_names() {
  return {"movenet-lightning", "movenet-thunder", "movenet-multipose", "blazepose-lite", "blazepose-full",
          "blazepose-heavy", "openpose-caffe", "openpose-json"};
}

std::string human_models_dir() { return default_human_models_dir(); }

std::unique_ptr<PoseDetector> make_detector(const std::string& name, const DetectorOptions& o) {
  const std::string dir = o.models_dir.empty() ? human_models_dir() : o.models_dir;
  auto need = [&](const std::string& file, const std::string& package) {
    const std::string p = (fs::path(dir) / file).string();
    if (!fs::exists(p) || !fs::exists(fs::path(p).replace_extension(".bin")))
      throw DetectorUnavailable("detector '" + name + "' needs " + p + " (and its .bin); install it with: grove models install " + package);
    return p;
  };
  if (name == "movenet-lightning" || name == "movenet-thunder" || name == "movenet-multipose") {
    const std::string v = name.substr(8);
    return std::make_unique<MoveNetDetector>(v, need(name + ".json", "movenet"), o.min_person_score);
  }
  if (name == "blazepose-lite" || name == "blazepose-full" || name == "blazepose-heavy") {
    return std::make_unique<BlazePoseDetector>(name.substr(10), need(name + ".json", "blazepose"),
                                               need("movenet-lightning.json", "movenet"));
  }
  if (name == "openpose-caffe") {
    // OpenPose's own folder layout: DIR/pose/body_25/pose_deploy.prototxt + pose_iter_584000.caffemodel.
    const std::string od =
        o.openpose_dir.empty() ? (fs::path(reward::score::default_models_dir()) / "openpose").string() : o.openpose_dir;
    const fs::path proto = fs::path(od) / "pose" / "body_25" / "pose_deploy.prototxt";
    const fs::path weights = fs::path(od) / "pose" / "body_25" / "pose_iter_584000.caffemodel";
    if (!fs::exists(proto) || !fs::exists(weights))
      throw DetectorUnavailable("detector 'openpose-caffe' needs " + proto.string() + " and " + weights.string() +
                                " (OpenPose's models folder; pass it with --openpose-dir); no OpenPose weights ship with Grove");
    return std::make_unique<OpenPoseCaffeDetector>(proto.string(), weights.string());
  }
  if (name == "openpose-json")
    throw std::invalid_argument("detector 'openpose-json' reads keypoint files, not images: pass the .json file as IMAGE");
  std::string list;
  for (const std::string& d : detector_names()) list += (list.empty() ? "" : ", ") + d;
  throw std::invalid_argument("unknown detector '" + name + "' (known: " + list + ")");
}

}  // namespace grove::pose
