// libFuzzer: the project file's TOML layer. check_toml_bounds() runs first, as in
// parse_project(); what it accepts must then parse with toml++ without exhausting the stack.
// (The schema binding on top, parse_project() / check_project(), links the whole engine and
// LibTorch; it is mutation-fuzzed by tests/engine/project/project_fuzz_test.cpp instead.)
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "engine/model/input_file.h"
#include "engine/model/toml_bounds.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    grove::model::check_toml_bounds(text, "fuzz.toml");
  } catch (const grove::model::InputFileError&) {
    return 0;
  }
  try {
    const std::string path = "fuzz.toml";
    toml::table t = toml::parse(text, path);
    std::ostringstream out;
    out << toml::toml_formatter(t);  // the writer recurses too
  } catch (const toml::parse_error&) {
  }
  return 0;
}
