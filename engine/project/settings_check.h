// Meaning checks of a project's numeric settings (issue #21): every count, rate, discount and
// budget has a documented range, so a run that `grove check` accepts can start and finish
// (no discount of 2, no checkpoint every 0 iterations, no 2e9 evaluation episodes, no
// replay buffer larger than the memory budget). check_project() calls this.
#pragma once

#include <functional>
#include <string>

#include "engine/project/project_file.h"

namespace grove::project {

// Memory a run may plan for up front (replay buffers, networks), bytes.
inline constexpr double kMaxPlannedBytes = 8.0 * (1ull << 30);

// Calls bad(key, what) once per setting outside its range.
void check_settings(const Project& p, const std::function<void(const std::string&, const std::string&)>& bad);

}  // namespace grove::project
