// The [track] section of a project file (engine/track/track_config.h: the G1 tracking policy and
// the language-action dataset), read beside the Project: `grove track` projects carry it, other
// commands do not know it. Kept out of Project itself so that adding it did not change the
// header every front-end file includes.
#pragma once

#include <string>

#include "engine/project/project_file.h"
#include "engine/track/track_config.h"

namespace grove::project {

struct TrackProject {
  Project project;            // everything but [track]
  track::TrackConfig track;   // defaults where the file has no [track]
};

// Same promises as load_project (file:line and dotted key in every error, unknown keys refused
// inside [track] too). The [track] tables are blanked before the rest is parsed as a Project, so
// line numbers in its errors stay right.
TrackProject load_track_project(const std::string& path);

}  // namespace grove::project
