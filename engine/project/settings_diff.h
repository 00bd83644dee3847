// Differences between two TOML documents, key by key: what a resume reports when a checkpoint's
// project settings and the current project's disagree.
#pragma once

#include <string>
#include <vector>

namespace grove::project {

// "sim.seed: 1 -> 2" for every leaf key present in both documents with different values, in
// document order of `before`. Keys present in only one (a newer or older schema) are not
// differences. A document that does not parse is one difference that says so.
std::vector<std::string> settings_differences(const std::string& before_toml, const std::string& after_toml);

}  // namespace grove::project
