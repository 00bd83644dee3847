// Strict attribute parsing shared by the MJCF and URDF importers (internal to engine/model).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "engine/model/model_error.h"
#include "engine/model/model_spec.h"

namespace grove::model::xml {

// Parses an XML document from text; throws ModelError naming file and line on any
// XML error (not XML, truncated, nested too deep, empty).
std::unique_ptr<tinyxml2::XMLDocument> parse_document(const std::string& text, const std::string& file);
// Reads a whole file; throws ModelError when missing or unreadable.
std::string read_file(const std::string& path);

SourceLocation location(const std::string& file, const tinyxml2::XMLElement* e, const std::string& element);

// Whitespace-separated finite numbers; throws on "1.0abc", NaN, Inf, or a count outside [min_n, max_n].
std::vector<double> parse_numbers(const char* text, const char* attr, size_t min_n, size_t max_n,
                                  const SourceLocation& where);
double parse_number(const char* text, const char* attr, const SourceLocation& where);
int parse_int(const char* text, const char* attr, const SourceLocation& where);
bool parse_bool(const char* text, const char* attr, const SourceLocation& where);  // true/false/1/0

std::string dirname(const std::string& path);
std::string basename(const std::string& path);
std::string join_path(const std::string& dir, const std::string& rel);
bool file_exists(const std::string& path);
bool is_absolute(const std::string& path);

}  // namespace grove::model::xml
