#include "engine/project/settings_diff.h"

#include <map>
#include <sstream>
#include <utility>

#include "engine/model/input_file.h"
#include "engine/model/toml_bounds.h"
#include "engine/project/toml_binding.h"

namespace grove::project {
namespace {

// Leaf keys as dotted paths with their values printed as TOML, in document order.
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, node] : t) {
    const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* sub = node.as_table()) {
      flatten(*sub, path, out);
      continue;
    }
    std::ostringstream v;
    node.visit([&](const auto& n) { v << n; });
    out.emplace_back(path, v.str());
  }
}

}  // namespace

std::vector<std::string> settings_differences(const std::string& before_toml, const std::string& after_toml) {
  toml::table before, after;
  try {
    // The stored settings come from a run folder on disk: bounded like any project file.
    model::check_toml_bounds(before_toml, "stored settings");
    model::check_toml_bounds(after_toml, "settings");
    before = toml::parse(before_toml);
    after = toml::parse(after_toml);
  } catch (const toml::parse_error& e) {
    return {std::string("the stored settings do not parse (") + std::string(e.description()) + ")"};
  } catch (const model::InputFileError& e) {
    return {std::string("the stored settings are refused (") + e.what() + ")"};
  }
  std::vector<std::pair<std::string, std::string>> a, b;
  flatten(before, "", a);
  flatten(after, "", b);
  std::map<std::string, std::string> now(b.begin(), b.end());
  std::vector<std::string> out;
  for (const auto& [key, value] : a) {
    auto it = now.find(key);
    if (it != now.end() && it->second != value) out.push_back(key + ": " + value + " -> " + it->second);
  }
  return out;
}

}  // namespace grove::project
