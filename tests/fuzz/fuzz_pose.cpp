// libFuzzer: pose JSON files (--pose, task.target_pose) against a small articulated model.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/model/model_loader.h"
#include "engine/model/pose_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const grove::model::ModelSpec spec = grove::model::load_model_from_string(
      "<mujoco><worldbody><body name='root' pos='0 0 1'><freejoint/><geom size='0.1'/>"
      "<body name='a'><joint name='knee' range='-90 0'/><geom size='0.1'/></body>"
      "<body name='b'><joint name='neck' type='ball'/><geom size='0.1'/></body>"
      "</body></worldbody></mujoco>",
      "pose_model.xml");
  try {
    grove::model::Pose p =
        grove::model::pose_from_json(std::string(reinterpret_cast<const char*>(data), size), spec, "fuzz.json");
    (void)grove::model::pose_to_json(spec, p);
  } catch (const grove::model::ModelError&) {
  }
  return 0;
}
