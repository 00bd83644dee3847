#include "app/cli/track_media.h"

#include <cstdio>
#include <set>

#include "app/cli/library_errors.h"
#include "app/cli/progress.h"
#include "engine/model/body_state.h"
#include "app/media/trajectory_video.h"

namespace grove::cli {

namespace {

constexpr double kRefOffsetY = 1.0;  // m, the reference stands this far to the tracked robot's left

// The model twice: the second copy (bodies "<name>_ref", no joints: it is only drawn) tinted.
model::ModelSpec doubled(const model::ModelSpec& s) {
  model::ModelSpec d = s;
  const int nb = (int)s.bodies.size();
  for (int b = 0; b < nb; ++b) {
    model::BodySpec c = s.bodies[b];
    c.name += "_ref";
    if (c.parent >= 0) c.parent += nb;
    c.joints.clear();
    c.geoms.clear();
    for (int g : s.bodies[b].geoms) {
      model::GeomSpec gg = s.geoms[g];
      gg.name += "_ref";
      gg.rgba = {0.35f, 0.55f, 0.95f, 1.0f};
      gg.contype = gg.conaffinity = 0;
      c.geoms.push_back((int)d.geoms.size());
      d.geoms.push_back(gg);
    }
    d.bodies.push_back(c);
  }
  return d;
}

}  // namespace

void write_track_sheets(const track::TrackSetup& s, const std::vector<int>& clips, const track::EvalSummary& ev,
                        const std::vector<track::RolloutTrace>& traces, const std::string& out, const std::string& backend,
                        bool quiet) {
  if (traces.size() != clips.size()) return;
  const model::ModelSpec two = doubled(*s.spec);
  guarded([&] {
    render::GlFrameSource gl(backend);
    std::set<std::string> done;
    for (size_t i = 0; i < clips.size(); ++i) {
      const track::ClipOutcome& o = ev.clips[i];
      if (done.count(o.source) || traces[i].body_states.empty()) continue;
      done.insert(o.source);
      const auto ref = track::reference_states(s, clips[i], traces[i].frames);
      std::vector<std::vector<float>> frames;
      for (size_t f = 0; f < traces[i].body_states.size(); ++f) {
        std::vector<float> st = traces[i].body_states[f];
        std::vector<float> r = ref[f];
        for (size_t b = 0; b * model::kBodyStateWidth < r.size(); ++b) r[model::body_index(b) + model::body_state::kPos + 1] += (float)kRefOffsetY;
        st.insert(st.end(), r.begin(), r.end());
        frames.push_back(std::move(st));
      }
      render::TrajectoryVideoRequest rq;
      rq.style = render::Style::Sim;
      rq.camera = "track";
      rq.width = 640, rq.height = 480;
      rq.fps = 25.0;
      rq.video_path = out + "/track_" + o.source + ".mp4";
      rq.sheet_path = out + "/track_" + o.source + "_sheet.png";
      char title[256];
      std::snprintf(title, sizeof title, "%s  tracked (front) | reference (blue)  %s  mean key err %.3f m", o.name.c_str(),
                    o.success ? "SUCCESS" : o.ended.c_str(), o.mean_keypoint_m);
      rq.sheet_title = title;
      for (int fr : traces[i].frames) rq.times.push_back(fr / 50.0);
      ProgressBar vb(!quiet);
      const render::TrajectoryVideo v = render::render_trajectory_video(gl, two, frames, rq, [&](int d, int t) { vb.update("video", d, t); });
      vb.finish();
      std::printf("sheet:    %s (%s, %d frames)\n", v.sheet_path.c_str(), o.source.c_str(), v.frames);
    }
  });
}

}  // namespace grove::cli
