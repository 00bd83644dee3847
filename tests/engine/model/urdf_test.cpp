#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/model/kinematics.h"
#include "engine/model/mesh_loader.h"
#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"
#include "engine/model/urdf_importer.h"

using namespace grove::model;

namespace {
std::string temp_dir(const std::string& name) {
  std::string d = testing::TempDir() + "grove_model_" + name;
  std::string cmd = "mkdir -p '" + d + "/meshes' '" + d + "/urdf'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return d;
}
void write(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f) << path;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}
// A unit cube [0,1]^3 as ASCII STL (12 triangles, outward normals).
std::string cube_stl() {
  const int q[6][4][3] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  std::string s = "solid cube\n";
  auto v = [](const int* p) {
    return "      vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  };
  for (auto& f : q) {
    for (int t = 0; t < 2; ++t) {
      s += "  facet normal 0 0 0\n    outer loop\n";
      s += v(f[0]) + v(f[1 + t]) + v(f[2 + t]);
      s += "    endloop\n  endfacet\n";
    }
  }
  return s + "endsolid cube\n";
}

const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="upper">
    <inertial><mass value="1"/><inertia ixx="0.02" iyy="0.02" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.03" length="0.5"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.03" length="0.5"/></geometry></collision>
  </link>
  <link name="lower">
    <inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.001"/></inertial>
    <collision><geometry><mesh filename="package://armpkg/meshes/cube.stl" scale="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="tool"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="40" velocity="3"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/><origin xyz="0 0 0.5"/><axis xyz="0 2 0"/>
    <limit effort="10" velocity="3"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="lower"/><child link="tool"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.05" effort="5" velocity="1"/>
  </joint>
</robot>
)";
}  // namespace

TEST(MeshLoader, AsciiAndBinaryStl) {
  std::string d = temp_dir("stl");
  write(d + "/meshes/cube.stl", cube_stl());
  MeshData m = load_mesh(d + "/meshes/cube.stl", {2, 2, 2}, {"x.urdf", 3, "link 'a'"});
  EXPECT_EQ(m.indices.size(), 36u);
  float mx = 0;
  for (float v : m.vertices) mx = std::fmax(mx, v);
  EXPECT_FLOAT_EQ(mx, 2.0f);
  // Binary STL: one triangle.
  std::string bin(80, ' ');
  uint32_t n = 1;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(tri), sizeof tri);
  bin.append(2, '\0');
  write(d + "/meshes/tri.stl", bin);
  MeshData t = load_mesh(d + "/meshes/tri.stl", {1, 1, 1}, {});
  EXPECT_EQ(t.indices.size(), 3u);
  // Missing and empty files name the file and the referencing element.
  try {
    load_mesh(d + "/meshes/nope.stl", {1, 1, 1}, {"robot.urdf", 7, "link 'hand' collision"});
    FAIL();
  } catch (const ModelError& e) {
    std::string w = e.what();
    EXPECT_NE(w.find("nope.stl"), std::string::npos);
    EXPECT_NE(w.find("robot.urdf:7"), std::string::npos);
    EXPECT_NE(w.find("link 'hand'"), std::string::npos);
  }
  write(d + "/meshes/empty.stl", "");
  EXPECT_THROW(load_mesh(d + "/meshes/empty.stl", {1, 1, 1}, {}), ModelError);
  write(d + "/meshes/junk.stl", "this is not a mesh at all\n");
  EXPECT_THROW(load_mesh(d + "/meshes/junk.stl", {1, 1, 1}, {}), ModelError);
}

TEST(Urdf, ArmWithStlMesh) {
  std::string d = temp_dir("arm");
  write(d + "/meshes/cube.stl", cube_stl());
  write(d + "/urdf/arm.urdf", kArm);
  ModelSpec s = load_model(d + "/urdf/arm.urdf");
  ASSERT_EQ(s.bodies.size(), 4u);
  EXPECT_EQ(s.bodies[0].name, "base");
  EXPECT_EQ(s.bodies[1].name, "upper");
  EXPECT_EQ(s.bodies[1].parent, 0);
  EXPECT_EQ(s.bodies[3].parent, 2);
  ASSERT_EQ(s.joints.size(), 3u);
  EXPECT_EQ(s.joints[0].type, JointType::Hinge);
  EXPECT_TRUE(s.joints[0].limited);
  EXPECT_DOUBLE_EQ(s.joints[0].range_lo, -1.5);
  EXPECT_DOUBLE_EQ(s.joints[0].damping, 0.5);
  EXPECT_FALSE(s.joints[1].limited);  // continuous
  EXPECT_NEAR(s.joints[1].axis[1], 1.0, 1e-12);  // normalised
  EXPECT_EQ(s.joints[2].type, JointType::Slide);
  // rpy yaw 90 degrees.
  Quat q = s.bodies[1].quat;
  EXPECT_NEAR(std::fabs(q[0]), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(std::fabs(q[3]), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(s.bodies[1].pos[2], 0.1, 1e-12);
  // Effort limits became actuators with the documented default gains.
  ASSERT_EQ(s.actuators.size(), 3u);
  EXPECT_DOUBLE_EQ(s.actuators[0].force_limit, 40);
  EXPECT_DOUBLE_EQ(s.actuators[0].ctrl_hi, 40);
  EXPECT_DOUBLE_EQ(s.actuators[0].kp, kUrdfKpPerEffort * 40);
  EXPECT_DOUBLE_EQ(s.actuators[0].kd, kUrdfKdPerKp * kUrdfKpPerEffort * 40);
  // Mesh resolved via package:// relative to the URDF's parent directory, scaled.
  ASSERT_EQ(s.meshes.size(), 1u);
  const GeomSpec* mesh_geom = nullptr;
  for (int g : s.bodies[2].geoms)
    if (s.geoms[g].type == GeomType::Mesh) mesh_geom = &s.geoms[g];
  ASSERT_TRUE(mesh_geom);
  EXPECT_NEAR(mesh_geom->size[0], 0.05, 1e-6);
  // Visual geoms are visual-only, with the named material's colour.
  int visuals = 0;
  for (int g : s.bodies[1].geoms)
    if (s.geoms[g].visual_only) {
      ++visuals;
      EXPECT_FLOAT_EQ(s.geoms[g].rgba[2], 1.0f);
      EXPECT_EQ(s.geoms[g].contype, 0);
    }
  EXPECT_EQ(visuals, 1);
  EXPECT_DOUBLE_EQ(s.total_mass(), 3.6);
  // Base is welded to the world; 3 dofs.
  EXPECT_EQ(dof_names(s).size(), 3u);
  // FK: shoulder +90 deg about local y (which after yaw 90 is world -x)...
  auto st = forward_kinematics(s, {0, 0, 0});
  EXPECT_NEAR(st[body_index(2, body_state::kPos + 2)], 0.6, 1e-6);
}

TEST(Urdf, FloatingBaseOptionAndWorldLink) {
  std::string d = temp_dir("float");
  write(d + "/meshes/cube.stl", cube_stl());
  write(d + "/urdf/arm.urdf", kArm);
  LoadOptions o;
  o.urdf_floating_base = true;
  ModelSpec s = load_model(d + "/urdf/arm.urdf", o);
  ASSERT_EQ(s.joints.size(), 4u);
  EXPECT_EQ(s.joints[0].type, JointType::Free);
  EXPECT_EQ(s.actuators[0].joint, 1);
  ModelSpec w = load_model_from_string(
      "<robot name='r'><link name='world'/>"
      "<link name='b'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial></link>"
      "<joint name='f' type='floating'><parent link='world'/><child link='b'/><origin xyz='0 0 1'/></joint></robot>",
      "w.urdf");
  ASSERT_EQ(w.bodies.size(), 1u);
  EXPECT_EQ(w.bodies[0].parent, -1);
  EXPECT_EQ(w.joints[0].type, JointType::Free);
  EXPECT_DOUBLE_EQ(w.bodies[0].pos[2], 1.0);
}

TEST(Urdf, MeshSearchPaths) {
  std::string d = temp_dir("search");
  std::string other = testing::TempDir() + "grove_model_search_pkgs";
  ASSERT_EQ(std::system(("mkdir -p '" + other + "/mypkg/m'").c_str()), 0);
  write(other + "/mypkg/m/c.stl", cube_stl());
  std::string urdf =
      "<robot name='r'><link name='a'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1'/></inertial>"
      "<visual><geometry><mesh filename='package://mypkg/m/c.stl'/></geometry></visual></link></robot>";
  EXPECT_THROW(load_model_from_string(urdf, d + "/urdf/r.urdf"), ModelError);
  LoadOptions o;
  o.search_paths = {other};
  ModelSpec s = load_model_from_string(urdf, d + "/urdf/r.urdf", o);
  EXPECT_EQ(s.meshes.size(), 1u);
}

TEST(MeshLoader, ObjAndMjcfMeshInertia) {
  std::string d = temp_dir("obj");
  write(d + "/meshes/tet.obj",
        "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  MeshData m = load_mesh(d + "/meshes/tet.obj", {1, 1, 1}, {});
  EXPECT_EQ(m.indices.size(), 12u);
  // A mesh cube in MJCF: mass and inertia equal the analytic solid cube.
  write(d + "/meshes/cube.stl", cube_stl());
  ModelSpec s = load_model_from_string(
      "<mujoco><compiler meshdir='meshes'/><asset><mesh name='cube' file='cube.stl' scale='0.2 0.2 0.2'/>"
      "<mesh name='tet' file='tet.obj'/></asset>"
      "<worldbody><body><freejoint/><geom type='mesh' mesh='cube'/></body>"
      "<body pos='2 0 0'><freejoint/><geom type='mesh' mesh='tet' density='6000'/></body></worldbody></mujoco>",
      d + "/m.xml");
  const BodySpec& b = s.bodies[0];
  EXPECT_NEAR(b.mass, 8.0, 1e-6);
  EXPECT_NEAR(b.com[0], 0.1, 1e-6);
  EXPECT_NEAR(b.inertia[0], 8.0 / 6.0 * 0.04, 1e-6);
  EXPECT_NEAR(b.inertia[3], 0.0, 1e-6);
  EXPECT_NEAR(s.bodies[1].mass, 1000.0, 1e-6);  // volume 1/6
  EXPECT_NEAR(s.bodies[1].com[0], 0.25, 1e-6);
  EXPECT_NEAR(s.geoms[0].size[0], 0.1, 1e-6);  // half extent from the mesh
}

TEST(MeshLoader, ColladaKeepsFileCoordinates) {
  std::string d = temp_dir("dae");
  write(d + "/meshes/tri.dae", R"DAE(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="pos"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)DAE");
  MeshData m = load_mesh(d + "/meshes/tri.dae", {2, 2, 2}, {});
  ASSERT_EQ(m.indices.size(), 3u);
  ASSERT_EQ(m.vertices.size(), 9u);
  float zmax = 0, ymax = 0;
  for (size_t i = 0; i < 9; i += 3) {
    ymax = std::fmax(ymax, m.vertices[i + 1]);
    zmax = std::fmax(zmax, std::fabs(m.vertices[i + 2]));
  }
  EXPECT_FLOAT_EQ(ymax, 2.0f);  // no up-axis rotation applied
  EXPECT_FLOAT_EQ(zmax, 0.0f);
}
