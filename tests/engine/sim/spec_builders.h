// ModelSpecs built in code for the sim tests (independent of the MJCF importer).
#pragma once

#include <memory>
#include <string>

#include "engine/model/model_spec.h"

namespace grove::sim::testing {

// A sphere body (radius r, mass m) with inertia 2/5 m r^2 at `pos`.
inline model::BodySpec sphere_body(model::ModelSpec& s, const std::string& name, int parent,
                                   model::Vec3 pos, double r, double m) {
  model::BodySpec b;
  b.name = name;
  b.parent = parent;
  b.pos = pos;
  b.mass = m;
  double I = 0.4 * m * r * r;
  b.inertia = {I, I, I, 0, 0, 0};
  model::GeomSpec g;
  g.type = model::GeomType::Sphere;
  g.size = {r, 0, 0};
  g.mass = m;
  s.geoms.push_back(g);
  b.geoms.push_back((int)s.geoms.size() - 1);
  return b;
}

inline int add_floor(model::ModelSpec& s) {
  model::GeomSpec g;
  g.name = "floor";
  g.type = model::GeomType::Plane;
  g.size = {0, 0, 0.05};
  s.geoms.push_back(g);
  s.world_geoms.push_back((int)s.geoms.size() - 1);
  return (int)s.geoms.size() - 1;
}

inline int add_hinge(model::ModelSpec& s, int body, model::Vec3 axis, double lo, double hi,
                     double damping = 0.0, const std::string& name = "") {
  model::JointSpec j;
  j.name = name.empty() ? "j" + std::to_string(s.joints.size()) : name;
  j.type = model::JointType::Hinge;
  j.axis = axis;
  j.limited = lo < hi;
  j.range_lo = lo;
  j.range_hi = hi;
  j.damping = damping;
  s.joints.push_back(j);
  s.bodies[body].joints.push_back((int)s.joints.size() - 1);
  return (int)s.joints.size() - 1;
}

inline int add_pd(model::ModelSpec& s, int joint, double kp, double kd, double limit) {
  model::ActuatorSpec a;
  a.name = s.joints[joint].name;
  a.joint = joint;
  a.kp = kp;
  a.kd = kd;
  a.force_limit = limit;
  a.ctrl_lo = -1e6;
  a.ctrl_hi = 1e6;
  s.actuators.push_back(a);
  return (int)s.actuators.size() - 1;
}

// A pendulum: a sphere bob (mass 1, 0.5 m below its joint) with `nhinges` (1..3) hinges
// about x, y, z; hung from a welded base body (with_base) or directly from the world.
inline std::shared_ptr<const model::ModelSpec> pendulum(int nhinges, double damping,
                                                        bool gravity = true, bool with_base = true) {
  auto s = std::make_shared<model::ModelSpec>();
  s->name = "pendulum";
  s->option.timestep = 0.005;
  if (!gravity) s->option.gravity = {0, 0, 0};
  int parent = -1;
  model::Vec3 pos{0, 0, 1};
  if (with_base) {
    s->bodies.push_back(sphere_body(*s, "base", -1, {0, 0, 1}, 0.05, 5.0));
    parent = 0;
    pos = {0, 0, 0};
  }
  s->bodies.push_back(sphere_body(*s, "bob", parent, pos, 0.1, 1.0));
  const int bob = (int)s->bodies.size() - 1;
  s->bodies[bob].com = {0, 0, -0.5};
  s->geoms.back().pos = {0, 0, -0.5};
  const model::Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < nhinges; ++k) add_hinge(*s, bob, axes[k], 0, 0, damping);
  return s;
}

// A free capsule-less "chain": free root sphere + child spheres on hinges; for generic tests.
inline std::shared_ptr<const model::ModelSpec> chain_on_floor() {
  auto s = std::make_shared<model::ModelSpec>();
  s->name = "chain";
  s->option.timestep = 0.005;
  add_floor(*s);
  s->bodies.push_back(sphere_body(*s, "root", -1, {0, 0, 0.5}, 0.1, 2.0));
  model::JointSpec free;
  free.name = "root";
  free.type = model::JointType::Free;
  s->joints.push_back(free);
  s->bodies[0].joints.push_back(0);
  s->bodies.push_back(sphere_body(*s, "a", 0, {0.25, 0, 0}, 0.08, 1.0));
  int ja = add_hinge(*s, 1, {0, 1, 0}, -1.5, 1.5, 0.5);
  s->bodies.push_back(sphere_body(*s, "b", 1, {0.25, 0, 0}, 0.08, 1.0));
  int jb1 = add_hinge(*s, 2, {0, 1, 0}, -1.5, 1.5, 0.5);
  int jb2 = add_hinge(*s, 2, {0, 0, 1}, -1.0, 1.0, 0.5);
  s->bodies.push_back(sphere_body(*s, "c", 0, {-0.25, 0, 0}, 0.08, 1.0));
  int jc1 = add_hinge(*s, 3, {1, 0, 0}, -1.0, 1.0, 0.5);
  int jc2 = add_hinge(*s, 3, {0, 1, 0}, -1.0, 1.0, 0.5);
  int jc3 = add_hinge(*s, 3, {0, 0, 1}, -1.0, 1.0, 0.5);
  for (int j : {ja, jb1, jb2, jc1, jc2, jc3}) add_pd(*s, j, 20, 0.5, 30);
  return s;
}

}  // namespace grove::sim::testing
