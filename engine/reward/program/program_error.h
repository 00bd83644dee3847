// ProgramError: what went wrong with a reward program, at which stage and line.
#pragma once

#include <stdexcept>
#include <string>

namespace grove::reward {

struct ProgramError : std::runtime_error {
  ProgramError(const std::string& stage, const std::string& what, int line = 0)
      : std::runtime_error(what), stage(stage), line(line) {}
  // "normalize" | "compile" | "ops" | "run" | "check" | "timeout" | "memory" | "crash" | "sandbox"
  std::string stage;
  int line;  // original source line, 0 when unknown
};

}  // namespace grove::reward
