// Studio settings, kept apart from projects: ~/.config/grove/studio.toml (or
// $XDG_CONFIG_HOME/grove/studio.toml, or --settings FILE). Recent projects, the LLM endpoint
// settings and the window size. The API key itself is never stored: only the NAME of the
// environment variable that holds it.
#pragma once

#include <string>
#include <vector>

namespace grove::studio {

struct Settings {
  std::vector<std::string> recent;  // newest first, at most 10
  std::string author = "offline";
  std::string llm_base_url = "http://localhost:11434/v1";
  std::string llm_model = "llama3";
  std::string llm_key_env = "OPENAI_API_KEY";
  int window_width = 1280;
  int window_height = 720;

  void add_recent(const std::string& path);
};

std::string default_settings_path();
// Missing file: defaults. A malformed file: defaults, and `warning` says why.
Settings load_settings(const std::string& path, std::string* warning = nullptr);
// Creates the folder; atomic (tmp + rename). Returns "" or the error.
std::string save_settings(const Settings& s, const std::string& path);

}  // namespace grove::studio
