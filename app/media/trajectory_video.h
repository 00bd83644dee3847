// A trajectory of body states -> an MP4 (read back and checked) plus a contact
// sheet of evenly spaced frames. Shared by `grove render --states`, `grove run`'s
// result videos and the studio's "record video".
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "render/frame_source_gl.h"
#include "render/scene.h"

namespace grove::render {

struct TrajectoryVideo {
  std::string video_path;
  std::string sheet_path;   // empty when not asked for
  std::string codec;        // avc1 | mp4v
  int frames = 0;
  int width = 0, height = 0;
};

struct TrajectoryVideoRequest {
  Style style = Style::Sim;
  std::string camera = "track";
  int view = 0;
  int width = 640, height = 480;
  double fps = 30.0;
  int every = 1;                 // render every Nth frame
  SceneOptions overlays;
  std::string video_path;        // .mp4
  std::string sheet_path;        // .png, "" = no contact sheet
  std::string sheet_title;
  std::vector<double> times;     // per frame, for captions (optional)
};

// The frames a contact sheet shows, of those rendered (every `every`th): 12 evenly spaced, and
// for a trajectory that leaves the floor (the root body >= 0.05 m above its first height at a
// rendered frame) its highest frame in place of the nearest of those, captioned "peak": 0.87 s
// apart, the cells missed a jump's 0.25 s flight and the jump looked like standing (gallery of
// 2026-12-25). peak = the highest frame's index when it was put in, else SIZE_MAX.
struct SheetFrames {
  std::vector<size_t> frames;
  size_t peak = static_cast<size_t>(-1);
};
SheetFrames sheet_frames(const std::vector<std::vector<float>>& frames, size_t every);

// frames: one [bodies x kBodyStateWidth] state vector each. Throws std::runtime_error when the
// video does not read back with the frame count and size written.
TrajectoryVideo render_trajectory_video(GlFrameSource& gl, const model::ModelSpec& spec,
                                        const std::vector<std::vector<float>>& frames,
                                        const TrajectoryVideoRequest& request,
                                        const std::function<void(int, int)>& progress = {});

}  // namespace grove::render
