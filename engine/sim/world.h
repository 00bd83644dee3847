// World: one ODE simulation built from one ModelSpec.
//
// Promises:
//   - Nothing non-finite ever leaves the World. NaN/Inf/huge values in controls
//     are sanitised before use; if the state blows up anyway the World stops at
//     the last good state and reports Status::Diverged until reset()/restore().
//   - restore(snapshot()) followed by the same controls continues bit-identically
//     (in deterministic mode; see sim/ode_runtime.h).
//   - Body states are [bodies x kBodyStateWidth] in ModelSpec body order:
//     pos xyz, quat xyzw, linear velocity xyz, angular velocity xyz (world frame),
//     the layout of GROVE's state_embeds.
//   - An ODE internal check that fails during a step (a fault) never ends the process and
//     never throws out of step(): the step is rolled back (the World is rebuilt from its
//     ModelSpec at the last good state, the faulted ODE objects are quarantined, never
//     destroyed), status() is Diverged, and ode_faults() / last_fault() name the check and the
//     body and joints involved. After kMaxOdeFaults faults the World stays Diverged for good.
//   - "dofs" are the 1-DoF joints (hinge, slide) in ModelSpec joint order; ball
//     joints contribute 3 dofs (their x/y/z Euler components), free joints none
//     (the root is in the body states).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"

namespace grove::sim {

inline constexpr int kBodyStateWidth = model::kBodyStateWidth;
inline constexpr int kMaxOdeFaults = 8;  // per World; then it refuses to step

enum class Status { Ok, Diverged };
enum class ControlMode {
  Torque,    // ctrl in the actuator's ctrl range, tau = gear * ctrl
  Position,  // ctrl is a joint target q*, tau = kp (q* - q) - kd qd
};

struct WorldOptions {
  // Bound beyond which a position (m), velocity (m/s, rad/s) counts as diverged.
  double divergence_bound = 1.0e3;
  // Constraint solver iterations for QuickStep.
  int solver_iterations = 20;
  // dWorldStep (ODE's direct LCP solver, exact, cost O(constraints^3)) instead of QuickStep: for
  // robots whose light links sit between heavy ones (a 0.05 kg waist link under a 9.6 kg torso),
  // where QuickStep's iterations do not converge and the joints come apart under PD torques.
  bool exact_solver = false;
};

// The owner's check of WorldOptions (every stage that takes the struct relies on it): the
// first invalid field as "solver_iterations = 0: must be in [1, 1000]", empty when valid.
// Callers prefix their section ("sim.", "preview.").
std::string check_world_options(const WorldOptions& options);

// One contact point of the last step, with the force the solver applied there (ODE contact
// joint feedback): plain values for inspection (the studio draws them), not for control.
struct ContactPoint {
  model::Vec3 pos{0, 0, 0};    // world frame (m)
  model::Vec3 force{0, 0, 0};  // N, acting on `body` (a foot on the floor: up)
  int body = -1;               // the body the force acts on (ModelSpec order)
  int other = -1;              // the other body, -1 for the world (floor, world geoms)
};

// Everything needed to continue a simulation exactly: opaque outside sim/.
struct Snapshot {
  std::vector<double> data;
  double time = 0.0;
  int64_t steps = 0;
};

class World {
 public:
  explicit World(std::shared_ptr<const model::ModelSpec> spec, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const model::ModelSpec& spec() const;
  const WorldOptions& options() const;
  std::shared_ptr<const model::ModelSpec> spec_ptr() const;

  // Back to the model's defined pose at rest; clears divergence and warnings.
  void reset();
  // Sets 1-DoF joint values (size dof_count(); radians/metres) by moving the
  // bodies kinematically from the defined pose, velocities zero. Root stays.
  void set_dof_positions(const std::vector<double>& q);
  // Places the root body (pos xyz, quat wxyz) keeping the articulation.
  void set_root_pose(const model::Vec3& pos, const model::Quat& quat);

  // Controls, one per actuator, held until changed.
  void set_controls(const std::vector<double>& ctrl, ControlMode mode);
  // An external torque on one body for the next step(s) (world frame), e.g. the upright assist.
  void set_body_torque(int body, const model::Vec3& torque);
  void clear_external();

  Status step();            // one physics step of spec().option.timestep
  Status step(int substeps);

  Snapshot snapshot() const;
  void restore(const Snapshot& s);

  int body_count() const;
  int dof_count() const;
  int actuator_count() const;
  double time() const;
  int64_t steps() const;
  Status status() const;
  // Count of detected instabilities (MuJoCo-style warning counter).
  int divergence_warnings() const;
  std::string last_warning() const;
  // ODE faults contained so far (see above) and the message of the last one ("" if none).
  int ode_faults() const;
  std::string last_fault() const;
  // Largest distance (m) between the two bodies' anchor points over the point joints (hinge,
  // universal, ball): the constraint drift the solver left this step (0 in an exact solution).
  double joint_anchor_error() const;

  std::vector<float> body_states() const;              // [bodies x kBodyStateWidth]
  void body_states(float* out) const;                   // same into a caller buffer
  std::vector<double> dof_positions() const;
  void dof_positions(std::vector<double>& out) const;   // same into a caller buffer (no allocation once sized)
  std::vector<double> dof_velocities() const;
  std::vector<uint8_t> body_contacts() const;           // per body: touched anything in the last step
  // Every contact point of the last step and its force; empty after reset() / restore().
  std::vector<ContactPoint> contact_points() const;
  std::vector<double> applied_torques() const;          // per actuator, last step
  model::Vec3 center_of_mass() const;

 private:
  struct Impl;
  // A step faulted inside ODE: quarantine the ODE objects, rebuild, roll back (world_state.cpp).
  void contain_fault(const std::string& why);
  std::unique_ptr<Impl> impl_;
};

}  // namespace grove::sim
