#include "engine/plan/planner_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/plan/spline.h"

namespace grove::plan {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& value, const std::string& rule) {
  throw std::invalid_argument("planner." + field + " = " + value + ": " + rule);
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

void validate(const PlannerConfig& c) {
  if (c.rollouts < 1) bad("rollouts", std::to_string(c.rollouts), "must be >= 1 (the nominal plan counts as one)");
  if (c.rollouts > 4096) bad("rollouts", std::to_string(c.rollouts), "must be <= 4096");
  if (!std::isfinite(c.horizon) || c.horizon <= 0.0)
    bad("horizon", num(c.horizon), "must be a finite number of seconds > 0");
  if (c.horizon > 60.0) bad("horizon", num(c.horizon), "must be <= 60 seconds");
  if (c.knots < 1) bad("knots", std::to_string(c.knots), "must be >= 1");
  if (c.knots > 1000) bad("knots", std::to_string(c.knots), "must be <= 1000");
  try {
    parse_interpolation(c.interpolation);
  } catch (const std::invalid_argument&) {
    bad("interpolation", "\"" + c.interpolation + "\"", "must be one of zero, linear, cubic");
  }
  if (!std::isfinite(c.noise) || c.noise < 0.0) bad("noise", num(c.noise), "must be a finite number >= 0");
  if (!std::isfinite(c.temperature) || c.temperature < 0.0)
    bad("temperature", num(c.temperature), "must be a finite number >= 0 (0 = best rollout)");
  if (!std::isfinite(c.discount) || c.discount <= 0.0 || c.discount > 1.0)
    bad("discount", num(c.discount), "must be in (0, 1]");
  if (c.elites < 1 || c.elites > c.rollouts)
    bad("elites", std::to_string(c.elites), "must be in [1, rollouts]");
  if (!std::isfinite(c.background_noise) || c.background_noise < 0.0 || c.background_noise > 1.0)
    bad("background_noise", num(c.background_noise), "must be in [0, 1]");
  if (!std::isfinite(c.home_relax) || c.home_relax < 0.0 || c.home_relax > 1000.0)
    bad("home_relax", num(c.home_relax), "must be in [0, 1000] (per second)");
  if (!std::isfinite(c.max_target_speed) || c.max_target_speed < 0.0 || c.max_target_speed > 1000.0)
    bad("max_target_speed", num(c.max_target_speed), "must be in [0, 1000] (rad/s; 0 = no bound)");
  if (!std::isfinite(c.held_pose_target_speed) || c.held_pose_target_speed < 0.0 || c.held_pose_target_speed > 1000.0)
    bad("held_pose_target_speed", num(c.held_pose_target_speed), "must be in [0, 1000] (rad/s; 0 = off)");
  if (!std::isfinite(c.key_relax) || c.key_relax < 0.0 || c.key_relax > 1000.0)
    bad("key_relax", num(c.key_relax), "must be in [0, 1000] (per second)");
  if (c.iterations < 1 || c.iterations > 100)
    bad("iterations", std::to_string(c.iterations), "must be in [1, 100]");
  if (c.threads < 1 || c.threads > 256) bad("threads", std::to_string(c.threads), "must be in [1, 256]");
}

}  // namespace grove::plan
