// The error every project-file problem is reported with: what() reads
// "file:line: key: what was wrong" so a user can jump straight to it.
#pragma once

#include <stdexcept>

namespace grove::project {

struct ProjectError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace grove::project
