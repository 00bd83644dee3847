// ControlSpline: a time-parameterised sequence of control vectors, the decision
// variable of the sampling planner.
//
// P knots (each a vector of `dim` values) are spaced evenly over `horizon`
// seconds starting at an absolute time `start`: knot i sits at
// start + i * horizon / (P - 1) (a single knot is a constant). Between knots the
// curve is zero-order (hold the knot at or before t), linear, or cubic (Hermite
// with finite-difference slopes, one-sided at the ends; passes through every
// knot). Outside [start, start + horizon] the curve holds its end values.
#pragma once

#include <string>
#include <vector>

namespace grove::plan {

enum class Interpolation { Zero, Linear, Cubic };

const char* to_string(Interpolation i);
// "zero" | "linear" | "cubic"; throws std::invalid_argument naming the choices.
Interpolation parse_interpolation(const std::string& s);

class ControlSpline {
 public:
  ControlSpline() = default;
  // Throws std::invalid_argument for knots < 1, dim < 0 or a non-finite or
  // non-positive horizon. All knot values start at 0.
  ControlSpline(int knots, int dim, double horizon, Interpolation interpolation);

  int knots() const { return knots_; }
  int dim() const { return dim_; }
  double horizon() const { return horizon_; }
  Interpolation interpolation() const { return interpolation_; }
  double start() const { return start_; }
  void set_start(double t) { start_ = t; }
  // Seconds between knots (the horizon itself for a single knot).
  double spacing() const;
  double knot_time(int i) const { return start_ + i * spacing(); }

  // Knot i as dim() contiguous values; values() is [knots x dim] row-major.
  double* knot(int i) { return values_.data() + static_cast<size_t>(i) * dim_; }
  const double* knot(int i) const { return values_.data() + static_cast<size_t>(i) * dim_; }
  std::vector<double>& values() { return values_; }
  const std::vector<double>& values() const { return values_; }
  // Every knot set to the same vector (size dim()).
  void fill(const std::vector<double>& v);

  // The curve at absolute time t into out[dim()].
  void evaluate(double t, double* out) const;
  std::vector<double> evaluate(double t) const;

  // Re-anchors the spline at new_start keeping the curve: knot i becomes the old
  // curve's value at new_start + i * spacing() (times past the old end hold the
  // last value). shift_to(start()) leaves the knots unchanged.
  void shift_to(double new_start);

 private:
  int knots_ = 0;
  int dim_ = 0;
  double horizon_ = 0.0;
  Interpolation interpolation_ = Interpolation::Zero;
  double start_ = 0.0;
  std::vector<double> values_;
  std::vector<double> scratch_;  // shift_to's copy
};

}  // namespace grove::plan
