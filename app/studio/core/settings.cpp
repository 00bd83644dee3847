#include "app/studio/core/settings.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace grove::studio {

void Settings::add_recent(const std::string& path) {
  std::string p = path;
  std::error_code ec;
  auto abs = std::filesystem::absolute(path, ec);
  if (!ec) p = abs.lexically_normal().string();
  recent.erase(std::remove(recent.begin(), recent.end(), p), recent.end());
  recent.insert(recent.begin(), p);
  if (recent.size() > 10) recent.resize(10);
}

std::string default_settings_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/grove/studio.toml";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.config/grove/studio.toml";
}

Settings load_settings(const std::string& path, std::string* warning) {
  Settings s;
  if (!std::filesystem::exists(path)) return s;
  try {
    toml::table t = toml::parse_file(path);
    if (auto* a = t["recent"].as_array())
      for (auto& e : *a)
        if (auto v = e.value<std::string>()) s.recent.push_back(*v);
    s.author = t["author"].value_or(s.author);
    s.llm_base_url = t["llm"]["base_url"].value_or(s.llm_base_url);
    s.llm_model = t["llm"]["model"].value_or(s.llm_model);
    s.llm_key_env = t["llm"]["key_env"].value_or(s.llm_key_env);
    s.window_width = t["window"]["width"].value_or(s.window_width);
    s.window_height = t["window"]["height"].value_or(s.window_height);
    if (s.author != "offline" && s.author != "llm") s.author = "offline";
  } catch (const toml::parse_error& e) {
    if (warning) *warning = path + ": " + std::string(e.description()) + " (using defaults)";
    return Settings{};
  }
  return s;
}

std::string save_settings(const Settings& s, const std::string& path) {
  try {
    toml::table t;
    toml::array recent;
    for (auto& r : s.recent) recent.push_back(r);
    t.insert("recent", recent);
    t.insert("author", s.author);
    t.insert("llm", toml::table{{"base_url", s.llm_base_url},
                                {"model", s.llm_model},
                                {"key_env", s.llm_key_env}});
    t.insert("window", toml::table{{"width", s.window_width}, {"height", s.window_height}});
    std::filesystem::path p(path);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << "# Grove Studio settings (not a project). The LLM key is read from the environment\n"
             "# variable named by llm.key_env and never written here.\n"
          << t << "\n";
      if (!out) return "cannot write " + tmp;
    }
    std::filesystem::rename(tmp, path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace grove::studio
