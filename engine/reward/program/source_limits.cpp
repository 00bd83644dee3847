#include "engine/reward/program/source_limits.h"

namespace grove::reward {

namespace {
SourceCheck refuse(int line, const std::string& what) {
  SourceCheck c;
  c.ok = false;
  c.line = line;
  c.error = (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + what;
  return c;
}
}  // namespace

SourceCheck check_source_limits(const std::string& s, const SourceLimits& lim) {
  if (s.size() > lim.max_bytes)
    return refuse(0, "the program is " + std::to_string(s.size()) + " bytes; at most " +
                         std::to_string(lim.max_bytes) + " are accepted (a reward function is a few kB)");
  // One pass with O(1) state: line, column, indentation, string/comment state, depth.
  size_t line = 1, col = 0, lines = 1;
  int indent = 0, depth = 0;
  bool at_indent = true, comment = false;
  char quote = 0;       // inside '...' or "..." (or their triple forms)
  bool triple = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\0') return refuse(static_cast<int>(line), "a NUL byte: the program must be text");
    if (c == '\n') {
      if (++lines > lim.max_lines)
        return refuse(0, "more than " + std::to_string(lim.max_lines) + " lines; a reward function is far shorter");
      ++line;
      col = 0;
      indent = 0;
      at_indent = true;
      comment = false;
      if (quote && !triple) quote = 0;  // an unclosed one-line string ends here (the parser reports it)
      continue;
    }
    if (++col > lim.max_line_chars)
      return refuse(static_cast<int>(line), "the line is longer than " + std::to_string(lim.max_line_chars) +
                                                " characters");
    if (at_indent) {
      if (c == ' ') ++indent;
      else if (c == '\t') indent += 4;
      else at_indent = false;
      if (indent > lim.max_indent)
        return refuse(static_cast<int>(line), "indented by more than " + std::to_string(lim.max_indent) +
                                                  " columns (nesting too deep)");
    }
    if (comment) continue;
    if (quote) {
      if (c == '\\') {
        if (i + 1 < s.size() && s[i + 1] != '\n') ++i, ++col;
        continue;
      }
      if (c == quote) {
        if (!triple) quote = 0;
        else if (i + 2 < s.size() && s[i + 1] == quote && s[i + 2] == quote) {
          quote = 0;
          triple = false;
          i += 2;
          col += 2;
        }
      }
      continue;
    }
    if (c == '#') comment = true;
    else if (c == '"' || c == '\'') {
      quote = c;
      triple = i + 2 < s.size() && s[i + 1] == c && s[i + 2] == c;
      if (triple) i += 2, col += 2;
    } else if (c == '(' || c == '[' || c == '{') {
      if (++depth > lim.max_bracket_depth)
        return refuse(static_cast<int>(line), "brackets nested deeper than " +
                                                  std::to_string(lim.max_bracket_depth) + " levels");
    } else if (c == ')' || c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  return SourceCheck{};
}

}  // namespace grove::reward
