// grove pose --library DIR [--library-out FILE] [--detector D] [--model walker16]: every image
// of DIR through the pose pipeline into a pose library (start poses of the walk task).
#include <filesystem>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/score_common.h"
#include "engine/env/pose_library.h"
#include "engine/model/model_loader.h"
#include "engine/pose/detector.h"
#include "engine/pose/pose_library_builder.h"
#include "engine/pose/tfjs_graph.h"

namespace grove::cli {

void run_pose_library(const std::string& dir, const std::string& out, const std::string& detector,
                      const std::string& model_name, const std::string& models_dir, float angle_conf,
                      float select_conf) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw CliError(kBadInput, dir + ": --library needs a folder of images");
  model::ModelSpec spec;
  try {
    spec = model::load_model(score_cli::model_path(model_name));
  } catch (const model::ModelError& e) {
    throw CliError(kBadInput, e.what());
  }
  pose::DetectorOptions d;
  d.models_dir = models_dir;
  pose::PoseOptions o;
  o.angle_threshold = angle_conf;
  o.select_threshold = select_conf;
  pose::LibraryBuild b;
  try {
    auto det = pose::make_detector(detector, d);
    b = pose::build_pose_library(dir, *det, spec, o);
  } catch (const pose::DetectorUnavailable& e) {
    throw CliError(kUnavailable, e.what());
  } catch (const pose::TfjsError& e) {
    throw CliError(kUnavailable, std::string("pose model: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw CliError(kUsage, e.what());
  }
  for (const pose::LibraryImage& i : b.images)
    std::cout << (i.used ? "  used     " : "  skipped  ") << fs::path(i.path).filename().string() << ": " << i.reason << "\n";
  if (b.library.poses.empty())
    throw CliError(kFailure, "no image of " + dir + " gave a usable pose (" + std::to_string(b.images.size()) + " files looked at)");
  const std::string path = out.empty() ? (fs::path(dir) / "pose_library.json").string() : out;
  try {
    env::write_pose_library(b.library, path);
  } catch (const std::exception& e) {
    throw CliError(kFailure, e.what());
  }
  std::cout << "pose library: " << b.library.poses.size() << " poses from " << b.images.size() << " images ("
            << detector << ", model " << spec.name << ") -> " << path << "\n";
}

}  // namespace grove::cli
