#include "engine/model/xml_util.h"

#include "engine/model/input_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace grove::model::xml {

std::unique_ptr<tinyxml2::XMLDocument> parse_document(const std::string& text, const std::string& file) {
  SourceLocation where{file, 0, ""};
  bool blank = true;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) { blank = false; break; }
  if (blank) throw ModelError(where, "file is empty (expected an XML model: <mujoco> or <robot>)");
  auto doc = std::make_unique<tinyxml2::XMLDocument>(true, tinyxml2::COLLAPSE_WHITESPACE);
  tinyxml2::XMLError err = doc->Parse(text.data(), text.size());
  if (err != tinyxml2::XML_SUCCESS) {
    where.line = doc->ErrorLineNum();
    std::string detail;
    switch (err) {
      case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        detail = "XML nesting is too deep (more than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                 " levels)";
        break;
      case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: detail = "file is empty (no XML element)"; break;
      case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        detail = "mismatched or unclosed XML element (truncated file?)";
        break;
      default: detail = "not valid XML (malformed or truncated file)"; break;
    }
    const char* s = doc->ErrorStr();
    throw ModelError(where, detail + (s ? std::string(" (") + s + ")" : std::string()));
  }
  if (!doc->RootElement()) throw ModelError(where, "not valid XML: no root element");
  return doc;
}

std::string read_file(const std::string& path) {
  try {
    return read_input_file(path, kMaxModelFileBytes, "model file");
  } catch (const InputFileError& e) {
    // InputFileError's text starts with the path; ModelError adds it again from the location.
    std::string why = e.what();
    const std::string p = quote_for_message(path, 200) + ": ";
    if (why.compare(0, p.size(), p) == 0) why = why.substr(p.size());
    throw ModelError({path, 0, ""}, why);
  }
}

SourceLocation location(const std::string& file, const tinyxml2::XMLElement* e, const std::string& element) {
  return SourceLocation{file, e ? e->GetLineNum() : 0, element};
}

std::vector<double> parse_numbers(const char* text, const char* attr, size_t min_n, size_t max_n,
                                  const SourceLocation& where) {
  std::vector<double> out;
  if (!text) text = "";
  const char* p = text;
  while (true) {
    while (*p && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (!*p) break;
    const char* start = p;
    while (*p && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    std::string tok(start, p);
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw ModelError(where, std::string("attribute '") + attr + "': bad number '" + quote_for_message(tok, 40) + "' in \"" +
                                  quote_for_message(text) + "\"");
    if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0))
      throw ModelError(where, std::string("attribute '") + attr + "': value '" + quote_for_message(tok, 40) + "' is not finite");
    out.push_back(v);
  }
  if (out.size() < min_n || out.size() > max_n) {
    std::string want = min_n == max_n ? std::to_string(min_n)
                                      : std::to_string(min_n) + " to " + std::to_string(max_n);
    throw ModelError(where, std::string("attribute '") + attr + "': expected " + want + " number(s), got " +
                                std::to_string(out.size()) + " in \"" + quote_for_message(text) + "\"");
  }
  return out;
}

double parse_number(const char* text, const char* attr, const SourceLocation& where) {
  return parse_numbers(text, attr, 1, 1, where)[0];
}

int parse_int(const char* text, const char* attr, const SourceLocation& where) {
  double v = parse_number(text, attr, where);
  if (v != std::floor(v) || std::fabs(v) > 2e9)
    throw ModelError(where, std::string("attribute '") + attr + "': expected an integer, got '" + quote_for_message(text, 40) + "'");
  return static_cast<int>(v);
}

bool parse_bool(const char* text, const char* attr, const SourceLocation& where) {
  std::string s = text ? text : "";
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  throw ModelError(where, std::string("attribute '") + attr + "': expected true or false, got '" + quote_for_message(s, 40) + "'");
}

std::string dirname(const std::string& path) {
  auto pos = path.find_last_of('/');
  if (pos == std::string::npos) return ".";
  if (pos == 0) return "/";
  return path.substr(0, pos);
}

std::string basename(const std::string& path) {
  auto pos = path.find_last_of('/');
  return pos == std::string::npos ? path : path.substr(pos + 1);
}

bool is_absolute(const std::string& path) { return !path.empty() && path[0] == '/'; }

std::string join_path(const std::string& dir, const std::string& rel) {
  if (rel.empty()) return dir;
  if (is_absolute(rel) || dir.empty() || dir == ".") return rel;
  if (dir.back() == '/') return dir + rel;
  return dir + "/" + rel;
}

bool file_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace grove::model::xml
