#include "engine/plan/spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace grove::plan {
namespace {

ControlSpline ramp(Interpolation interp) {
  // 3 knots over 2 s: values 0, 10, 40 (dim 1) and 1, 1, 1 (dim 2).
  ControlSpline s(3, 2, 2.0, interp);
  s.knot(0)[0] = 0;
  s.knot(1)[0] = 10;
  s.knot(2)[0] = 40;
  for (int i = 0; i < 3; ++i) s.knot(i)[1] = 1;
  return s;
}

TEST(Spline, KnotTimesAndSpacing) {
  ControlSpline s(5, 1, 2.0, Interpolation::Linear);
  s.set_start(3.0);
  EXPECT_DOUBLE_EQ(s.spacing(), 0.5);
  EXPECT_DOUBLE_EQ(s.knot_time(0), 3.0);
  EXPECT_DOUBLE_EQ(s.knot_time(4), 5.0);
  ControlSpline one(1, 1, 2.0, Interpolation::Cubic);
  EXPECT_DOUBLE_EQ(one.spacing(), 2.0);
}

TEST(Spline, EveryInterpolationPassesThroughKnotsAndHoldsOutside) {
  for (auto interp : {Interpolation::Zero, Interpolation::Linear, Interpolation::Cubic}) {
    SCOPED_TRACE(to_string(interp));
    ControlSpline s = ramp(interp);
    s.set_start(1.0);
    EXPECT_DOUBLE_EQ(s.evaluate(1.0)[0], 0.0);
    EXPECT_NEAR(s.evaluate(2.0)[0], 10.0, 1e-6);
    EXPECT_DOUBLE_EQ(s.evaluate(3.0)[0], 40.0);
    EXPECT_DOUBLE_EQ(s.evaluate(-5.0)[0], 0.0);   // before the start: first knot
    EXPECT_DOUBLE_EQ(s.evaluate(100.0)[0], 40.0);  // after the end: last knot
    EXPECT_NEAR(s.evaluate(1.7)[1], 1.0, 1e-12);   // a constant stays constant
    EXPECT_DOUBLE_EQ(s.evaluate(std::nan(""))[0], 0.0);
  }
}

TEST(Spline, ZeroOrderHoldsTheKnotAtOrBefore) {
  ControlSpline s = ramp(Interpolation::Zero);
  EXPECT_DOUBLE_EQ(s.evaluate(0.5)[0], 0.0);
  EXPECT_DOUBLE_EQ(s.evaluate(0.999)[0], 0.0);
  EXPECT_DOUBLE_EQ(s.evaluate(1.5)[0], 10.0);
}

TEST(Spline, LinearInterpolatesBetweenKnots) {
  ControlSpline s = ramp(Interpolation::Linear);
  EXPECT_NEAR(s.evaluate(0.5)[0], 5.0, 1e-6);
  EXPECT_NEAR(s.evaluate(1.5)[0], 25.0, 1e-6);
}

TEST(Spline, CubicIsSmoothAndExactOnALine) {
  // A straight line is reproduced exactly by the finite-difference Hermite spline.
  ControlSpline line(4, 1, 3.0, Interpolation::Cubic);
  for (int i = 0; i < 4; ++i) line.knot(i)[0] = 2.0 * i - 1.0;
  for (double t = 0; t <= 3.0; t += 0.125) EXPECT_NEAR(line.evaluate(t)[0], 2.0 * t - 1.0, 1e-6) << t;
  // Continuous across an interior knot and not simply linear.
  ControlSpline s = ramp(Interpolation::Cubic);
  EXPECT_NEAR(s.evaluate(1.0 - 1e-6)[0], s.evaluate(1.0 + 1e-6)[0], 1e-3);
  EXPECT_GT(std::abs(s.evaluate(0.5)[0] - 5.0), 0.1);
}

TEST(Spline, ShiftKeepsTheCurveAndHoldsTheEnd) {
  for (auto interp : {Interpolation::Linear, Interpolation::Cubic}) {
    SCOPED_TRACE(to_string(interp));
    ControlSpline s = ramp(interp);
    ControlSpline before = s;
    s.shift_to(0.5);
    EXPECT_DOUBLE_EQ(s.start(), 0.5);
    // Knots now sit at 0.5, 1.5, 2.5 and equal the old curve there (past the end: held).
    EXPECT_NEAR(s.knot(0)[0], before.evaluate(0.5)[0], 1e-9);
    EXPECT_NEAR(s.knot(1)[0], before.evaluate(1.5)[0], 1e-9);
    EXPECT_NEAR(s.knot(2)[0], 40.0, 1e-9);
    // Linear: shifting by whole knot spacings keeps the curve where old and new
    // overlap (cubic end slopes depend on the neighbours, so only the knots match).
    ControlSpline w = before;
    w.shift_to(1.0);
    if (interp == Interpolation::Linear) {
      for (double t = 1.0; t <= 2.0; t += 0.125) {
        EXPECT_NEAR(w.evaluate(t)[0], before.evaluate(t)[0], 1e-6) << t;
      }
    }
  }
}

TEST(Spline, ShiftToSameStartIsIdentityAndZeroOrderShiftsByKnots) {
  ControlSpline s = ramp(Interpolation::Cubic);
  const auto v = s.values();
  s.shift_to(0.0);
  EXPECT_EQ(s.values(), v);
  ControlSpline z = ramp(Interpolation::Zero);
  z.shift_to(1.0);  // exactly one knot spacing
  EXPECT_DOUBLE_EQ(z.knot(0)[0], 10.0);
  EXPECT_DOUBLE_EQ(z.knot(1)[0], 40.0);
  EXPECT_DOUBLE_EQ(z.knot(2)[0], 40.0);
}

TEST(Spline, FillAndInvalidArguments) {
  ControlSpline s(3, 2, 1.0, Interpolation::Linear);
  s.fill({1.5, -2.0});
  EXPECT_DOUBLE_EQ(s.evaluate(0.3)[0], 1.5);
  EXPECT_DOUBLE_EQ(s.evaluate(0.9)[1], -2.0);
  EXPECT_THROW(s.fill({1.0}), std::invalid_argument);
  EXPECT_THROW(ControlSpline(0, 1, 1.0, Interpolation::Zero), std::invalid_argument);
  EXPECT_THROW(ControlSpline(2, 1, 0.0, Interpolation::Zero), std::invalid_argument);
  EXPECT_THROW(ControlSpline(2, 1, std::nan(""), Interpolation::Zero), std::invalid_argument);
  EXPECT_EQ(parse_interpolation("cubic"), Interpolation::Cubic);
  try {
    parse_interpolation("quintic");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("quintic"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("zero, linear or cubic"), std::string::npos);
  }
}

}  // namespace
}  // namespace grove::plan
