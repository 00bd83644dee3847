#include "engine/reward/program/program_bodies.h"

#include <algorithm>
#include <cctype>

namespace grove::reward {

BodiesRead bodies_read(const std::string& s, int body_count) {
  BodiesRead out;
  static const char* kInputs[] = {"body_pos", "body_rot", "body_vel", "body_ang_vel", "contacts"};
  const size_t n = s.size();
  for (size_t i = 0; i < n; ++i) {
    const char* name = nullptr;
    for (const char* in : kInputs) {
      const size_t len = std::char_traits<char>::length(in);
      if (s.compare(i, len, in) == 0 && (i == 0 || !(std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_')) &&
          (i + len >= n || !(std::isalnum(static_cast<unsigned char>(s[i + len])) || s[i + len] == '_'))) {
        name = in;
        i += len;
        break;
      }
    }
    if (!name) continue;
    // Expect `[`, `:`, `,`, then an integer; anything else indexes bodies another way.
    size_t j = i;
    auto skip = [&] { while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j; };
    skip();
    if (j >= n || s[j] != '[') continue;  // a bare use (a function argument, a shape): no index
    ++j, skip();
    if (j >= n || s[j] != ':') { out.all = true; continue; }
    ++j, skip();
    if (j >= n || s[j] != ',') { out.all = true; continue; }
    ++j, skip();
    size_t k = j;
    while (k < n && std::isdigit(static_cast<unsigned char>(s[k])) && k - j < 6) ++k;
    if (k == j) { out.all = true; continue; }
    const int b = std::stoi(s.substr(j, k - j));
    if (b < 0 || b >= body_count) { out.all = true; continue; }
    out.bodies.push_back(b);
    i = k - 1;
  }
  std::sort(out.bodies.begin(), out.bodies.end());
  out.bodies.erase(std::unique(out.bodies.begin(), out.bodies.end()), out.bodies.end());
  if (out.bodies.empty()) out.all = true;
  return out;
}

}  // namespace grove::reward
