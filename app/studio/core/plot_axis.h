// Plot axes without ImGui: "nice" tick values (1, 2, 5 x 10^k) for a data range and the
// labels drawn beside them, so the plot widget (app/panels/trace_plot.cpp) stays drawing only
// and the tick rules are tested.
#pragma once

#include <string>
#include <vector>

namespace grove::studio {

struct AxisTicks {
  double lo = 0.0, hi = 1.0;   // the axis range, widened to whole ticks
  double step = 0.1;
  std::vector<double> values;  // lo, lo + step, ..., hi
};

// At most max_ticks + 1 ticks covering [lo, hi]; an empty or non-finite range becomes a
// unit range around its value.
AxisTicks nice_ticks(double lo, double hi, int max_ticks = 4);

// A tick label with as many decimals as the step needs ("0.25", "-1", "1.5e+03").
std::string tick_label(double value, double step);

// The shortest display name of a reward component in a legend: "language/left_hand_height_reward"
// -> "left_hand_height". The full name stays in the tooltip.
std::string short_component_name(const std::string& name);

}  // namespace grove::studio
