#include "engine/eval/assist_check.h"

#include <algorithm>
#include <cstdio>

namespace grove::eval {

AssistShare assist_share(const std::vector<float>& torque, double reference) {
  AssistShare s;
  s.reference_nm = reference;
  if (torque.empty() || !(reference > 0)) return s;
  double sum = 0.0;
  for (float t : torque) {
    sum += t;
    s.max_nm = std::max(s.max_nm, static_cast<double>(t));
  }
  s.mean_nm = sum / static_cast<double>(torque.size());
  s.mean = s.mean_nm / reference;
  s.max = s.max_nm / reference;
  return s;
}

SkillCheck check_assist_share(const AssistShare& s, double limit) {
  SkillCheck c{"assist_share"};
  c.value = s.mean;
  c.passed = s.mean <= limit;
  char b[256];
  std::snprintf(b, sizeof b,
                "upright assist: mean %.1f N m (%.1f%% of m g h = %.0f N m), max %.1f N m (%.1f%%); limit %.1f%% mean",
                s.mean_nm, 100 * s.mean, s.reference_nm, s.max_nm, 100 * s.max, 100 * limit);
  c.detail = b;
  return c;
}

}  // namespace grove::eval
