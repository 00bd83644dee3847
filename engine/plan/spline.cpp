#include "engine/plan/spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace grove::plan {

const char* to_string(Interpolation i) {
  switch (i) {
    case Interpolation::Zero: return "zero";
    case Interpolation::Linear: return "linear";
    case Interpolation::Cubic: return "cubic";
  }
  return "?";
}

Interpolation parse_interpolation(const std::string& s) {
  if (s == "zero") return Interpolation::Zero;
  if (s == "linear") return Interpolation::Linear;
  if (s == "cubic") return Interpolation::Cubic;
  throw std::invalid_argument("unknown spline interpolation '" + s +
                              "' (expected zero, linear or cubic)");
}

ControlSpline::ControlSpline(int knots, int dim, double horizon, Interpolation interpolation)
    : knots_(knots), dim_(dim), horizon_(horizon), interpolation_(interpolation) {
  if (knots < 1) throw std::invalid_argument("spline needs at least 1 knot, got " + std::to_string(knots));
  if (dim < 0) throw std::invalid_argument("spline dimension must be >= 0");
  if (!std::isfinite(horizon) || horizon <= 0.0)
    throw std::invalid_argument("spline horizon must be a finite number of seconds > 0");
  values_.assign(static_cast<size_t>(knots) * dim, 0.0);
}

double ControlSpline::spacing() const { return knots_ > 1 ? horizon_ / (knots_ - 1) : horizon_; }

void ControlSpline::fill(const std::vector<double>& v) {
  if (static_cast<int>(v.size()) != dim_)
    throw std::invalid_argument("ControlSpline::fill: expected " + std::to_string(dim_) + " values");
  for (int i = 0; i < knots_; ++i) std::copy(v.begin(), v.end(), knot(i));
}

void ControlSpline::evaluate(double t, double* out) const {
  if (knots_ == 0 || dim_ == 0) return;
  if (knots_ == 1) {
    std::copy(knot(0), knot(0) + dim_, out);
    return;
  }
  const double h = spacing();
  // Position in knot units; the small epsilon keeps a time computed as a knot
  // time from rounding into the previous segment.
  const double s = (t - start_) / h + 1e-9;
  if (!(s > 0.0)) {  // also catches NaN t
    std::copy(knot(0), knot(0) + dim_, out);
    return;
  }
  if (s >= knots_ - 1) {
    std::copy(knot(knots_ - 1), knot(knots_ - 1) + dim_, out);
    return;
  }
  const int i = static_cast<int>(std::floor(s));
  const double u = std::clamp(s - i - 1e-9, 0.0, 1.0);
  const double* p0 = knot(i);
  const double* p1 = knot(i + 1);
  switch (interpolation_) {
    case Interpolation::Zero:
      std::copy(p0, p0 + dim_, out);
      return;
    case Interpolation::Linear:
      for (int d = 0; d < dim_; ++d) out[d] = p0[d] + u * (p1[d] - p0[d]);
      return;
    case Interpolation::Cubic: {
      // Hermite basis with slopes in knot units (uniform spacing).
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
      const double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      const double* pm = i > 0 ? knot(i - 1) : nullptr;
      const double* pp = i + 2 < knots_ ? knot(i + 2) : nullptr;
      for (int d = 0; d < dim_; ++d) {
        const double m0 = pm ? 0.5 * (p1[d] - pm[d]) : p1[d] - p0[d];
        const double m1 = pp ? 0.5 * (pp[d] - p0[d]) : p1[d] - p0[d];
        out[d] = h00 * p0[d] + h10 * m0 + h01 * p1[d] + h11 * m1;
      }
      return;
    }
  }
}

std::vector<double> ControlSpline::evaluate(double t) const {
  std::vector<double> out(static_cast<size_t>(dim_));
  evaluate(t, out.data());
  return out;
}

void ControlSpline::shift_to(double new_start) {
  if (new_start == start_ || knots_ == 0) {
    start_ = new_start;
    return;
  }
  scratch_.resize(values_.size());
  const double h = spacing();
  for (int i = 0; i < knots_; ++i) evaluate(new_start + i * h, scratch_.data() + static_cast<size_t>(i) * dim_);
  values_.swap(scratch_);
  start_ = new_start;
}

}  // namespace grove::plan
