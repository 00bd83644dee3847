// Scripted humanoid15 trajectories for the eval tests: joint angles by dof name and a
// root pose per time, turned into body states by model/kinematics.h forward kinematics,
// then set on the floor (the lowest probe of any body at z = lift). "fallen" rotates the
// root onto its back (face up) first, so the same joint angles happen lying down.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/eval/check_model.h"
#include "engine/model/kinematics.h"
#include "engine/model/model_loader.h"
#include "engine/model/spatial.h"
#include "engine/model/body_state.h"

namespace grove::evaltest {

constexpr double PI = 3.14159265358979;

struct Frame {
  std::map<std::string, double> q;  // dof name -> value (rad)
  double yaw = 0, pitch = 0, roll = 0;  // root rotation (z, then y, then x)
  double x = 0, y = 0;
  double lift = 0;       // height of the lowest point above the floor
  bool fallen = false;   // lying on the back, same joint angles
  bool face_down = false;  // with fallen: lying on the front instead
};
using Motion = std::function<Frame(double t)>;

struct Humanoid {
  model::ModelSpec spec;
  eval::SkillCheckModel m;
  Humanoid() : spec(model::load_model(std::string(GROVE_TESTDATA_DIR) + "/../../models/humanoid15.xml")) {
    m = eval::make_check_model(spec);
  }

  std::vector<float> pose(const Frame& fr) const {
    std::vector<double> dofs = model::default_dof_positions(spec);
    for (const auto& [name, v] : fr.q) {
      int i = model::dof_index(spec, name);
      EXPECT_GE(i, 0) << "no dof " << name;
      if (i >= 0) dofs[size_t(i)] = v;
    }
    model::Quat q = model::qmul(model::qaxisangle({0, 0, 1}, fr.yaw),
                                model::qmul(model::qaxisangle({0, 1, 0}, fr.pitch), model::qaxisangle({1, 0, 0}, fr.roll)));
    // Fallen: the pelvis lies face up (the motion's own pitch and roll are dropped).
    if (fr.fallen)
      q = model::qmul(model::qaxisangle({0, 0, 1}, fr.yaw), model::qaxisangle({0, 1, 0}, fr.face_down ? PI / 2 : -PI / 2));
    std::vector<float> s = model::forward_kinematics(spec, dofs, {fr.x, fr.y, 1.5}, q);
    // Put the lowest point of the body at `lift`.
    eval::TrajectoryView one{s.data(), 1, static_cast<int>(spec.bodies.size()), 1.0};
    eval::FrameReader r(m, one);
    double lo = 1e9;
    for (int b = 0; b < one.bodies; ++b) lo = std::min(lo, r.lowest(0, b));
    for (int b = 0; b < one.bodies; ++b) s[model::body_index(size_t(b), model::body_state::kPos + 2)] += static_cast<float>(fr.lift - lo);
    return s;
  }

  // Frames at dt for `seconds` (frame 0 at t = 0).
  std::vector<float> run(const Motion& mo, double seconds, double dt = 1.0 / 30.0) const {
    std::vector<float> out;
    int n = static_cast<int>(std::lround(seconds / dt)) + 1;
    for (int f = 0; f < n; ++f) {
      std::vector<float> s = pose(mo(f * dt));
      out.insert(out.end(), s.begin(), s.end());
    }
    return out;
  }

  eval::TrajectoryView view(const std::vector<float>& states, double dt = 1.0 / 30.0) const {
    int bodies = static_cast<int>(spec.bodies.size());
    return {states.data(), static_cast<int>(states.size() / (size_t(bodies) * model::kBodyStateWidth)), bodies, dt};
  }
};

// The same motion lying on the back.
inline Motion fallen(Motion m) {
  return [m](double t) {
    Frame f = m(t);
    f.fallen = true;
    f.lift = 0;
    return f;
  };
}

}  // namespace grove::evaltest
