#include <gtest/gtest.h>

#include "engine/reward/program/program_bodies.h"

namespace grove::reward {
namespace {

TEST(ProgramBodies, IntegerSubscriptsOfTheBodyInputsAreFound) {
  const std::string src =
      "    head_pos = body_pos[:, 2, :]\n"
      "    right_hand_vel = body_vel[ :,  5]\n"
      "    hit = contacts[:, 14]\n"
      "    my_body_pos = other[:, 9]\n"  // not an input name
      "    body_position = x[:, 7]\n";
  const BodiesRead r = bodies_read(src, 15);
  EXPECT_FALSE(r.all);
  EXPECT_EQ(r.bodies, (std::vector<int>{2, 5, 14}));
}

TEST(ProgramBodies, AnyOtherIndexingMeansEveryBody) {
  EXPECT_TRUE(bodies_read("x = body_pos[:, idx, :]", 15).all);
  EXPECT_TRUE(bodies_read("x = body_pos[0]", 15).all);
  EXPECT_TRUE(bodies_read("x = body_pos[:, 99]", 15).all) << "out of range";
  EXPECT_TRUE(bodies_read("return dof_pos.sum(dim=1)", 15).all) << "no body read at all";
}

}  // namespace
}  // namespace grove::reward
