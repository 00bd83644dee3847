// Bounds checked on a TOML document's text before toml++ sees it. toml++ parses nested
// tables, arrays, inline tables and the parts of a dotted key recursively, without a depth
// limit: a 200 KB key `a.a.a....a = 1` of 100,000 parts overflows the stack. This scanner is
// linear and iterative; it over-approximates the nesting depth (every key part, every '[' and
// '{') and rejects a document that is too large or nests too deeply, naming the line. Every
// TOML reader (project files, render batch files, stored run settings) calls it first.
#pragma once

#include <cstddef>
#include <string>

namespace grove::model {

inline constexpr std::size_t kMaxTomlBytes = 1u << 20;  // a project file is a few KB
inline constexpr int kMaxTomlDepth = 64;                  // tables + key parts + arrays

// Throws InputFileError "FILE:LINE: ..." when `text` is larger than `max_bytes` or nests deeper
// than `max_depth` (key parts, table headers, arrays and inline tables all count).
void check_toml_bounds(const std::string& text, const std::string& file,
                       std::size_t max_bytes = kMaxTomlBytes, int max_depth = kMaxTomlDepth);

}  // namespace grove::model
