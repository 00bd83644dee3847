// The error every project-file problem is reported with: what() reads
// "file:line: key: what was wrong" so a user can jump straight to it.
#pragma once

#include <stdexcept>

namespace grove::project {

struct ProjectError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A resource the run needs is not there (an LLM endpoint that does not answer): the CLI exits 4,
// not 3, because the project file itself is fine.
struct ResourceUnavailable : ProjectError {
  using ProjectError::ProjectError;
};

}  // namespace grove::project
