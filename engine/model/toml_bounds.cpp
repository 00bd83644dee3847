#include "engine/model/toml_bounds.h"

#include <vector>

#include "engine/model/input_file.h"

namespace grove::model {

namespace {

// One open '[' (array value) or '{' (inline table) and the depth of what contains it.
struct Open {
  char close;
  int base;
};

class Scanner {
 public:
  Scanner(const std::string& t, const std::string& f, int max_depth) : s_(t), file_(f), max_(max_depth) {}

  void run() {
    key_mode_ = true;
    parts_ = 1;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
        if (stack_.empty()) start_key(header_);  // a new line at the top level starts a key or header
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') { ++i_; continue; }
      if (c == '#') { skip_comment(); continue; }
      if (c == '"' || c == '\'') { skip_string(c); continue; }
      if (key_mode_) key_char(c);
      else value_char(c);
    }
  }

 private:
  void start_key(int b) {
    key_mode_ = true;
    key_base_ = b;
    parts_ = 1;
    check(key_base_ + parts_);
  }
  void check(int depth) {
    if (depth > max_)
      throw InputFileError(file_ + ":" + std::to_string(line_) + ": TOML nests deeper than " + std::to_string(max_) +
                         " levels (key parts, tables and arrays count); refused before parsing");
  }

  void key_char(char c) {
    if (c == '.') {
      ++parts_;
      check(key_base_ + parts_);
    } else if (c == '[' && stack_.empty()) {
      // A table header [a.b] or [[a.b]]: its key parts are the base of the keys below it.
      header_open_ = true;
      key_base_ = 0;
      parts_ = 1;
    } else if (c == ']' && header_open_ && stack_.empty()) {
      header_ = parts_;
      header_open_ = false;
      if (i_ + 1 < s_.size() && s_[i_ + 1] == ']') ++i_;
    } else if (c == '=') {
      key_mode_ = false;
      value_depth_ = key_base_ + parts_;
    } else if (c == '}' && !stack_.empty() && stack_.back().close == '}') {
      stack_.pop_back();  // empty inline table "{}" or a trailing comma
      after_value();
    }
    ++i_;
  }

  void value_char(char c) {
    if (c == '[' || c == '{') {
      int depth = value_depth_ + 1;
      check(depth);
      stack_.push_back({c == '[' ? ']' : '}', depth});
      if (c == '{') start_key(depth);
      else value_depth_ = depth;
    } else if ((c == ']' || c == '}') && !stack_.empty()) {
      stack_.pop_back();
      after_value();
    } else if (c == ',' && !stack_.empty()) {
      if (stack_.back().close == '}') start_key(stack_.back().base);
      else value_depth_ = stack_.back().base;
    }
    ++i_;
  }

  // After a closing bracket: still a value in the enclosing array / inline table, or the line's value.
  void after_value() {
    key_mode_ = false;
    value_depth_ = stack_.empty() ? header_ : stack_.back().base;
  }

  void skip_comment() {
    while (i_ < s_.size() && s_[i_] != '\n') ++i_;
  }

  void skip_string(char q) {
    const bool triple = i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q;
    i_ += triple ? 3 : 1;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\\' && q == '"') { i_ += 2; continue; }
      if (c == '\n') {
        ++line_;
        if (!triple) return;  // unterminated: toml++ reports it
      }
      if (c == q) {
        if (!triple) { ++i_; return; }
        if (i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q) {
          i_ += 3;
          while (i_ < s_.size() && s_[i_] == q) ++i_;  // """"" ends with extra quotes in the content
          return;
        }
      }
      ++i_;
    }
  }

  const std::string& s_;
  const std::string& file_;
  const int max_;
  std::size_t i_ = 0;
  int line_ = 1;
  bool key_mode_ = true, header_open_ = false;
  int header_ = 0;       // key parts of the current [table] header
  int key_base_ = 0;     // depth the current key starts at
  int parts_ = 1;        // parts of the current key
  int value_depth_ = 0;  // depth of the value being read
  std::vector<Open> stack_;
};

}  // namespace

void check_toml_bounds(const std::string& text, const std::string& file, std::size_t max_bytes, int max_depth) {
  if (text.size() > max_bytes)
    throw InputFileError(file + ": TOML document is too large (" + std::to_string(text.size()) +
                       " bytes; the limit is " + std::to_string(max_bytes) + ")");
  Scanner(text, file, max_depth).run();
}

}  // namespace grove::model
