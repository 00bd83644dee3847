#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"

using namespace grove::model;

namespace {
ModelSpec mjcf(const std::string& body, const std::string& head = "", const LoadOptions& o = {}) {
  return load_model_from_string("<mujoco model='t'>" + head + "<worldbody>" + body + "</worldbody></mujoco>",
                                "test.xml", o);
}
void expect_same_rotation(const Quat& a, const Quat& b, double tol = 1e-9) {
  double d = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  EXPECT_NEAR(d, 1.0, tol) << "quats " << a[0] << " " << a[1] << " " << a[2] << " " << a[3] << " vs " << b[0]
                           << " " << b[1] << " " << b[2] << " " << b[3];
}
const char* kBall = "<geom type='sphere' size='0.1'/>";
}  // namespace

TEST(Mjcf, OrientationsAgree) {
  // 90 degrees about z in every notation.
  const double s = std::sqrt(0.5);
  std::string b;
  b += std::string("<body name='q' quat='") + std::to_string(s) + " 0 0 " + std::to_string(s) + "'>" + kBall + "</body>";
  b += std::string("<body name='e' euler='0 0 90'>") + kBall + "</body>";
  b += std::string("<body name='a' axisangle='0 0 2 90'>") + kBall + "</body>";
  b += std::string("<body name='x' xyaxes='0 1 0 -1 0 0'>") + kBall + "</body>";
  ModelSpec m = mjcf(b);
  Quat ref{s, 0, 0, s};
  for (const char* n : {"q", "e", "a", "x"}) expect_same_rotation(m.bodies[m.body_index(n)].quat, ref);
  // zaxis: +z onto +x is 90 degrees about +y.
  ModelSpec z = mjcf(std::string("<body name='z' zaxis='1 0 0'>") + kBall + "</body>" +
                     "<body name='ry' euler='0 90 0'>" + kBall + "</body>");
  expect_same_rotation(z.bodies[0].quat, z.bodies[1].quat);
  expect_same_rotation(z.bodies[0].quat, {s, 0, s, 0});
}

TEST(Mjcf, EulerSequenceAndRadians) {
  // Intrinsic xyz: q = qx * qy * qz; extrinsic XYZ: q = qz * qy * qx.
  ModelSpec in = mjcf(std::string("<body euler='0.3 0.5 0.7'>") + kBall + "</body>",
                      "<compiler angle='radian' eulerseq='xyz'/>");
  ModelSpec ex = mjcf(std::string("<body euler='0.3 0.5 0.7'>") + kBall + "</body>",
                      "<compiler angle='radian' eulerseq='XYZ'/>");
  Quat qx = qaxisangle({1, 0, 0}, 0.3), qy = qaxisangle({0, 1, 0}, 0.5), qz = qaxisangle({0, 0, 1}, 0.7);
  expect_same_rotation(in.bodies[0].quat, qmul(qmul(qx, qy), qz));
  expect_same_rotation(ex.bodies[0].quat, qmul(qmul(qz, qy), qx));
}

TEST(Mjcf, DefaultsChildclassAndClass) {
  const char* head =
      "<default>"
      "  <geom friction='0.5' rgba='1 0 0 1'/>"
      "  <joint damping='1' armature='0.1'/>"
      "  <default class='limb'>"
      "    <geom type='capsule' size='0.05'/>"
      "    <joint damping='3' range='-10 10'/>"
      "    <default class='stiff'><joint stiffness='7'/></default>"
      "  </default>"
      "</default>";
  std::string body =
      "<body name='a' childclass='limb'>"
      "  <joint name='j1'/>"
      "  <joint name='j2' class='stiff'/>"
      "  <geom name='g1' fromto='0 0 0 0 0 -0.4'/>"
      "  <body name='b' pos='0 0 -0.4'><joint name='j3' class='main' type='slide'/>"
      "    <geom name='g2' type='sphere' size='0.1' friction='0.9'/></body>"
      "</body>";
  ModelSpec m = mjcf(body, head);
  const JointSpec& j1 = m.joints[m.joint_index("j1")];
  const JointSpec& j2 = m.joints[m.joint_index("j2")];
  const JointSpec& j3 = m.joints[m.joint_index("j3")];
  EXPECT_DOUBLE_EQ(j1.damping, 3.0);
  EXPECT_DOUBLE_EQ(j1.armature, 0.1);  // inherited from main through limb
  EXPECT_TRUE(j1.limited);             // limited="auto" with a range
  EXPECT_NEAR(j1.range_hi, 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(j2.stiffness, 7.0);
  EXPECT_DOUBLE_EQ(j2.damping, 3.0);
  EXPECT_DOUBLE_EQ(j3.damping, 1.0);  // class='main' overrides the childclass
  EXPECT_FALSE(j3.limited);
  EXPECT_EQ(j3.type, JointType::Slide);
  const GeomSpec& g1 = m.geoms[0];
  EXPECT_EQ(g1.type, GeomType::Capsule);
  EXPECT_DOUBLE_EQ(g1.friction[0], 0.5);
  EXPECT_FLOAT_EQ(g1.rgba[0], 1.0f);
  EXPECT_DOUBLE_EQ(m.geoms[1].friction[0], 0.9);
  // Unknown class is an error with the line.
  try {
    mjcf("<body><geom class='nope' size='1'/></body>");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("test.xml:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos);
  }
}

TEST(Mjcf, FromtoCapsule) {
  ModelSpec m = mjcf("<body><joint/><geom name='c' type='capsule' fromto='0 0 0 0.3 0 0.4' size='0.05'/></body>");
  const GeomSpec& g = m.geoms[0];
  EXPECT_NEAR(g.size[0], 0.05, 1e-12);
  EXPECT_NEAR(g.size[1], 0.25, 1e-12);
  EXPECT_NEAR(g.pos[0], 0.15, 1e-12);
  EXPECT_NEAR(g.pos[2], 0.2, 1e-12);
  Vec3 z = qrotate(g.quat, {0, 0, 1});
  EXPECT_NEAR(z[0], 0.6, 1e-12);
  EXPECT_NEAR(z[2], 0.8, 1e-12);
}

TEST(Mjcf, InertiaFromGeomsMatchesAnalytic) {
  // Sphere r=0.1 density 1000 at the origin plus a box 0.1x0.2x0.3 (half sizes) of mass 2 at x=1.
  ModelSpec m = mjcf(
      "<body><freejoint/><geom type='sphere' size='0.1'/>"
      "<geom type='box' size='0.1 0.2 0.3' mass='2' pos='1 0 0'/></body>");
  const BodySpec& b = m.bodies[0];
  double ms = 1000 * 4.0 / 3.0 * M_PI * 0.001;
  EXPECT_NEAR(b.mass, ms + 2.0, 1e-9);
  double cx = 2.0 / (ms + 2.0);
  EXPECT_NEAR(b.com[0], cx, 1e-12);
  double is = 0.4 * ms * 0.01;
  double ixx = is + 2.0 / 3.0 * (0.04 + 0.09);
  double iyy = is + ms * cx * cx + 2.0 / 3.0 * (0.01 + 0.09) + 2.0 * (1 - cx) * (1 - cx);
  double izz = is + ms * cx * cx + 2.0 / 3.0 * (0.01 + 0.04) + 2.0 * (1 - cx) * (1 - cx);
  EXPECT_NEAR(b.inertia[0], ixx, 1e-9);
  EXPECT_NEAR(b.inertia[1], iyy, 1e-9);
  EXPECT_NEAR(b.inertia[2], izz, 1e-9);
  EXPECT_NEAR(b.inertia[3], 0.0, 1e-12);

  // Capsule along z: MuJoCo's cylinder + hemispheres formula.
  ModelSpec c = mjcf("<body><freejoint/><geom type='capsule' size='0.1 0.2'/></body>");
  double r = 0.1, h = 0.4;
  double mc = 1000 * M_PI * r * r * h, mh = 1000 * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(c.bodies[0].mass, mc + mh, 1e-9);
  EXPECT_NEAR(c.bodies[0].inertia[0], mc * (3 * r * r + h * h) / 12 + mh * (0.4 * r * r + h * h / 4 + 3 * h * r / 8), 1e-9);
  EXPECT_NEAR(c.bodies[0].inertia[2], (0.4 * mh + 0.5 * mc) * r * r, 1e-9);

  // Explicit <inertial> wins (inertiafromgeom auto); rotated diaginertia.
  ModelSpec e = mjcf(
      "<body><freejoint/><geom type='sphere' size='1'/>"
      "<inertial pos='0 0 0.5' mass='3' diaginertia='1 2 3' euler='0 0 90'/></body>");
  EXPECT_DOUBLE_EQ(e.bodies[0].mass, 3.0);
  EXPECT_NEAR(e.bodies[0].inertia[0], 2.0, 1e-12);
  EXPECT_NEAR(e.bodies[0].inertia[1], 1.0, 1e-12);
  EXPECT_NEAR(e.bodies[0].com[2], 0.5, 1e-12);
  ModelSpec t = mjcf(
      "<body><freejoint/><geom type='sphere' size='0.1'/><inertial pos='0 0 0' mass='3' diaginertia='1 1 1'/></body>",
      "<compiler inertiafromgeom='true'/>");
  EXPECT_NEAR(t.bodies[0].mass, ms, 1e-9);
}

TEST(Mjcf, OptionActuatorsCamerasSites) {
  ModelSpec m = load_model_from_string(
      "<mujoco><option timestep='0.01' gravity='0 0 -1'/>"
      "<worldbody><camera name='fixed' pos='0 -3 1' xyaxes='1 0 0 0 0 1'/>"
      "<body name='b'><joint name='h' range='-90 90'/><geom size='0.1'/>"
      "<site name='tip' pos='0 0 1'/><camera name='cam' mode='trackcom' fovy='60'/></body></worldbody>"
      "<actuator><motor name='m' joint='h' gear='50' ctrlrange='-1 1'/>"
      "<position name='p' joint='h' kp='100' kv='5' forcerange='-30 30'/></actuator></mujoco>",
      "opt.xml");
  EXPECT_DOUBLE_EQ(m.option.timestep, 0.01);
  EXPECT_DOUBLE_EQ(m.option.gravity[2], -1.0);
  ASSERT_EQ(m.actuators.size(), 2u);
  EXPECT_DOUBLE_EQ(m.actuators[0].gear, 50);
  EXPECT_DOUBLE_EQ(m.actuators[0].kp, 50);  // documented default: kp = gear
  EXPECT_DOUBLE_EQ(m.actuators[0].kd, 5);   // kd = 0.1 gear
  EXPECT_DOUBLE_EQ(m.actuators[0].ctrl_hi, 1);
  EXPECT_DOUBLE_EQ(m.actuators[1].kp, 100);
  EXPECT_DOUBLE_EQ(m.actuators[1].kd, 5);
  EXPECT_DOUBLE_EQ(m.actuators[1].force_limit, 30);
  EXPECT_LT(m.actuators[1].ctrl_lo, -1000);  // unlimited control
  ASSERT_EQ(m.cameras.size(), 2u);
  EXPECT_EQ(m.cameras[0].body, -1);
  EXPECT_FALSE(m.cameras[0].track);
  EXPECT_TRUE(m.cameras[1].track);
  EXPECT_DOUBLE_EQ(m.cameras[1].fovy_deg, 60);
  ASSERT_EQ(m.sites.size(), 1u);
  EXPECT_EQ(m.sites[0].body, 0);
}

TEST(Mjcf, WarningsAndStrictMode) {
  std::string text =
      "<mujoco><worldbody><body name='b'><joint name='h'/><geom size='0.1' condim='1'/></body></worldbody>"
      "<tendon><fixed name='t'><joint joint='h' coef='1'/></fixed></tendon>"
      "<equality><joint joint1='h'/></equality><sensor><jointpos joint='h'/></sensor></mujoco>";
  ModelSpec m = load_model_from_string(text, "warn.xml");
  ASSERT_GE(m.warnings.size(), 3u);
  bool tendon = false, equality = false, condim = false;
  for (auto& w : m.warnings) {
    tendon |= w.find("tendon") != std::string::npos && w.find("warn.xml:1") != std::string::npos;
    equality |= w.find("equality") != std::string::npos;
    condim |= w.find("condim") != std::string::npos;
    EXPECT_EQ(w.find("sensor"), std::string::npos) << w;
  }
  EXPECT_TRUE(tendon);
  EXPECT_TRUE(equality);
  EXPECT_TRUE(condim);
  LoadOptions strict;
  strict.strict = true;
  EXPECT_THROW(load_model_from_string(text, "warn.xml", strict), ModelError);
  // A clean model loads in strict mode.
  EXPECT_NO_THROW(load_model_from_string(
      "<mujoco><worldbody><body><joint/><geom size='0.1'/></body></worldbody></mujoco>", "ok.xml", strict));
}

TEST(Mjcf, IncludeAndMeshdir) {
  // Include is resolved relative to the including file (a temp dir here).
  std::string dir = testing::TempDir() + "grove_mjcf_include";
  std::string cmd = "mkdir -p " + dir;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  {
    FILE* f = std::fopen((dir + "/part.xml").c_str(), "w");
    std::fputs("<mujoco><body name='inc'><joint/><geom size='0.2'/></body></mujoco>", f);
    std::fclose(f);
  }
  ModelSpec m = load_model_from_string("<mujoco><worldbody><include file='part.xml'/></worldbody></mujoco>",
                                       dir + "/main.xml");
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_EQ(m.bodies[0].name, "inc");
  EXPECT_NE(m.bodies[0].where.file.find("part.xml"), std::string::npos);
}
