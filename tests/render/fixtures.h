// ModelSpecs and body states built in code for the render tests (no model files needed).
#pragma once

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "engine/model/model_spec.h"
#include "render/scene.h"
#include "engine/model/body_state.h"

namespace grove::render::fixtures {

inline model::Quat quat_z_to(const Eigen::Vector3d& d) {
  Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized());
  return {q.w(), q.x(), q.y(), q.z()};
}

// A capsule geom from a to b (body frame).
inline model::GeomSpec capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                               std::array<float, 4> rgba = {0.8f, 0.6f, 0.4f, 1.0f}) {
  model::GeomSpec g;
  g.type = model::GeomType::Capsule;
  Eigen::Vector3d c = 0.5 * (a + b);
  g.pos = {c.x(), c.y(), c.z()};
  g.quat = quat_z_to(b - a);
  g.size = {r, 0.5 * (b - a).norm(), 0};
  g.rgba = rgba;
  return g;
}

// A humanoid15-shaped model (SMPL bone order, z up, facing +x) with a floor plane.
inline model::ModelSpec humanoid15_fixture() {
  model::ModelSpec s;
  s.name = "humanoid15_fixture";
  struct B { const char* name; int parent; Eigen::Vector3d pos; };
  const std::vector<B> bodies{
      {"pelvis", -1, {0, 0, 0.95}},          {"torso", 0, {0, 0, 0.08}},
      {"head", 1, {0, 0, 0.44}},             {"right_upper_arm", 1, {0, -0.19, 0.38}},
      {"right_lower_arm", 3, {0, -0.08, -0.27}}, {"right_hand", 4, {0, -0.06, -0.24}},
      {"left_upper_arm", 1, {0, 0.19, 0.38}},  {"left_lower_arm", 6, {0, 0.08, -0.27}},
      {"left_hand", 7, {0, 0.06, -0.24}},    {"right_thigh", 0, {0, -0.09, -0.05}},
      {"right_shin", 9, {0, 0, -0.42}},      {"right_foot", 10, {0, 0, -0.40}},
      {"left_thigh", 0, {0, 0.09, -0.05}},   {"left_shin", 12, {0, 0, -0.42}},
      {"left_foot", 13, {0, 0, -0.40}}};  // lint: not a body state
  for (const auto& b : bodies) {
    model::BodySpec bs;
    bs.name = b.name;
    bs.parent = b.parent;
    bs.pos = {b.pos.x(), b.pos.y(), b.pos.z()};
    bs.mass = 4.0;
    s.bodies.push_back(bs);
  }
  auto add = [&](int body, model::GeomSpec g) {
    s.bodies[body].geoms.push_back(int(s.geoms.size()));
    s.geoms.push_back(g);
  };
  using V = Eigen::Vector3d;
  add(0, capsule(V(0, -0.08, 0.02), V(0, 0.08, 0.02), 0.1));
  add(1, capsule(V(0, 0, 0.05), V(0, 0, 0.3), 0.12));
  add(1, capsule(V(0, -0.12, 0.34), V(0, 0.12, 0.34), 0.07));
  model::GeomSpec head;
  head.type = model::GeomType::Sphere;
  head.size = {0.1, 0, 0};
  head.pos = {0, 0, 0.14};
  head.rgba = {0.9f, 0.75f, 0.6f, 1.0f};
  add(2, head);
  for (int side : {0, 1}) {
    const double y = side ? 1 : -1;
    add(3 + 3 * side, capsule(V(0, 0, 0), V(0, 0.08 * y, -0.27), 0.045));
    add(4 + 3 * side, capsule(V(0, 0, 0), V(0, 0.06 * y, -0.24), 0.038));
    model::GeomSpec hand;
    hand.type = model::GeomType::Sphere;
    hand.size = {0.045, 0, 0};
    hand.pos = {0, 0.02 * y, -0.07};
    add(5 + 3 * side, hand);
    add(9 + 3 * side, capsule(V(0, 0, 0), V(0, 0, -0.42), 0.07));
    add(10 + 3 * side, capsule(V(0, 0, 0), V(0, 0, -0.40), 0.05));
    model::GeomSpec foot;
    foot.type = model::GeomType::Box;
    foot.size = {0.11, 0.045, 0.03};
    foot.pos = {0.05, 0, -0.05};
    add(11 + 3 * side, foot);
  }
  model::GeomSpec floor;
  floor.type = model::GeomType::Plane;
  floor.size = {10, 10, 1};
  s.world_geoms.push_back(int(s.geoms.size()));
  s.geoms.push_back(floor);
  model::CameraSpec cam;
  cam.name = "side";
  cam.pos = {0, -3.5, 1.0};
  // Looks along +y (MJCF: -z is the view direction, y up): rotate +90 deg about x.
  Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  cam.quat = {q.w(), q.x(), q.y(), q.z()};
  cam.fovy_deg = 45;
  s.cameras.push_back(cam);
  return s;
}

// A posed set of body states: rotates a few joints of the defined pose (a wave and a step).
inline std::vector<float> posed_states(const model::ModelSpec& s) {
  const int n = int(s.bodies.size());
  std::vector<Eigen::Affine3d> local(n), world(n);
  for (int i = 0; i < n; ++i)
    local[i] = Eigen::Translation3d(s.bodies[i].pos[0], s.bodies[i].pos[1], s.bodies[i].pos[2]) *
               Eigen::Quaterniond::Identity();
  auto rot = [&](const char* name, const Eigen::Vector3d& axis, double deg) {
    int i = s.body_index(name);
    if (i >= 0) local[i].rotate(Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()));
  };
  rot("right_upper_arm", {1, 0, 0}, -100);  // raise the right arm sideways
  rot("right_lower_arm", {1, 0, 0}, -40);
  rot("left_thigh", {0, 1, 0}, -35);        // step forward with the left leg
  rot("left_shin", {0, 1, 0}, 45);
  rot("torso", {0, 1, 0}, 10);
  std::vector<float> out(size_t(n) * model::kBodyStateWidth, 0.0f);
  for (int i = 0; i < n; ++i) {
    world[i] = s.bodies[i].parent >= 0 ? world[s.bodies[i].parent] * local[i] : local[i];
    Eigen::Quaterniond q(world[i].rotation());
    float* st = &out[size_t(i) * model::kBodyStateWidth];
    for (int k = 0; k < 3; ++k) st[k] = float(world[i].translation()[k]);
    model::set_row_quat_wxyz(st, {q.w(), q.x(), q.y(), q.z()});
  }
  return out;
}

}  // namespace grove::render::fixtures
