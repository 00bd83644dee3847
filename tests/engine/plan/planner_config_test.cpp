#include "engine/plan/planner_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "engine/plan/preview.h"

namespace grove::plan {
namespace {

// Records every field as text; writes text back (a stand-in for the TOML binding).
struct TextVisitor {
  std::map<std::string, std::string> kv;
  bool write = false;
  std::string prefix;
  int fields = 0;
  std::set<std::string> docs_missing;

  template <class T>
  void field(const char* name, T& value, const char* doc) {
    ++fields;
    if (!doc || !*doc) docs_missing.insert(name);
    const std::string key = prefix + name;
    if (write) {
      from_text(kv.at(key), value);
    } else {
      ASSERT_EQ(kv.count(key), 0u) << "duplicate key " << key;
      kv[key] = to_text(value);
    }
  }
  template <class S>
  void section(const char* name, S& sub) {
    const std::string saved = prefix;
    prefix += std::string(name) + ".";
    sub.visit(*this);
    prefix = saved;
  }
  static std::string to_text(bool v) { return v ? "true" : "false"; }
  static std::string to_text(int v) { return std::to_string(v); }
  static std::string to_text(int64_t v) { return std::to_string(v); }
  static std::string to_text(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
  }
  static std::string to_text(const std::string& v) { return v; }
  static void from_text(const std::string& s, bool& v) { v = s == "true"; }
  static void from_text(const std::string& s, int& v) { v = std::stoi(s); }
  static void from_text(const std::string& s, int64_t& v) { v = std::stoll(s); }
  static void from_text(const std::string& s, double& v) { v = std::stod(s); }
  static void from_text(const std::string& s, std::string& v) { v = s; }
};

TEST(PlannerConfig, DefaultsAreValidAndVisitListsEveryFieldWithDocs) {
  PlannerConfig c;
  EXPECT_NO_THROW(validate(c));
  TextVisitor v;
  c.visit(v);
  EXPECT_EQ(v.fields, 24);
  EXPECT_TRUE(v.docs_missing.empty());
  for (const char* k : {"rollouts", "horizon", "knots", "interpolation", "noise", "temperature", "elites", "discount",
                        "background_noise", "home_relax", "iterations", "home_candidate", "key_poses", "key_poses_when_lowering", "key_relax", "max_target_speed", "held_pose_target_speed", "gait", "stance", "jump", "keyframes", "threads",
                        "deterministic", "seed"})
    EXPECT_EQ(v.kv.count(k), 1u) << k;
}

TEST(PlannerConfig, RoundTripsThroughVisit) {
  PlannerConfig c;
  c.rollouts = 7;
  c.horizon = 0.75;
  c.interpolation = "linear";
  c.noise = 0.3;
  c.deterministic = true;
  c.seed = 123456789012345LL;
  TextVisitor out;
  c.visit(out);
  TextVisitor in;
  in.kv = out.kv;
  in.write = true;
  PlannerConfig d;
  d.visit(in);
  EXPECT_EQ(d.rollouts, 7);
  EXPECT_EQ(d.horizon, 0.75);
  EXPECT_EQ(d.interpolation, "linear");
  EXPECT_EQ(d.noise, 0.3);
  EXPECT_TRUE(d.deterministic);
  EXPECT_EQ(d.seed, 123456789012345LL);
  EXPECT_EQ(d.effective_threads(), 1);
}

void expect_invalid(PlannerConfig c, const std::string& field) {
  try {
    validate(c);
    ADD_FAILURE() << "accepted invalid " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("planner." + field), std::string::npos) << e.what();
  }
}

TEST(PlannerConfig, InvalidValuesGiveClearErrors) {
  PlannerConfig c;
  c.rollouts = 0;
  expect_invalid(c, "rollouts");
  c = {};
  c.rollouts = -3;
  expect_invalid(c, "rollouts");
  c = {};
  c.horizon = 0.0;
  expect_invalid(c, "horizon");
  c = {};
  c.horizon = -1.0;
  expect_invalid(c, "horizon");
  c = {};
  c.horizon = std::nan("");
  expect_invalid(c, "horizon");
  c = {};
  c.noise = std::nan("");
  expect_invalid(c, "noise");
  c = {};
  c.noise = -0.1;
  expect_invalid(c, "noise");
  c = {};
  c.knots = 0;
  expect_invalid(c, "knots");
  c = {};
  c.interpolation = "bezier";
  expect_invalid(c, "interpolation");
  c = {};
  c.temperature = -1;
  expect_invalid(c, "temperature");
  c = {};
  c.discount = 0.0;
  expect_invalid(c, "discount");
  c = {};
  c.threads = 0;
  expect_invalid(c, "threads");
  c = {};
  c.max_target_speed = -0.5;
  expect_invalid(c, "max_target_speed");
  c = {};
  c.held_pose_target_speed = std::nan("");
  expect_invalid(c, "held_pose_target_speed");
  // The message says what is allowed.
  c = {};
  c.rollouts = 0;
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(">= 1"), std::string::npos) << e.what();
  }
}

TEST(PreviewConfig, VisitNestsThePlannerAndValidates) {
  PreviewConfig p;
  EXPECT_NO_THROW(validate(p));
  TextVisitor v;
  p.visit(v);
  EXPECT_EQ(v.kv.count("planner.rollouts"), 1u);
  EXPECT_EQ(v.kv.count("control_hz"), 1u);
  p.control_hz = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.physics_hz = 10;  // below control_hz
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.planner.noise = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace grove::plan
