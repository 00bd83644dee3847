// Loading MuJoCo's own sample models (Debian libmujoco-samples), when installed.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"

using namespace grove::model;

namespace {
const char* kHumanoid = "/usr/share/mujoco/model/humanoid/humanoid.xml";
const char* kModelDir = "/usr/share/mujoco/model";

bool exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

void walk(const std::string& dir, std::vector<std::string>* out, int depth = 0) {
  if (depth > 8) return;
  DIR* d = opendir(dir.c_str());
  if (!d) return;
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    std::string p = dir + "/" + n;
    struct stat st;
    if (stat(p.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) walk(p, out, depth + 1);
    else if (n.size() > 4 && n.substr(n.size() - 4) == ".xml") out->push_back(p);
  }
  closedir(d);
}
}  // namespace

TEST(MujocoModels, HumanoidLoadsWith27Dof) {
  if (!exists(kHumanoid)) GTEST_SKIP() << kHumanoid << " not installed (Debian package libmujoco-samples)";
  ModelSpec s = load_model(kHumanoid);
  EXPECT_EQ(s.dof_count(), 27);
  int hinges = 0, frees = 0;
  for (auto& j : s.joints) {
    hinges += j.type == JointType::Hinge;
    frees += j.type == JointType::Free;
  }
  EXPECT_EQ(frees, 1);
  EXPECT_EQ(hinges, 21);
  EXPECT_EQ(s.actuators.size(), 21u);
  EXPECT_EQ(s.bodies.size(), 16u);
  EXPECT_EQ(s.bodies[0].name, "torso");
  EXPECT_EQ(s.joints[0].type, JointType::Free);
  EXPECT_DOUBLE_EQ(s.option.timestep, 0.005);
  // Defaults: big_stiff_joint inherits damping 5 from big_joint, stiffness 20 its own.
  const JointSpec& az = s.joints[s.joint_index("abdomen_z")];
  EXPECT_DOUBLE_EQ(az.damping, 5.0);
  EXPECT_DOUBLE_EQ(az.stiffness, 20.0);
  EXPECT_DOUBLE_EQ(az.armature, 0.01);
  EXPECT_TRUE(az.limited);
  EXPECT_NEAR(az.range_lo, -45 * M_PI / 180, 1e-12);
  // Geom friction from the "body" class.
  EXPECT_DOUBLE_EQ(s.geoms[s.bodies[0].geoms[0]].friction[0], 0.7);
  // MuJoCo reports a total mass of about 40.8 kg for this model.
  EXPECT_NEAR(s.total_mass(), 40.8, 0.5);
  EXPECT_EQ(s.world_geoms.size(), 1u);
  EXPECT_EQ(s.geoms[s.world_geoms[0]].type, GeomType::Plane);
  double h = standing_height(s);
  EXPECT_GT(h, 1.4);
  EXPECT_LT(h, 1.8);
  EXPECT_EQ(dof_names(s).size(), 21u);
}

TEST(MujocoModels, EverySampleLoadsOrFailsCleanly) {
  if (!exists(kModelDir)) GTEST_SKIP() << kModelDir << " not installed (Debian package libmujoco-samples)";
  std::vector<std::string> files;
  walk(kModelDir, &files);
  ASSERT_FALSE(files.empty());
  int loaded = 0;
  for (const auto& f : files) {
    try {
      ModelSpec s = load_model(f);
      ++loaded;
      (void)standing_height(s);
      (void)forward_kinematics(s, {});
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(".xml"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
}
