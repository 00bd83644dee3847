// Source limits: a linear-time check of reward program text before anything parses it
// (the normaliser, TorchScript's recursive-descent parser, the LLM author's code
// extraction). Every check is one pass over the bytes with O(1) state, so a 10 MB
// source or a 100,000-character line is refused in milliseconds, and nothing after
// this check meets unbounded input (no std::regex recursion on long lines, no
// re-scans that are quadratic in the number of lines).
#pragma once

#include <cstddef>
#include <string>

namespace grove::reward {

struct SourceLimits {
  size_t max_bytes = 256 * 1024;  // a whole program
  size_t max_lines = 5000;
  size_t max_line_chars = 2000;   // bytes per line
  int max_bracket_depth = 64;     // ( [ { nesting, outside strings and comments
  int max_indent = 160;           // leading columns (after tabs count as 4)
};

struct SourceCheck {
  bool ok = true;
  std::string error;  // "line N: ...", naming the limit and the value found
  int line = 0;       // 1-based, 0 when the whole source is at fault
};

// One pass: size, line count, line length, NUL bytes, indentation, bracket depth.
SourceCheck check_source_limits(const std::string& source, const SourceLimits& limits = {});

}  // namespace grove::reward
