#include "engine/project/toml_text.h"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace grove::project {
namespace {

bool is_float_token(const std::string& t) {
  if (t.empty()) return false;
  bool digit = false, dot_or_exp = false;
  for (size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (std::isdigit(static_cast<unsigned char>(c))) digit = true;
    else if (c == '.' || c == 'e' || c == 'E') dot_or_exp = true;
    else if ((c == '-' || c == '+') && (i == 0 || t[i - 1] == 'e' || t[i - 1] == 'E')) continue;
    else return false;
  }
  return digit && dot_or_exp;
}

std::string shortest(const std::string& token) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size()) return token;
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  if (r.ec != std::errc()) return token;
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a float in TOML
  // to_chars writes "1e-05"; TOML wants an exponent with digits only, which it has.
  return s;
}

}  // namespace

std::string shortest_floats(const std::string& in) {
  std::string out;
  out.reserve(in.size());
  size_t i = 0;
  const size_t n = in.size();
  char last_sig = ' ';  // the last non-space character outside strings (a value follows = [ ,)
  while (i < n) {
    const char c = in[i];
    // Strings: copied as they are (multi-line first).
    if (c == '"' || c == '\'') {
      const bool multi = in.compare(i, 3, std::string(3, c)) == 0;
      const size_t open = multi ? 3 : 1;
      size_t j = i + open;
      while (j < n) {
        if (c == '"' && in[j] == '\\') {
          j += 2;
          continue;
        }
        if (multi ? in.compare(j, 3, std::string(3, c)) == 0 : in[j] == c) break;
        if (!multi && in[j] == '\n') break;
        ++j;
      }
      j = std::min(n, j + (j < n ? open : 0));
      out.append(in, i, j - i);
      i = j;
      last_sig = c;
      continue;
    }
    if (c == '#') {  // a comment, to the end of the line
      const size_t j = in.find('\n', i);
      const size_t e = j == std::string::npos ? n : j;
      out.append(in, i, e - i);
      i = e;
      continue;
    }
    // A value token right after '=', '[' or ',': a float there is rewritten.
    if ((last_sig == '=' || last_sig == '[' || last_sig == ',') &&
        (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+')) {
      size_t j = i;
      while (j < n && (std::isalnum(static_cast<unsigned char>(in[j])) || in[j] == '.' || in[j] == '-' ||
                       in[j] == '+' || in[j] == '_'))
        ++j;
      const std::string token = in.substr(i, j - i);
      out += is_float_token(token) ? shortest(token) : token;
      i = j;
      last_sig = 'v';
      continue;
    }
    // Newlines do not reset it: arrays continue over lines after '[' and ','.
    if (!std::isspace(static_cast<unsigned char>(c))) last_sig = c;
    out += c;
    ++i;
  }
  return out;
}

}  // namespace grove::project
