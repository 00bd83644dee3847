// The check of a run by name (nullptr when the run has none), for the motion tests.
#pragma once

#include <string>
#include <vector>

#include "engine/eval/skill_checks.h"

namespace grove::project::testing {

inline const eval::SkillCheck* find_check(const std::vector<eval::SkillCheck>& checks, const std::string& name) {
  for (const auto& c : checks)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace grove::project::testing
