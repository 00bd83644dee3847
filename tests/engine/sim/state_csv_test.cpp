#include <gtest/gtest.h>

#include <cstdio>

#include "engine/sim/state_csv.h"
#include "engine/sim/world.h"
#include "tests/engine/sim/sim_test_util.h"
#include "engine/model/body_state.h"

namespace grove::sim {
namespace {

TEST(StateCsv, RoundTripsAWorldTrajectory) {
  auto spec = testing::load("humanoid15.xml");
  World w(spec);
  std::vector<std::string> names;
  for (const auto& b : spec->bodies) names.push_back(b.name);
  const std::string path = std::string(GROVE_BINARY_DIR) + "/state_csv_test.csv";
  std::vector<std::vector<float>> rows;
  {
    StateCsvWriter out(path, names);
    for (int i = 0; i < 5; ++i) {
      w.step();
      rows.push_back(w.body_states());
      out.write(w.steps(), w.time(), rows.back().data());
    }
    out.close();
  }
  StateTrajectory t = read_state_csv(path);
  ASSERT_EQ(t.frames(), 5);
  ASSERT_EQ(t.bodies(), 15);
  EXPECT_EQ(t.body_names[0], "pelvis");
  EXPECT_EQ(t.steps[4], 5);
  for (int f = 0; f < 5; ++f)
    for (int k = 0; k < 15 * model::kBodyStateWidth; ++k) EXPECT_EQ(t.states[f * 15 * model::kBodyStateWidth + k], rows[f][k]);
  std::remove(path.c_str());
}

void expect_error(const std::string& text, const std::string& where) {
  try {
    parse_state_csv(text, "t.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const StateCsvError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

std::string header() {
  std::string h = "step,time";
  for (const char* s : {"px", "py", "pz", "qx", "qy", "qz", "qw", "vx", "vy", "vz", "wx", "wy", "wz"})
    h += std::string(",a_") + s;
  return h + "\n";
}

TEST(StateCsv, MalformedInputNamesLineAndColumn) {
  const std::string row = "1,0.1,0,0,1,0,0,0,1,0,0,0,0,0,0\n";
  expect_error("", "t.csv:0: no header");
  expect_error("time,step\n", "t.csv:1:1:");
  expect_error("step,time,a_px\n", "t.csv:1: the header has 1 state columns");
  expect_error(header() + row + "2,0.2,0,0,1\n", "t.csv:3: expected 15 fields, found 5");
  expect_error(header() + "x,0.1,0,0,1,0,0,0,1,0,0,0,0,0,0\n", "t.csv:2:1: step");
  expect_error(header() + "1,0.1,0,0,nan,0,0,0,1,0,0,0,0,0,0\n", "t.csv:2:5: a_pz");
  expect_error(header() + "1,0.1,0,0,1,0,0,0,1,0,0,0,0,0,1e999\n", "t.csv:2:15: a_wz");
  expect_error("# c\n" + header() + row + "1,0.1,0,0,1,0,0,0,1,0,0,0,0,0,\n", "t.csv:4:15");
  StateTrajectory ok = parse_state_csv("# grove states v1\n" + header() + row, "t.csv");
  EXPECT_EQ(ok.frames(), 1);
}

}  // namespace
}  // namespace grove::sim
