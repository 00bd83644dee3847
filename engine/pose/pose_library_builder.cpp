#include "engine/pose/pose_library_builder.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "engine/pose/image_load.h"

namespace grove::pose {

namespace fs = std::filesystem;

LibraryBuild build_pose_library(const std::string& dir, PoseDetector& detector, const model::ModelSpec& spec,
                                const PoseOptions& options, int min_angles) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::invalid_argument(dir + ": not a folder of images");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  LibraryBuild out;
  out.library.model = spec.name;
  PoseOptions o = options;
  o.draw = false;
  for (const std::string& f : files) {
    LibraryImage li;
    li.path = f;
    try {
      PoseResult r = estimate_pose(load_image(f), detector, &spec, o, fs::path(f).filename().string());
      const Retarget& rt = r.retarget;
      std::vector<std::string> names;
      for (const RetargetEntry& e : rt.entries) {
        if (e.model_joint.empty())
          throw std::invalid_argument("model '" + spec.name + "' has no joint for '" + e.logical + "'");
        names.push_back(e.model_joint);
      }
      if (out.library.joint_map.empty()) out.library.joint_map = names;
      env::LibraryPose p;
      p.source = fs::path(f).filename().string();
      p.detector = detector.name();
      for (const RetargetEntry& e : rt.entries) {
        p.theta.push_back(e.model_value);
        p.theta_raw.push_back(e.sign * e.raw);
        p.present.push_back(e.present);
        li.angles_found += e.present ? 1 : 0;
      }
      if (li.angles_found < min_angles) {
        li.reason = "only " + std::to_string(li.angles_found) + " of 16 angles (" +
                    (r.angles.failure.empty() ? std::string("points not confident") : r.angles.failure) + ")";
      } else {
        li.used = true;
        li.reason = std::to_string(li.angles_found) + " of 16 angles, view " +
                    (r.angles.frame ? r.angles.frame->view : std::string("?"));
        out.library.poses.push_back(std::move(p));
      }
    } catch (const NoPersonError& e) {
      li.reason = std::string("no person: ") + e.what();
    } catch (const ImageError& e) {
      li.reason = std::string("not a usable image: ") + e.what();
    }
    out.images.push_back(li);
  }
  return out;
}

}  // namespace grove::pose
