// The studio's panels: free functions over the view they are given plus a little UI-local
// scratch state (text being typed, the camera being dragged). A panel never touches the
// Controller or an engine object: every action becomes a Command pushed onto `cmds`.
// The app decides where each panel goes (window, tab); a panel only draws its content.
#pragma once

#include <string>

#include "app/panels/trace_plot.h"
#include "app/studio/core/commands.h"
#include "app/studio/core/studio_state.h"

namespace grove::panels {

using studio::Commands;

// ---- viewport ----
// The UI loop's own frame by part (ms, smoothed), for the viewport's timings overlay.
struct UiFrameTimes {
  double fps = 0;          // frames per second
  double layout_ms = 0;    // events, panels (ImGui frame building)
  double upload_ms = 0;    // the viewport image into its texture
  double draw_ms = 0;      // the blit and ImGui's draw lists
  double swap_ms = 0;      // presenting the back buffer
  double idle_ms = 0;      // sleeping to the frame cap
};

struct ViewportUi {
  std::string style = "sim";  // sim | studio
  bool skeleton = false, contacts = false, com = false;
  bool forces = false;        // the simulator's contact points and force arrows
  bool support = false;       // the support polygon and the CoM's ground projection
  std::string camera = "free";  // free | track | a model camera
  // Orbit camera (free), driven by the mouse: left drag orbits, right/middle drag pans, wheel zooms.
  float yaw_deg = 35.0f, pitch_deg = 12.0f, distance = 0.0f;  // distance 0: frame the scene
  float target[3] = {0, 0, 0.9f};
  bool target_set = false;
  // Where the image goes (pixels), written by the panel for the next frame's render.
  int want_width = 0, want_height = 0;
  unsigned texture = 0;          // the last rendered viewport image (GL texture name)
  int tex_width = 0, tex_height = 0;
  bool flip_v = false;           // true when the texture's rows are bottom-up (GL framebuffer)
  // Where the panel placed the image this frame (window pixels, top-left origin); the app
  // blits the texture there under the UI instead of sampling it (much cheaper in software GL).
  bool blit = true;
  float image_x = 0, image_y = 0, image_w = 0, image_h = 0;  // image_w 0: not shown
  std::string render_status;     // "" or why the viewport cannot render
  double render_ms = 0.0;        // the last viewport image's render time (its own thread)
  int render_width = 0, render_height = 0;  // its internal resolution (lower while moving)
  bool interactive = false;      // the last image was drawn in the interactive quality (moving)
  // The last image by part (ms): scene building, shadow pass, draw, MSAA resolve, read-back on
  // the viewport's thread; the texture upload on the UI thread.
  struct Parts {
    double scene = 0, shadow = 0, draw = 0, resolve = 0, read_back = 0, upload = 0;
  } parts;
  double images_per_second = 0;  // finished viewport images per second (smoothed)
  bool info = true;              // the info overlay (time, frame rates, planner)
  bool timings = true;           // the per-part frame times in the info overlay
  float overlay_w = 0, overlay_avail_w = 0;  // the info overlay's width and the image's (layout check)
};
// `inspect` feeds the info overlay and the fall banner drawn over the image; `frame` is the
// studio's own frame rate and its parts.
void ViewportPanel(const studio::ViewportView& view, const studio::PreviewView& sim,
                   const studio::InspectView& inspect, const UiFrameTimes& frame, ViewportUi& ui,
                   Commands* cmds);

// ---- instruction ----
struct InstructionUi {
  std::string text;
  std::string author = "offline";
  std::string base_url, model, key_env;
  bool synced = false;  // copied from the view once (and after each open)
  std::string synced_file;
  std::string seen_instruction;  // the view's instruction last copied into the box
  std::string seen_author;
  float content_h = 0.0f;        // the panel's height last frame (the layout sizes its window)
  bool editing = false;          // the box had the keyboard last frame (a sync would eat the typing)
};
void InstructionPanel(const studio::InstructionView& view, const studio::ProjectView& project,
                      InstructionUi& ui, Commands* cmds);

// ---- reward ----
struct RewardUi {
  std::string editor;
  uint64_t editor_version = ~0ull;  // the view's source_version copied into the editor
  bool edited = false;
  bool show_editor = true;
  TracePlotUi components_plot, total_plot;
};
void RewardPanel(const studio::RewardView& view, RewardUi& ui, Commands* cmds);

// ---- preview (settings, the planner's costs) ----
struct PreviewUi {
  TracePlotUi cost_plot;
};
void PreviewPanel(const studio::PreviewView& view, PreviewUi& ui, Commands* cmds);

// ---- joints: angles, PD targets and limits per limb; action traces ----
struct JointsUi {
  std::string group;  // the limb whose action traces are plotted ("" = the first)
  TracePlotUi action_plot;
};
void JointsPanel(const studio::InspectView& view, JointsUi& ui);

// ---- training ----
struct TrainingUi {
  uint64_t settings_version = ~0ull;  // the view's settings last copied into the fields
  int64_t iterations = 200;
  int num_envs = 1;
  double learning_rate = 3e-4;
  int steps_per_iteration = 32;  // env steps per env each iteration (PPO rollout_steps)
  TracePlotUi return_plot, components_plot;
};
void TrainingPanel(const studio::TrainingView& view, TrainingUi& ui, Commands* cmds);

// ---- scoring ----
struct ScoringUi {
  unsigned textures[2] = {0, 0};  // compare-styles images (uploaded by the app)
  uint64_t uploaded_version = 0;
  bool details = false;       // the missing scorer's full message, unfolded
  std::string install_hint;   // after "install": the command, copied to the clipboard
  TracePlotUi score_plot;
};
void ScoringPanel(const studio::ScoringView& view, ScoringUi& ui, Commands* cmds);

// ---- export ----
struct ExportUi {
  std::string screenshot = "studio.png";
  std::string video = "preview.mp4";
  float video_seconds = 4.0f;
  std::string sheet = "contact_sheet.png";
};
void ExportPanel(const studio::ExportView& view, ExportUi& ui, Commands* cmds);

// ---- project ----
struct ProjectUi {
  std::string open_path;
  std::string save_as_path;
};
void ProjectPanel(const studio::ProjectView& view, ProjectUi& ui, Commands* cmds);
// The File menu of the main menu bar (new / open recent / save).
void ProjectMenu(const studio::ProjectView& view, Commands* cmds);

// ---- log ----
struct LogUi {
  bool info = true, warnings = true, errors = true, llm = true;
  size_t seen = 0;
};
void LogPanel(const std::vector<studio::LogLine>& log, LogUi& ui);

// ---- shared widgets (plot_widgets.cpp) ----
// A labelled ImGui::PlotLines over a ring buffer, with its current value and range.
void PlotRing(const char* label, const studio::Ring& ring, float height = 40.0f,
              const char* unit = "");
// Puts the next item, `width` pixels wide, on the current row when it fits there, else on a
// new row (rows of chips and toolbars wrap instead of running past the window's edge).
void SameLineIfFits(float width);
// Grey text saying why a part is missing (when `why` is not empty); returns true if shown.
bool Unavailable(const std::string& why);

}  // namespace grove::panels
