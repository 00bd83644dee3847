// ModelError: every failure to load or validate a model. what() is
// "file:line: element: message" (parts that are unknown are left out).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "engine/model/model_spec.h"

namespace grove::model {

class ModelError : public std::runtime_error {
 public:
  ModelError(SourceLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

  static std::string format(const SourceLocation& where, const std::string& message) {
    std::string s = where.str();
    if (s.empty()) return message;
    return s + ": " + message;
  }

 private:
  SourceLocation where_;
  std::string message_;
};

// Compact number formatting for messages ("0.1745", "1e+07").
inline std::string format_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace grove::model
