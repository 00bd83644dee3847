#include "app/studio/core/plot_axis.h"

#include <cmath>
#include <cstdio>

namespace grove::studio {

AxisTicks nice_ticks(double lo, double hi, int max_ticks) {
  AxisTicks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {
    // A flat trace: a unit-sized range around it, so the line sits mid-plot.
    const double pad = std::max(0.5, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  max_ticks = std::max(1, max_ticks);
  const double raw = (hi - lo) / max_ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  t.step = step;
  t.lo = std::floor(lo / step + 1e-9) * step;
  t.hi = std::ceil(hi / step - 1e-9) * step;
  for (int i = 0; t.lo + i * step <= t.hi + step * 1e-6 && i < 64; ++i) {
    double v = t.lo + i * step;
    if (std::abs(v) < step * 1e-9) v = 0.0;  // no "-0"
    t.values.push_back(v);
  }
  return t;
}

std::string tick_label(double value, double step) {
  char buf[32];
  const double a = std::max(std::abs(value), std::abs(step));
  if (a >= 1e5 || (a > 0 && a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.1e", value);
  } else {
    // The fewest decimals that write the step exactly (0.25 -> 2, 0.5 -> 1, 2 -> 0).
    int decimals = 0;
    while (decimals < 4) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
      ++decimals;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    if (std::string(buf).find_first_not_of("-0.") == std::string::npos) std::snprintf(buf, sizeof buf, "0");
  }
  return buf;
}

std::string short_component_name(const std::string& name) {
  std::string s = name;
  const std::string prefix = "language/";
  if (s.rfind(prefix, 0) == 0 && s.size() > prefix.size()) s = s.substr(prefix.size());
  const std::string suffix = "_reward";
  if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
    s.resize(s.size() - suffix.size());
  return s;
}

}  // namespace grove::studio
