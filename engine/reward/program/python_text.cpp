#include "engine/reward/program/python_text.h"

#include <algorithm>

namespace grove::reward::python_text {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

int indent_of(const std::string& s) {
  int n = 0;
  while (n < static_cast<int>(s.size()) && s[n] == ' ') ++n;
  return n;
}


// Splits a line into its code part and its trailing comment (quote-aware).
void split_comment(const std::string& s, std::string* code, std::string* comment) {
  char q = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (q) {
      if (c == '\\') { ++i; continue; }
      if (c == q) q = 0;
    } else if (c == '"' || c == '\'') {
      q = c;
    } else if (c == '#') {
      *code = s.substr(0, i);
      *comment = s.substr(i);
      return;
    }
  }
  *code = s;
  comment->clear();
}

// Marks lines that are entirely inside triple-quoted strings (docstrings).
void mark_strings(std::vector<Line>& lines) {
  bool in = false;
  std::string delim;
  for (auto& l : lines) {
    bool started_inside = in;
    size_t pos = 0;
    const std::string& s = l.text;
    while (pos < s.size()) {
      if (in) {
        size_t e = s.find(delim, pos);
        if (e == std::string::npos) { pos = s.size(); break; }
        in = false;
        pos = e + 3;
      } else {
        size_t a = s.find("\"\"\"", pos), b = s.find("'''", pos);
        size_t h = s.find('#', pos);
        size_t f = std::min(a, b);
        if (f == std::string::npos || (h != std::string::npos && h < f)) break;
        delim = s.substr(f, 3);
        in = true;
        pos = f + 3;
      }
    }
    l.in_string = started_inside && in;  // whole line inside (or only continuing)
    if (started_inside) l.in_string = true;  // never rewrite the tail of a docstring line
  }
}

namespace {

// Walks s from `from` outside string literals, tracking bracket depth; stops early (returning
// the index) when `stop_at_zero` and a closer brings the depth back to 0. *depth_out gets the
// final depth.
size_t scan_brackets(const std::string& s, size_t from, bool stop_at_zero, int* depth_out) {
  int depth = 0;
  char q = 0;
  for (size_t i = from; i < s.size(); ++i) {
    char c = s[i];
    if (q) {
      if (c == '\\') { ++i; continue; }
      if (c == q) q = 0;
      continue;
    }
    if (c == '"' || c == '\'') q = c;
    else if (c == '(' || c == '[' || c == '{') ++depth;
    else if ((c == ')' || c == ']' || c == '}') && --depth == 0 && stop_at_zero) {
      *depth_out = 0;
      return i;
    }
  }
  *depth_out = depth;
  return std::string::npos;
}

}  // namespace

size_t match_paren(const std::string& s, size_t open) {
  int depth = 0;
  return scan_brackets(s, open, true, &depth);
}

// Splits at depth-0 commas.
std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> out;
  int depth = 0;
  char q = 0;
  std::string cur;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (q) {
      cur += c;
      if (c == '\\' && i + 1 < s.size()) { cur += s[++i]; continue; }
      if (c == q) q = 0;
      continue;
    }
    if (c == '"' || c == '\'') q = c;
    if (c == '(' || c == '[' || c == '{') ++depth;
    if (c == ')' || c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
      continue;
    }
    cur += c;
  }
  if (!trim(cur).empty()) out.push_back(trim(cur));
  return out;
}

bool has_top_level_comma(const std::string& s) {
  return split_args(s).size() > 1 || (!s.empty() && trim(s).back() == ',');
}

bool balanced(const std::string& s) {
  int depth = 0;
  scan_brackets(s, 0, false, &depth);
  return depth <= 0;
}

}  // namespace grove::reward::python_text
