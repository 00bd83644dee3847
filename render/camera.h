// Cameras: where the eye is. All resolve to a CameraPose (eye, target, up, field of view).
// World is z up; characters face +x.
//   free     orbit (yaw, pitch, distance, target); default frames the whole scene
//   track    follows the root body (pelvis) from the front-right, at a distance from the
//            figure's size that steps back when a pose (raised arms, a kick) would leave the
//            frame: every geom's bounds stay inside it with a margin, at the image's aspect
//   ring:N   N viewpoints evenly around the character (view 0 in front), seed 000 uses 5
//   NAME     a camera from the model (MJCF convention: looks along -z, y up)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "render/scene.h"

namespace grove::render {

struct UnknownCamera : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct CameraPose {
  Vec3f eye{3, 0, 1};
  Vec3f target{0, 0, 1};
  Vec3f up{0, 0, 1};
  float fovy_deg = 45.0f;
  Mat4f view() const;
  // OpenGL clip-space projection.
  Mat4f projection(float aspect, float znear, float zfar) const;
};

struct OrbitCamera {
  float yaw_deg = 0.0f;     // 0 = eye on +x looking back at the target
  float pitch_deg = 10.0f;  // positive = above the target
  float distance = 3.0f;
  Vec3f target{0, 0, 1};
  float fovy_deg = 45.0f;
  CameraPose pose() const;
};

// An orbit that frames the scene's bounds from (yaw, pitch); aspect = width / height of the
// image (a tall image narrows the horizontal field).
OrbitCamera framing_orbit(const Scene& scene, float yaw_deg, float pitch_deg, float fovy_deg = 45.0f,
                          float aspect = 1.0f);
CameraPose track_camera(const Scene& scene, float aspect = 1.0f);
// The smallest distance from `target` along the orbit direction of (yaw, pitch) at which
// every corner of every body geom's bounds projects inside the central (1 - 2 margin) of
// an image of this aspect.
float fit_distance(const Scene& scene, const Vec3f& target, float yaw_deg, float pitch_deg, float fovy_deg,
                   float aspect, float margin);
CameraPose ring_camera(const Scene& scene, int count, int view, float aspect = 1.0f);
CameraPose model_camera(const model::ModelSpec& spec, const Scene& scene, int camera_index);

// Every camera name valid for this model ("free", "track", "ring:N", then the model's own,
// less any named like a built-in: those are shadowed).
std::vector<std::string> camera_names(const model::ModelSpec& spec);
// "ring:5" -> 5; not a ring -> 0; malformed ring ("ring:0", "ring:x") -> UnknownCamera.
int ring_count(const std::string& name);
// Resolves a camera name (view picks the viewpoint of a ring). Unknown -> UnknownCamera listing
// the valid names.
// aspect: width / height of the image the camera is for (framing keeps the body inside it).
CameraPose resolve_camera(const std::string& name, int view, const model::ModelSpec& spec,
                          const Scene& scene, float aspect = 1.0f);

}  // namespace grove::render
