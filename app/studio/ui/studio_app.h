// The studio's UI loop: window, command routing, script, panels, frame statistics.
#pragma once

#include <string>

#include "app/studio/ui/window.h"

namespace grove::studio {

struct AppOptions {
  std::string project;        // open at start ("" = none)
  std::string script;         // --script FILE
  int frames = 0;             // --frames N: exit after N frames (0 = run until closed)
  std::string report;         // --report ui.json: frame-time statistics
  std::string settings_path;  // --settings FILE ("" = ~/.config/grove/studio.toml)
  double max_fps = 60.0;      // --max-fps F: the UI loop's frame cap (0 = none)
  WindowOptions window;
};

// Returns the process exit code: 0 ok, 1 a script line failed, 4 no window/GL.
int run_studio(const AppOptions& options);

}  // namespace grove::studio
