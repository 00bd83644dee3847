// Parts: scoring (engine/reward/score), compare styles, video, contact sheet, and a render
// batch (render::run_batch, as `grove render --batch`). Off-screen frames come from render::GlFrameSource (OSMesa) on the
// Controller's thread, never from the window's context.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/studio/core/live_inspector.h"
#include "app/studio/parts/parts.h"
#include "engine/plan/preview.h"
#include "engine/project/run_folder.h"
#include "engine/project/session.h"
#include "engine/reward/score/scorer.h"
#include "engine/sim/state_csv.h"
#include "render/contact_sheet.h"
#include "render/frame_source_gl.h"
#include "render/image_io.h"
#include "app/media/render_job.h"
#include "render/video_writer.h"

namespace grove::studio {

namespace fs = std::filesystem;

struct Parts::Recording {
  std::unique_ptr<render::VideoWriter> writer;
  std::string path, style;
  double seconds = 0;
  double fps = 30;
  int target_frames = 1;  // seconds x fps: the video is that long, however fast the preview runs
  uint64_t last_version = 0;
};

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

// Construction and destruction here, where every owned type is complete.
std::unique_ptr<EngineParts> make_engine_parts(LogFn log) { return std::make_unique<Parts>(std::move(log)); }

Parts::Parts(LogFn log) : log_(std::move(log)) {}

Parts::~Parts() {
  if (session_) session_->shutdown();
  if (batch_.joinable()) batch_.join();
}

render::GlFrameSource& Parts::frames() {
  if (!frames_) frames_ = std::make_unique<render::GlFrameSource>();
  return *frames_;
}

void Parts::make_scorer(StudioState& st) {
  scorer_.reset();
  // The viewport's score uses the project's [scorer] settings, as `grove run` does (whether
  // or not [scorer] feeds R_V there).
  const reward::score::ScorerConfig& cfg = project().scorer.config;
  st.scoring.scorer = cfg.kind;
  try {
    reward::score::ScorerDeps deps;
    deps.frames = &frames();
    scorer_ = reward::score::make_scorer(cfg, deps);
    st.scoring.unavailable.clear();
    scorer_error_.clear();
    log_(Level::Info, "scorer " + cfg.kind + " ready");
  } catch (const std::exception& e) {
    scorer_error_ = std::string("scoring unavailable: ") + e.what();
    st.scoring.unavailable = scorer_error_;
    log_(Level::Warning, scorer_error_);
  }
}

// Scores the viewport's pose every 2 s (a CLIP pass on the CPU costs a few hundred ms).
void Parts::poll_scoring(StudioState& st) {
  poll_recording(st);
  if (!scorer_ || !spec_ || st.viewport.body_states.empty()) return;
  double now = wall_now();
  if (last_score_time_ > 0 && now - last_score_time_ < 2.0) return;
  last_score_time_ = now;
  reward::score::ScoreBatch b;
  b.spec = spec_.get();
  b.instruction = st.instruction.instruction;
  b.n = 1;
  b.bodies = static_cast<int>(spec_->bodies.size());
  b.body_states = st.viewport.body_states;
  try {
    auto s = scorer_->score(b);
    if (!s.empty()) st.scoring.score.push(s[0]);
  } catch (const std::exception& e) {
    st.scoring.unavailable = std::string("scoring failed: ") + e.what();
  }
}

void Parts::compare_styles(StudioState& st) {
  if (!spec_ || st.viewport.body_states.empty()) throw std::runtime_error("no model loaded");
  std::vector<StyleFrame> out;
  for (const char* style : {"sim", "studio"}) {
    reward::FrameRequest rq;
    rq.style = style;
    rq.camera = "track";
    rq.width = 256;
    rq.height = 256;
    reward::Image img = frames().render(*spec_, st.viewport.body_states, rq);
    StyleFrame f;
    f.style = style;
    f.width = img.width;
    f.height = img.height;
    f.rgb = std::move(img.rgb);
    out.push_back(std::move(f));
  }
  // Scores of the same pose rendered each way, when the scorer renders (clip/chat).
  if (scorer_) {
    for (auto& f : out) {
      reward::score::ScoreBatch b;
      b.spec = spec_.get();
      b.instruction = st.instruction.instruction;
      b.n = 1;
      b.bodies = static_cast<int>(spec_->bodies.size());
      b.body_states = st.viewport.body_states;
      try {
        f.score = scorer_->score(b).at(0);
        f.scored = true;
      } catch (const std::exception&) {
      }
    }
  }
  st.scoring.compare = std::move(out);
  ++st.scoring.compare_version;
  log_(Level::Info, scorer_ ? "compared styles" : "compared styles (not scored: " + scorer_error_ + ")");
}

// The video holds `seconds` of simulated motion at the control rate: one frame per new
// executed state while the preview runs (the recording lasts as long as the preview needs
// to simulate them), or the still pose repeated when nothing moves it.
void Parts::record_video(const std::string& path, double seconds, StudioState& st) {
  if (!spec_) throw std::runtime_error("no model loaded");
  if (recording_) throw std::runtime_error("already recording " + recording_->path);
  if (!(seconds > 0) || seconds > 600) throw std::runtime_error("video length must be in (0, 600] seconds");
  auto r = std::make_unique<Recording>();
  r->path = path;
  r->seconds = seconds;
  r->fps = project().sim.control_hz > 0 ? project().sim.control_hz : 30.0;
  r->target_frames = std::max(1, static_cast<int>(std::lround(seconds * r->fps)));
  r->style = "studio";
  r->last_version = st.viewport.version - 1;  // the current state is the first frame
  r->writer = std::make_unique<render::VideoWriter>(path, 480, 360, r->fps);
  recording_ = std::move(r);
  st.exports.recording = true;
  st.exports.status = "recording " + path + " (" + std::to_string(recording_->target_frames) + " frames)";
  log_(Level::Info, st.exports.status);
}

void Parts::poll_recording(StudioState& st) {
  if (!recording_) return;
  auto& r = *recording_;
  const bool moving = session_ && session_->preview() && st.preview.on && st.preview.playing &&
                      st.viewport.source == "preview";
  reward::FrameRequest rq;
  rq.style = r.style;
  rq.camera = "track";
  rq.width = 480;
  rq.height = 360;
  try {
    if (st.viewport.version != r.last_version && !st.viewport.body_states.empty()) {
      r.last_version = st.viewport.version;
      r.writer->write(frames().render(*spec_, st.viewport.body_states, rq));
    } else if (!moving && !st.viewport.body_states.empty()) {
      // Nothing moves the character: the rest of the video is this pose.
      const reward::Image still = frames().render(*spec_, st.viewport.body_states, rq);
      while (r.writer->frames() < r.target_frames) r.writer->write(still);
    }
  } catch (const std::exception& e) {
    st.exports.status = std::string("video failed: ") + e.what();
    log_(Level::Error, st.exports.status);
    recording_.reset();
    std::error_code ec;
    fs::remove(r.path, ec);  // no half-written file
    st.exports.recording = false;
    return;
  }
  if (r.writer->frames() >= r.target_frames) finish_recording(st);
}

void Parts::finish_recording(StudioState& st) {
  if (!recording_) return;
  auto& r = *recording_;
  const int n = r.writer->frames();
  r.writer->close();
  outputs_.push_back(r.path);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d frames, %.2f s at %.0f fps", n, n / r.fps, r.fps);
  st.exports.status = "wrote " + r.path + " (" + buf + ")";
  log_(Level::Info, st.exports.status);
  recording_.reset();
  st.exports.recording = false;
}

void Parts::contact_sheet(const std::string& path, StudioState& st) {
  if (!spec_ || st.viewport.body_states.empty()) throw std::runtime_error("no model loaded");
  std::vector<render::SheetCell> cells;
  for (const char* style : {"sim", "studio"})
    for (int v = 0; v < 5; ++v) {
      reward::FrameRequest rq;
      rq.style = style;
      rq.camera = "ring:5";
      rq.view = v;
      rq.width = 224;
      rq.height = 224;
      cells.push_back({frames().render(*spec_, st.viewport.body_states, rq),
                       std::string(style) + " view " + std::to_string(v)});
    }
  render::write_png(path, render::contact_sheet(cells, 5, st.instruction.instruction));
  outputs_.push_back(path);
  st.exports.status = "wrote " + path;
  log_(Level::Info, st.exports.status);
}

// Writes the current pose as a one-row trajectory and renders it in both styles around a
// ring of cameras with render::run_batch (the code behind `grove render --batch`) on a
// thread of its own, into the run folder's renders/.
void Parts::render_batch(const project::Project& p, StudioState& st) {
  if (!spec_ || st.viewport.body_states.empty()) throw std::runtime_error("no model loaded");
  if (batch_running_) throw std::runtime_error("a render batch is already running");
  if (batch_.joinable()) batch_.join();
  fs::path out = project::RunFolder(project::RunFolder::studio_dir(p)).renders_dir();
  fs::create_directories(out);
  {
    std::vector<std::string> names;
    for (const auto& b : spec_->bodies) names.push_back(b.name);
    sim::StateCsvWriter csv((out / "current_states.csv").string(), names);
    csv.write(0, 0.0, st.viewport.body_states.data());
    csv.close();
  }
  render::BatchSpec spec;
  spec.model_path = fs::absolute(p.resolve(p.model.path)).string();
  spec.out_dir = (out / "images").string();
  spec.width = spec.height = 224;
  spec.styles = {render::Style::Sim, render::Style::Studio};
  spec.cameras = {"ring:5"};
  spec.trajectories.push_back({"studio", (out / "current_states.csv").string(), 1});
  batch_running_ = true;
  batch_ = std::thread([this, spec] {
    try {
      render::BatchResult r = render::run_batch(spec);
      batch_message_ = std::to_string(r.rendered) + " rendered, " + std::to_string(r.skipped) + " already there, " +
                       r.manifest;
      batch_rc_ = 0;
    } catch (const std::exception& e) {
      batch_message_ = e.what();
      batch_rc_ = 1;
    }
    batch_running_ = false;
  });
  outputs_.push_back(spec.out_dir);
  st.exports.status = "render batch running into " + spec.out_dir;
  log_(Level::Info, st.exports.status);
}

}  // namespace grove::studio
