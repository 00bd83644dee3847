// Scripted humanoid15 motions for the skill-check tests (see kinematic_trajectories.h for
// the sign conventions: shoulder_y < 0 swings an arm forward/up, shoulder_x < 0 takes the
// right arm out to its side, hip_y < 0 swings a leg forward, knee > 0 bends it).
#pragma once

#include <cmath>
#include <map>
#include <string>

#include "tests/engine/eval/kinematic_trajectories.h"

namespace grove::evaltest {

inline Frame stand() { return Frame{}; }

inline std::map<std::string, Motion> motions() {
  std::map<std::string, Motion> m;
  auto still = [](std::map<std::string, double> q, double pitch = 0) {
    return Motion([q, pitch](double) {
      Frame f;
      f.q = q;
      f.pitch = pitch;
      return f;
    });
  };
  m["stand"] = still({});
  m["arms_up"] = still({{"right_shoulder_y", -2.95}, {"left_shoulder_y", -2.95}});
  m["right_hand_up"] = still({{"right_shoulder_y", -2.5}});
  m["arms_forward"] = still({{"right_shoulder_y", -PI / 2}, {"left_shoulder_y", -PI / 2}});
  m["t_pose"] = still({{"right_shoulder_x", -PI / 2}, {"left_shoulder_x", PI / 2}});
  m["bow90"] = still({{"abdomen_y", PI / 4}, {"right_hip_y", -PI / 4}, {"left_hip_y", -PI / 4}}, PI / 4);
  m["bow45"] = still({{"abdomen_y", PI / 8}, {"right_hip_y", -PI / 8}, {"left_hip_y", -PI / 8}}, PI / 8);
  m["lean_left20"] = still({{"abdomen_x", -20 * PI / 180}});
  m["squat"] = still({{"right_hip_y", -1.2}, {"left_hip_y", -1.2}, {"right_knee", 2.4}, {"left_knee", 2.4},
                      {"right_ankle_y", -1.2}, {"left_ankle_y", -1.2}});
  m["kneel"] = still({{"right_knee", PI / 2}, {"left_knee", PI / 2}, {"right_ankle_y", PI / 2}, {"left_ankle_y", PI / 2}});
  m["sit"] = still({{"right_hip_y", -PI / 2}, {"left_hip_y", -PI / 2}});
  m["lie"] = [](double) {
    Frame f;
    f.fallen = true;
    return f;
  };
  auto bounce = [](double height, double hz, double vx) {
    return Motion([=](double t) {
      Frame f;
      f.lift = height * std::max(0.0, std::sin(2 * PI * hz * t));
      f.x = vx * t;
      return f;
    });
  };
  m["jump"] = bounce(0.2, 1.25, 0.0);
  m["jump_forward"] = bounce(0.2, 1.25, 0.8);
  m["small_jumps"] = [](double t) {
    Frame f;
    f.lift = 0.12 * std::max(0.0, std::sin(2 * PI * 2 * t));
    f.q = {{"right_shoulder_x", -0.5}, {"left_shoulder_x", 0.5}};
    return f;
  };
  m["hop_left"] = [](double t) {
    Frame f;
    f.q = {{"right_knee", PI / 2}};
    f.lift = 0.1 * std::max(0.0, std::sin(2 * PI * 1.5 * t));
    return f;
  };
  auto walk = [](double vx, double vy, double cross) {
    return Motion([=](double t) {
      Frame f;
      double s = std::sin(2 * PI * 1.5 * t);
      f.x = vx * t, f.y = vy * t;
      f.q = {{"right_hip_y", -0.4 * s}, {"left_hip_y", 0.4 * s}, {"right_hip_x", cross}, {"left_hip_x", -cross},
             {"right_shoulder_y", 0.3 * s}, {"left_shoulder_y", -0.3 * s}};
      return f;
    });
  };
  m["walk"] = walk(1.0, 0, 0);
  m["run3"] = walk(3.0, 0, 0);
  m["walk_back_slow"] = walk(-0.5, 0, 0);
  m["walk_left"] = walk(0, 1.0, 0);
  m["model_walk"] = walk(1.0, 0, 0.22);
  m["turn_left"] = [](double t) { Frame f; f.yaw = 1.0 * t; return f; };
  m["turn_right"] = [](double t) { Frame f; f.yaw = -1.0 * t; return f; };
  m["wave_right"] = [](double t) {
    Frame f;
    f.q = {{"right_shoulder_x", -2.4 + 0.3 * std::sin(2 * PI * 1.5 * t)}};
    return f;
  };
  m["clap"] = [](double t) {
    Frame f;
    double a = 0.68 + 0.48 * std::cos(2 * PI * 1.0 * t);
    f.q = {{"right_shoulder_x", a}, {"left_shoulder_x", -a}, {"right_shoulder_y", -1.12}, {"left_shoulder_y", -1.12}};
    return f;
  };
  m["hands_together"] = still({{"right_shoulder_x", 1.16}, {"left_shoulder_x", -1.16}, {"right_shoulder_y", -1.12},
                               {"left_shoulder_y", -1.12}});
  m["kick_left"] = [](double t) {
    Frame f;
    double p = std::fmod(t, 1.5);
    double k = p < 0.5 ? std::sin(PI * p / 0.5) : 0.0;
    f.q = {{"left_hip_y", -1.4 * k}};
    return f;
  };
  m["box"] = [](double t) {
    Frame f;
    double p = std::fmod(t, 1.0);
    double e = p < 0.1 ? p / 0.1 : p < 0.2 ? (0.2 - p) / 0.1 : 0.0;  // right punch extension
    f.q = {{"right_shoulder_y", -1.2 - 0.37 * e}, {"right_elbow", 2.0 * (1 - e)},
           {"left_shoulder_y", -1.2}, {"left_elbow", 2.0}};
    return f;
  };
  m["one_leg_left"] = still({{"right_hip_y", -0.5}, {"right_knee", 1.5}});
  m["lift_left_knee"] = still({{"left_hip_y", -1.5}, {"left_knee", 1.5}});
  m["letter_c"] = still({{"abdomen_y", 0.5}, {"right_hip_y", -0.3}, {"left_hip_y", -0.3},
                         {"right_shoulder_y", -PI / 2}, {"left_shoulder_y", -PI / 2}}, 0.3);
  m["letter_i"] = still({{"right_shoulder_y", -2.95}, {"left_shoulder_y", -2.95}, {"right_shoulder_x", -0.2},
                         {"left_shoulder_x", 0.2}});
  m["letter_y"] = still({{"right_shoulder_x", -2.4}, {"left_shoulder_x", 2.4}});
  m["letter_x"] = still({{"right_shoulder_x", -2.4}, {"left_shoulder_x", 2.4}, {"right_hip_x", -0.3}, {"left_hip_x", 0.3}});
  m["conduct"] = [](double t) {
    Frame f;
    f.q = {{"right_shoulder_y", -1.2 + 0.4 * std::sin(2 * PI * 1.5 * t)}, {"left_shoulder_y", -1.2},
           {"right_elbow", 0.5}, {"left_elbow", 0.5}};
    return f;
  };
  m["hurdle"] = [](double t) {
    Frame f;
    f.x = 3.0 * t;
    bool up = std::fmod(t, 1.0) < 0.5;
    f.q = {{"right_hip_y", up ? -1.4 : 0.0}, {"right_knee", up ? 1.2 : 0.0}};
    return f;
  };
  m["swim"] = [](double t) {
    Frame f;
    double w = 2 * PI * 0.7 * t;
    f.q = {{"right_shoulder_y", -1.5 - 1.4 * std::sin(w)}, {"left_shoulder_y", -1.5 + 1.4 * std::sin(w)}};
    return f;
  };
  m["throw"] = [](double t) {
    Frame f;
    double p = std::fmod(t, 1.5);
    double b = p < 0.5 ? -2.8 : p < 0.7 ? -2.8 + 1.6 * (p - 0.5) / 0.2 : -1.2;
    f.q = {{"right_shoulder_y", b}};
    return f;
  };
  return m;
}

}  // namespace grove::evaltest
