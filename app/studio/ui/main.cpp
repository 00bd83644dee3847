// grove-studio: the desktop studio (Dear ImGui + GLFW + the shared renderer).
//   grove-studio [PROJECT.toml] [--script FILE] [--frames N --report ui.json]
#include <CLI/CLI.hpp>

#include "app/studio/ui/studio_app.h"

int main(int argc, char** argv) {
  grove::studio::AppOptions o;
  CLI::App app{"grove-studio - the Grove Studio desktop app"};
  app.add_option("project", o.project, "project file to open");
  app.add_option("--script", o.script, "run the studio from a script (one command per line)");
  app.add_option("--frames", o.frames, "exit after N frames")->check(CLI::NonNegativeNumber);
  app.add_option("--report", o.report, "write frame-time statistics (JSON) on exit");
  app.add_option("--settings", o.settings_path, "settings file (default ~/.config/grove/studio.toml)");
  app.add_option("--width", o.window.width, "window width")->check(CLI::Range(320, 8192));
  app.add_option("--height", o.window.height, "window height")->check(CLI::Range(240, 8192));
  app.add_flag("--vsync", o.window.vsync, "wait for the display between frames");
  app.add_option("--max-fps", o.max_fps, "cap the UI's frame rate (0 = no cap; the viewport renders on its own thread)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  CLI11_PARSE(app, argc, argv);
  return grove::studio::run_studio(o);
}
