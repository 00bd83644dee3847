// grove pose: image (or OpenPose JSON) -> BODY_25 people -> main skeleton -> body-centric joint
// angles -> the 16-joint vector retargeted onto a model (seed 001 Task 1, test_module1.py).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/score_common.h"
#include "engine/model/model_loader.h"
#include "engine/pose/detector.h"
#include "engine/pose/image_load.h"
#include "engine/pose/openpose_json.h"
#include "engine/pose/pose_pipeline.h"
#include "engine/pose/tfjs_graph.h"
#include "render/image_io.h"

namespace grove::cli {

namespace {

namespace fs = std::filesystem;

struct PoseArgs {
  std::string input;
  std::string detector = "movenet-lightning";
  std::string model;  // "" = humanoid15 (walker16 with --library)
  std::string out;
  std::string image;  // background for keypoint files
  std::string keypoints_out;
  std::string models_dir;
  std::string openpose_dir;
  float angle_conf = 0.2f;
  float select_conf = 0.1f;
  bool json = false;
  std::string library;      // --library DIR: build a pose library instead (cmd_pose_library.cpp)
  std::string library_out;
};

bool is_keypoint_file(const PoseArgs& a) {
  return a.detector == "openpose-json" || fs::path(a.input).extension() == ".json";
}

void do_pose(const PoseArgs& a) {
  using namespace grove::pose;
  if (!a.library.empty()) {
    if (!a.input.empty()) throw CliError(kUsage, "give either an IMAGE or --library DIR, not both");
    run_pose_library(a.library, a.library_out, a.detector, a.model.empty() ? "walker16" : a.model,
                     a.models_dir, a.angle_conf, a.select_conf);
    return;
  }
  if (a.input.empty()) throw CliError(kUsage, "pose: an IMAGE (or --library DIR) is required");
  model::ModelSpec spec;
  const model::ModelSpec* specp = nullptr;
  const std::string model_name = a.model.empty() ? "humanoid15" : a.model;
  if (model_name != "none") {
    try {
      spec = model::load_model(score_cli::model_path(model_name));
    } catch (const model::ModelError& e) {
      throw CliError(kBadInput, e.what());
    }
    specp = &spec;
  }
  PoseOptions o;
  o.angle_threshold = a.angle_conf;
  o.select_threshold = a.select_conf;
  o.draw = !a.out.empty();
  PoseResult r;
  try {
    if (is_keypoint_file(a)) {
      cv::Mat bg;
      if (!a.image.empty()) bg = load_image(a.image);
      r = pose_from_people(read_openpose_json(a.input), bg, specp, o, a.input, "openpose-json");
    } else {
      cv::Mat img = load_image(a.input);
      DetectorOptions d;
      d.models_dir = a.models_dir;
      d.openpose_dir = a.openpose_dir;
      std::unique_ptr<PoseDetector> det = make_detector(a.detector, d);
      r = estimate_pose(img, *det, specp, o, a.input);
    }
  } catch (const ImageError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const KeypointFileError& e) {
    throw CliError(kBadInput, e.what());
  } catch (const DetectorUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const TfjsError& e) {
    throw CliError(kUnavailable, std::string("pose model: ") + e.what());
  } catch (const NoPersonError& e) {
    throw CliError(kFailure, e.what());
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, e.what());
  }
  if (!a.out.empty()) {
    try {
      render::write_png(a.out, r.debug);
    } catch (const std::exception& e) {
      throw CliError(kFailure, std::string("cannot write the debug image: ") + e.what());
    }
  }
  if (!a.keypoints_out.empty()) {
    std::ofstream f(a.keypoints_out);
    f << write_openpose_json(r.people) << "\n";
    if (!f) throw CliError(kFailure, "cannot write '" + a.keypoints_out + "'");
  }
  if (a.json) {
    std::cout << pose_result_json(r) << "\n";
  } else {
    std::cout << pose_result_text(r);
    if (!a.out.empty()) std::cout << "Saved debug image to " << a.out << "\n";
  }
}

}  // namespace

void add_pose_command(CLI::App& app) {
  auto a = std::make_shared<PoseArgs>();
  CLI::App* c = app.add_subcommand(
      "pose", "Pose from an image: BODY_25 keypoints, main person, joint angles, the 16-joint retarget vector");
  c->add_option("input", a->input, "image (PNG, JPEG, ...) or OpenPose JSON keypoint file (people[].pose_keypoints_2d)");
  std::string names;
  for (const std::string& n : pose::detector_names()) names += (names.empty() ? "" : " | ") + n;
  c->add_option("--detector", a->detector, names + " (a .json input always uses openpose-json)");
  c->add_option("--model", a->model, "model to retarget onto and clamp to (name in models/ or a file; 'none'; default humanoid15, walker16 with --library)");
  c->add_option("--out", a->out, "write the annotated debug image (PNG)");
  c->add_option("--image", a->image, "background image for the debug picture of a keypoint file");
  c->add_option("--keypoints-out", a->keypoints_out, "write every person's BODY_25 keypoints as OpenPose JSON");
  c->add_option("--models-dir", a->models_dir, "folder of the TFJS model files (default: the model store's human-models-3.0.4)");
  c->add_option("--openpose-dir", a->openpose_dir,
                 "openpose-caffe: OpenPose's models folder (with pose/body_25/pose_deploy.prototxt and the caffemodel)");
  c->add_option("--min-conf", a->angle_conf, "confidence an angle's points need (default 0.2)");
  c->add_option("--select-conf", a->select_conf, "confidence a point needs to count in the person box (seed: 0.1)");
  c->add_flag("--json", a->json, "print the whole result as JSON");
  c->add_option("--library", a->library,
                "build a pose library (walk task start poses) from every image of this folder; --model defaults to walker16");
  c->add_option("--library-out", a->library_out, "where the library JSON goes (default DIR/pose_library.json)");
  c->footer(
      "Exit codes: 3 for a missing, empty, truncated, non-image or too large file and for malformed keypoint JSON;\n"
      "1 when nobody is found; 4 when the detector's model files are missing (grove models install movenet).\n"
      "Angles are anatomical (flexion, forward pitch, abduction positive); see README 'Pose from an image'.");
  c->callback([a] { do_pose(*a); });
}

}  // namespace grove::cli
