#include "engine/project/track_section.h"

#include <sstream>

#include "engine/model/input_file.h"
#include "engine/model/toml_bounds.h"
#include "engine/project/toml_binding.h"

namespace grove::project {

TrackProject load_track_project(const std::string& path) {
  std::string text;
  try {
    text = model::read_input_file(path, model::kMaxTomlBytes, "project file");
  } catch (const model::InputFileError& e) {
    throw ProjectError(e.what());
  }
  if (text.find('\0') != std::string::npos) throw ProjectError(path + ": not a text file (contains NUL bytes)");
  TrackProject out;
  toml::table table;
  try {
    table = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw ProjectError(msg.str());
  }
  if (const toml::node* n = table.get("track")) {
    const toml::table* t = n->as_table();
    if (!t) throw ProjectError(where(path, n) + ": track: expected a table ([track])");
    TomlReader reader(*t, path, "track");
    out.track.visit(reader);
    reader.reject_unknown();
  }
  // Blank the [track] and [track.*] tables (header to the next other header), keeping lines.
  std::istringstream in(text);
  std::string line, rest;
  bool inside = false;
  while (std::getline(in, line)) {
    size_t i = line.find_first_not_of(" \t");
    if (i != std::string::npos && line[i] == '[') {
      const std::string h = line.substr(i);
      inside = h.rfind("[track]", 0) == 0 || h.rfind("[track.", 0) == 0 || h.rfind("[[track", 0) == 0;
    }
    rest += (inside ? std::string() : line) + "\n";
  }
  out.project = parse_project(rest, path);
  return out;
}

}  // namespace grove::project
