// The closed-loop check without photos: a model (humanoid15) is drawn in known poses from
// varied cameras through the engine's FrameSource (render/ implements it: the studio style),
// the pictures go through a detector and the retarget, and the recovered joint values are
// compared with the drawn ones. Only joints whose motion plane faces the camera are scored:
// pitch joints (hip_y, knee, shoulder_y, elbow) of the near-side limbs in side views, the
// abduction joints (hip_x, shoulder_x) in front and back views. A single 2D view cannot
// measure the others (see README: Pose from an image).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/model/model_spec.h"
#include "engine/pose/detector.h"
#include "engine/reward/frame_source.h"

namespace grove::pose {

struct LoopCase {
  std::string name;
  std::map<std::string, double> joints_deg;  // model joint -> value (others at the defined pose)
  std::string camera = "ring:8";
  int view = 0;
  std::vector<std::string> scored;  // logical joints (seed names) scored in this view
};

// The built-in set for humanoid15: 24 poses, 12 side views and 12 front/back views.
std::vector<LoopCase> humanoid15_loop_cases();
// The same poses for a model with the seed's joint names (walker16: right_hip_pitch, right_hip_roll,
// ...; anatomical signs), or humanoid15's set for humanoid15. Throws std::invalid_argument for a
// model with neither.
std::vector<LoopCase> loop_cases_for(const model::ModelSpec& spec);

struct JointError {
  std::string logical;
  std::string model_joint;
  int scored = 0;       // cases where the angle was recovered and compared
  int missing = 0;      // cases where it should have been scored but was omitted
  double mean_abs_deg = 0;
  double max_abs_deg = 0;
};

struct LoopCaseResult {
  std::string name;
  std::string camera;
  int view = 0;
  bool detected = false;
  std::string error;                        // detection/angle failure
  std::map<std::string, double> truth_deg;  // scored joints: drawn value (model convention)
  std::map<std::string, double> found_deg;  // scored joints: recovered value
  std::string debug_png;                    // written when an output folder is given
  bool mirrored = false;                    // scored with left/right labels swapped
};

struct LoopReport {
  std::string detector;
  std::vector<LoopCaseResult> cases;
  std::vector<JointError> joints;  // seed order, only joints scored at least once or missing
  double mean_abs_deg = 0;         // over every scored comparison
  int comparisons = 0;
  int failed_cases = 0;
  int mirrored_cases = 0;
  double strict_sum_deg = 0;  // labels as detected (no mirroring)
  int strict_comparisons = 0;
};

struct LoopOptions {
  int size = 384;               // rendered frame (square)
  std::string style = "studio";
  std::string out_dir;          // renders and debug images when set
  bool mirror_tolerant = true;  // score a case with swapped left/right labels when that fits better
  std::function<void(int done, int total)> progress;
};

LoopReport run_closed_loop(const model::ModelSpec& spec, const std::vector<LoopCase>& cases, reward::FrameSource& frames,
                           PoseDetector& detector, const LoopOptions& options = {});

std::string loop_report_json(const LoopReport& r);

}  // namespace grove::pose
