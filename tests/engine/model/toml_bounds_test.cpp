// TOML is bounded before toml++ parses it (issue #21): a dotted key of 100,000 parts
// overflowed toml++'s recursion (SIGSEGV). Depth and size are refused with the line.
#include "engine/model/toml_bounds.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/model/input_file.h"

using grove::model::check_toml_bounds;
using grove::model::InputFileError;
namespace fs = std::filesystem;

namespace {

std::string bounds_error(const std::string& text, int depth = grove::model::kMaxTomlDepth) {
  try {
    check_toml_bounds(text, "t.toml", grove::model::kMaxTomlBytes, depth);
  } catch (const InputFileError& e) {
    return e.what();
  }
  return "";
}

std::string dotted(int parts) {
  std::string k = "a";
  for (int i = 1; i < parts; ++i) k += ".a";
  return k;
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

}  // namespace

TEST(TomlBounds, HundredThousandPartDottedKeyIsRefusedWithItsLine) {
  std::string e = bounds_error("schema = 1\n\n" + dotted(100000) + " = 1\n");
  EXPECT_NE(e.find("t.toml:3:"), std::string::npos) << e.substr(0, 300);
  EXPECT_NE(e.find("nests deeper than 64"), std::string::npos) << e.substr(0, 300);
}

TEST(TomlBounds, DepthCountsEveryKind) {
  EXPECT_EQ(bounds_error(dotted(64) + " = 1\n"), "");
  EXPECT_NE(bounds_error(dotted(65) + " = 1\n"), "");
  EXPECT_NE(bounds_error("x = " + repeat("[", 100000) + "\n"), "");          // nested arrays
  EXPECT_NE(bounds_error("x = " + repeat("{a = ", 100000) + "\n"), "");      // nested inline tables
  EXPECT_NE(bounds_error("[" + dotted(100) + "]\nb = 1\n"), "");              // table header
  EXPECT_NE(bounds_error("[" + dotted(40) + "]\n" + dotted(40) + " = 1\n"), "");  // header + key
  EXPECT_NE(bounds_error("x = [{" + dotted(70) + " = 1}]\n"), "");            // key inside a value
  // Shallow documents of any length pass; so do dots inside strings, comments and numbers.
  EXPECT_EQ(bounds_error(repeat("k = 1.5\n", 10000)), "");
  EXPECT_EQ(bounds_error("s = \"" + repeat("a.", 10000) + "\"\n"), "");
  EXPECT_EQ(bounds_error("s = '''\n" + repeat("[{.", 10000) + "\n'''\n"), "");
  EXPECT_EQ(bounds_error("# " + repeat("a.", 10000) + "\nx = 1\n"), "");
  EXPECT_EQ(bounds_error("x = [" + repeat("1.0, ", 10000) + "]\n"), "");
  EXPECT_EQ(bounds_error("[a.b]\nc.d = {e = [1, 2], f.g = \"h.i\"}\n[[t]]\nx = 1\n[[t]]\nx = 2\n"), "");
}

TEST(TomlBounds, ShippedProjectsPass) {
  for (const auto& entry : fs::directory_iterator(std::string(GROVE_SOURCE_DIR) + "/projects")) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(bounds_error(text, 8), "") << entry.path();  // real projects nest a few levels
  }
}

TEST(TomlBounds, SizeLimit) {
  std::string big = "schema = 1\n# " + std::string(grove::model::kMaxTomlBytes, 'x') + "\n";
  EXPECT_NE(bounds_error(big).find("too large"), std::string::npos);
}
