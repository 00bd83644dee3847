// LiveInspector: the Joints panel, the contact markers and the fall indicator from the
// preview's executed frames. "Fallen" is the report's no-fall rule (engine/eval/no_fall.h,
// the same posture mode from the instruction), applied to each frame and, as the check
// itself, to everything since the preview started — one piece of code for the report and
// the studio. UI-free (core/); the Controller's worker thread feeds it the preview's frames.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/studio/core/studio_state.h"
#include "engine/eval/check_model.h"
#include "engine/eval/no_fall.h"
#include "engine/model/model_spec.h"

namespace grove::studio {

class LiveInspector {
 public:
  LiveInspector(std::shared_ptr<const model::ModelSpec> spec, const std::string& instruction,
                double control_dt);
  // The joint table at rest (names, limbs, limits) for a new preview.
  void reset(InspectView& out);
  // One executed frame: joint angles and targets, which bodies touch the floor (into
  // `contacts`, per body), the live no-fall rule and check, the fallen-but-rewarded warning.
  void frame(const std::vector<float>& body_states, const std::vector<double>& controls, float reward,
             InspectView& out, std::vector<uint8_t>* contacts);
  bool keeps_feet() const { return keeps_feet_; }

 private:
  std::shared_ptr<const model::ModelSpec> spec_;
  eval::SkillCheckModel m_;
  reward::PostureMode mode_;
  bool keeps_feet_ = true;
  eval::NoFallRule rule_;
  double dt_;
  std::vector<float> history_;  // executed frames since reset (bounded)
  int frames_ = 0;
  std::vector<int> dof_of_actuator_;  // index into the joint angles' dofs, or -1
};

}  // namespace grove::studio
