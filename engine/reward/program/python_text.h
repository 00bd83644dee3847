// python_text: quote-aware scanning of Python / TorchScript source lines, the
// small toolkit the normaliser (normalize.cpp) rewrites reward programs with.
// Text only: no parsing beyond brackets, strings and comments.
#pragma once

#include <string>
#include <vector>

namespace grove::reward::python_text {

struct Line {
  int orig = 0;            // 1-based line number in the original source
  std::string text;
  bool in_string = false;  // entirely inside a triple-quoted string
};

std::string trim(const std::string& s);
int indent_of(const std::string& s);  // leading spaces
// Splits a line into its code part and its trailing comment (quote-aware).
void split_comment(const std::string& s, std::string* code, std::string* comment);
// Marks lines that are entirely inside triple-quoted strings (docstrings).
void mark_strings(std::vector<Line>& lines);
// Index of the bracket matching the one at `open` (string-aware), npos when none.
size_t match_paren(const std::string& s, size_t open);
// Splits at depth-0 commas (trimmed parts).
std::vector<std::string> split_args(const std::string& s);
bool has_top_level_comma(const std::string& s);
// No bracket is left open (string-aware).
bool balanced(const std::string& s);

}  // namespace grove::reward::python_text
