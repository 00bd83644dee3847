// Fixed-joint chains are lumped into one rigid body (MuJoCo / PyBullet semantics), and binary
// STL meshes are told from ASCII by their size, not by a leading "solid".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Eigenvalues>

#include "engine/model/mass_properties.h"
#include "engine/model/mesh_loader.h"
#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"

using namespace grove::model;

namespace {

void write(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f) << path;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

// base -j1-> arm -fixed-> sensor (massless frame, yaw 90) -fixed-> tool -j2-> finger
const char* kLump = R"(<robot name="lump">
 <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial></link>
 <link name="arm"><inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.01" iyy="0.02" izz="0.03"/></inertial>
   <collision><geometry><sphere radius="0.05"/></geometry></collision></link>
 <link name="sensor"/>
 <link name="tool"><inertial><origin xyz="0.1 0 0"/><mass value="3"/><inertia ixx="0.004" iyy="0.005" izz="0.006"/></inertial>
   <collision><origin xyz="0.1 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
 <link name="finger"><inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001"/></inertial></link>
 <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
   <limit lower="-1" upper="1" effort="10"/></joint>
 <joint name="fs" type="fixed"><parent link="arm"/><child link="sensor"/><origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/></joint>
 <joint name="ft" type="fixed"><parent link="sensor"/><child link="tool"/><origin xyz="0 0 0.2"/></joint>
 <joint name="j2" type="revolute"><parent link="tool"/><child link="finger"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
   <limit lower="-1" upper="1" effort="5"/></joint>
</robot>)";

}  // namespace

TEST(UrdfFixedJoints, ChainIsLumpedIntoTheParentBody) {
  ModelSpec s = load_model_from_string(kLump, "lump.urdf");
  ASSERT_EQ(s.bodies.size(), 3u);  // sensor and tool are part of arm
  EXPECT_EQ(s.bodies[1].name, "arm");
  EXPECT_EQ(s.bodies[2].name, "finger");
  EXPECT_EQ(s.bodies[2].parent, 1);
  EXPECT_DOUBLE_EQ(s.total_mass(), 6.5);
  const BodySpec& arm = s.bodies[1];
  EXPECT_NEAR(arm.mass, 4.0, 1e-12);
  // Tool com (0.1, 0, 0) in its frame = (0, 0.1, 0.7) in arm's (yaw 90, 0.7 up).
  EXPECT_NEAR(arm.com[0], 0.0, 1e-12);
  EXPECT_NEAR(arm.com[1], 0.3 / 4, 1e-12);
  EXPECT_NEAR(arm.com[2], (0.1 + 3 * 0.7) / 4, 1e-12);
  // Parallel axis theorem about the combined com, written out: arm's part at d1, tool's at d2
  // (tool's inertia turned by yaw 90: its x and y moments swap).
  const double d1y = -0.075, d1z = 0.1 - 0.55, d2y = 0.1 - 0.075, d2z = 0.7 - 0.55;
  EXPECT_NEAR(arm.inertia[0], 0.01 + (d1y * d1y + d1z * d1z) + 0.005 + 3 * (d2y * d2y + d2z * d2z), 1e-12);
  EXPECT_NEAR(arm.inertia[1], 0.02 + d1z * d1z + 0.004 + 3 * d2z * d2z, 1e-12);
  EXPECT_NEAR(arm.inertia[2], 0.03 + d1y * d1y + 0.006 + 3 * d2y * d2y, 1e-12);
  EXPECT_NEAR(arm.inertia[3], 0.0, 1e-12);                             // Ixy
  EXPECT_NEAR(arm.inertia[4], 0.0, 1e-12);                             // Ixz
  EXPECT_NEAR(arm.inertia[5], -(d1y * d1z + 3 * d2y * d2z), 1e-12);   // Iyz
  // The tool's box is re-expressed in arm's frame.
  ASSERT_EQ(arm.geoms.size(), 2u);
  const GeomSpec& box = s.geoms[arm.geoms[1]];
  EXPECT_EQ(box.type, GeomType::Box);
  EXPECT_NEAR(box.pos[1], 0.1, 1e-12);
  EXPECT_NEAR(box.pos[2], 0.7, 1e-12);
  EXPECT_NEAR(std::fabs(box.quat[3]), std::sqrt(0.5), 1e-12);
  // The lumped links' frames stay as sites.
  ASSERT_EQ(s.sites.size(), 2u);
  EXPECT_EQ(s.sites[0].name, "sensor");
  EXPECT_EQ(s.sites[0].body, 1);
  EXPECT_NEAR(s.sites[0].pos[2], 0.5, 1e-12);
  EXPECT_NEAR(s.sites[1].pos[2], 0.7, 1e-12);
  // The finger's joint origin was given in tool's frame: (0.3, 0, 0) there is (0, 0.3, 0.7) in arm's.
  EXPECT_NEAR(s.bodies[2].pos[0], 0.0, 1e-12);
  EXPECT_NEAR(s.bodies[2].pos[1], 0.3, 1e-12);
  EXPECT_NEAR(s.bodies[2].pos[2], 0.7, 1e-12);
  Vec3 axis_in_arm = qrotate(s.bodies[2].quat, s.joints[s.bodies[2].joints[0]].axis);
  EXPECT_NEAR(axis_in_arm[1], 1.0, 1e-12);
}

TEST(UrdfFixedJoints, MasslessLeafFrameNoLongerFails) {
  // A sensor frame on a fixed joint used to fail: "moving body has no mass".
  ModelSpec s = load_model_from_string(
      "<robot name='r'><link name='world'/>"
      "<link name='b'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial></link>"
      "<link name='imu'/>"
      "<joint name='f' type='floating'><parent link='world'/><child link='b'/></joint>"
      "<joint name='i' type='fixed'><parent link='b'/><child link='imu'/><origin xyz='0.1 0 0'/></joint></robot>",
      "imu.urdf");
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(s.bodies[0].mass, 1.0);
  ASSERT_EQ(s.sites.size(), 1u);
  EXPECT_EQ(s.sites[0].name, "imu");
}

TEST(UrdfFixedJoints, G1TorsoMatchesUnitreesMjcf) {
  // Unitree's own MJCF of the G1 lumps head, logo and waist support into torso_link:
  // mass 9.598, com (0.00331658 0.000261533 0.179856), principal moments
  // 0.12407 0.111951 0.0325382. Our lumping of the URDF must agree.
  const std::string path = std::string(GROVE_SOURCE_DIR) + "/models/g1/g1_29dof.urdf";
  LoadOptions o;
  o.urdf_floating_base = true;
  ModelSpec s = load_model(path, o);
  EXPECT_EQ(s.bodies.size(), 30u);
  EXPECT_EQ(s.dof_count(), 6 + 29);
  const BodySpec& t = s.bodies[s.body_index("torso_link")];
  EXPECT_NEAR(t.mass, 9.598, 3e-3);
  EXPECT_NEAR(t.com[0], 0.00331658, 2e-4);
  EXPECT_NEAR(t.com[1], 0.000261533, 2e-4);
  EXPECT_NEAR(t.com[2], 0.179856, 2e-4);
  Eigen::Matrix3d I;
  Mat3 m = inertia_matrix(t.inertia);
  for (int i = 0; i < 9; ++i) I(i / 3, i % 3) = m[i];
  Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  EXPECT_NEAR(ev[0], 0.0325382, 5e-4);
  EXPECT_NEAR(ev[1], 0.111951, 5e-4);
  EXPECT_NEAR(ev[2], 0.12407, 5e-4);
  // Hands lumped into the wrist yaw links (MJCF: 0.254576 kg); IMU frames kept as sites.
  EXPECT_NEAR(s.bodies[s.body_index("left_wrist_yaw_link")].mass, 0.254576, 1e-5);
  bool imu = false;
  for (const auto& st : s.sites) imu |= st.name == "imu_in_torso" && st.body == s.body_index("torso_link");
  EXPECT_TRUE(imu);
  // Meshes loaded (36 STL files, the binary ones starting with "solid" included); feet collide
  // through their 4 spheres each.
  EXPECT_EQ(s.meshes.size(), 36u);
  int foot_spheres = 0;
  for (int g : s.bodies[s.body_index("left_ankle_roll_link")].geoms)
    foot_spheres += s.geoms[g].type == GeomType::Sphere && !s.geoms[g].visual_only;
  EXPECT_EQ(foot_spheres, 4);
  EXPECT_NEAR(s.total_mass(), 35.1, 0.2);
}

TEST(UrdfFixedJoints, MissingMeshNamesFileAndLink) {
  try {
    load_model_from_string(
        "<robot name='r'><link name='a'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial>"
        "<collision><geometry><mesh filename='meshes/gone.STL'/></geometry></collision></link></robot>",
        "/tmp/grove_missing_mesh.urdf");
    FAIL() << "a missing mesh must fail";
  } catch (const ModelError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("gone.STL"), std::string::npos) << w;
    EXPECT_NE(w.find("link 'a'"), std::string::npos) << w;
    EXPECT_NE(w.find("not found"), std::string::npos) << w;
  }
}

TEST(MeshLoader, BinaryStlWhoseHeaderSaysSolid) {
  const std::string d = testing::TempDir();
  // 80-byte header starting with "solid" (as some exporters write), 2 triangles sharing an edge.
  std::string bin = "solid exported by a CAD tool";
  bin.resize(80, ' ');
  uint32_t n = 2;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  float t1[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  float t2[12] = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  for (const float* t : {t1, t2}) {
    bin.append(reinterpret_cast<const char*>(t), 48);
    bin.append(2, '\0');
  }
  ASSERT_EQ(bin.size(), 84u + 50u * 2u);
  write(d + "/solid_binary.STL", bin);
  MeshData m = load_mesh(d + "/solid_binary.STL", {1, 1, 1}, {});
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.vertices.size(), 4u * 3u);  // the shared edge's vertices merged
  // One byte short is not binary; as ASCII it is garbage: a clear error, not a crash.
  write(d + "/solid_short.STL", bin.substr(0, bin.size() - 1));
  EXPECT_THROW(load_mesh(d + "/solid_short.STL", {1, 1, 1}, {}), ModelError);
}
