// World internals shared by world_build.cpp (ModelSpec -> ODE), world_control.cpp
// (PD servos, torques, assist, joint coordinates) and world_state.cpp (step, states,
// snapshots, divergence). Not a public header.
#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/sim/sim_math.h"
#include "engine/sim/world.h"

namespace grove::sim {

// How the joints of one body are realised in ODE.
enum class GroupKind {
  None,       // free root (or body with a free joint): no ODE joint
  Fixed,      // welded to the parent (no joints, or a fixed joint)
  Hinge,      // one hinge -> dHinge
  Universal,  // two perpendicular hinges with one anchor -> dUniversal
  Slider,     // one slide -> dSlider
  Euler,      // three hinges, two non-perpendicular hinges or a ball -> dBall + user-mode dAMotor
};

struct JointGroup {
  GroupKind kind = GroupKind::None;
  int body = -1;
  int parent = -1;
  dJointID joint = nullptr;
  dJointID amotor = nullptr;       // Euler: carries the limits
  dJointID damper = nullptr;       // passive damping motor (AMotor / LMotor), or null
  double sign[2] = {1.0, 1.0};     // Universal: ODE angle = sign * (q - ref)
  std::vector<int> dofs;           // World dof indices, in the body's joint order
  std::vector<detail::V3> axes;    // per dof, in the body frame (unit)
  detail::V3 anchor;               // in the body frame
  bool orthonormal = false;        // Euler: three mutually perpendicular axes (closed form)
  bool flip_last = false;          // Euler: axes form a left-handed basis (third axis negated)
};

struct Dof {
  int body = -1;
  int group = -1;
  int slot = 0;          // position within the group
  int joint = -1;        // ModelSpec joint index
  bool linear = false;   // slide
  double ref = 0.0;
  bool limited = false;
  double lo = 0.0, hi = 0.0;
  double damping = 0.0;
  double stiffness = 0.0;
};

struct GeomInfo {
  int body = -1;  // -1 = world
  int index = -1; // ModelSpec geom index
  double mu = 1.0;
  double timeconst = 0.02;
  double dampratio = 1.0;
};

struct PendingContact {
  int a = -1, b = -1;        // GeomInfo indices, a < b
  dGeomID ga = nullptr, gb = nullptr;
  int n = 0;
  dContactGeom c[4];
};

struct World::Impl {
  std::shared_ptr<const model::ModelSpec> spec;
  WorldOptions options;
  double h = 0.002;

  dWorldID world = nullptr;
  // This World's own (self-threaded) stepping implementation. ODE's default one is a single
  // process-wide object whose job list has no locks: two worlds stepped at the same time
  // on different threads through it corrupt it (crash in ObtainStepperMemArena).
  dThreadingImplementationID threading = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;

  std::vector<dBodyID> bodies;
  std::vector<detail::V3> com;             // body frame
  std::vector<double> mass;
  std::vector<double> tree_mass;            // mass of the articulation each body belongs to
  std::vector<detail::Xform> rest_rel;     // body frame relative to parent frame (defined pose)
  std::vector<detail::Xform> rest_world;   // body frames in the world at the defined pose
  std::vector<JointGroup> groups;          // one per body
  std::vector<Dof> dofs;
  std::vector<int> joint_dof;              // per ModelSpec joint: first dof or -1
  std::vector<int> actuator_dof;           // per actuator: dof or -1 (unsupported target)

  std::vector<std::unique_ptr<GeomInfo>> geom_info;
  std::vector<dGeomID> geoms;
  std::vector<dTriMeshDataID> trimesh_data;
  bool has_trimesh = false;

  // Controls and external loads, held until changed.
  std::vector<double> ctrl;
  ControlMode mode = ControlMode::Torque;
  std::vector<detail::V3> ext_torque;

  // Outputs of the last step.
  std::vector<uint8_t> contacts;
  std::vector<ContactPoint> contact_points;
  std::vector<dJointFeedback> feedback;  // one per contact joint of this step (stable during it)
  std::vector<double> applied;

  double time = 0.0;
  int64_t steps = 0;
  Status status = Status::Ok;
  int warnings = 0;
  std::string last_warning;
  unsigned long rng = 0;  // this World's QuickStep generator state (see ode_runtime.h)
  int faults = 0;          // ODE faults contained (World::contain_fault)
  bool faulted = false;    // the ODE objects here faulted: never step or destroy them
  std::string last_fault;

  Snapshot initial;                 // the defined pose at rest
  std::vector<double> last_good;    // raw body state before the current step

  // Scratch (reused every step).
  std::vector<double> q, qd;
  std::vector<PendingContact> pending;
  std::vector<double> scratch_tau;
  std::vector<double> prev_applied;
  std::vector<uint8_t> prev_contacts;

  ~Impl();

  // world_build.cpp
  void build();
  void build_bodies();
  void build_geoms();
  void build_joints();

  // world_control.cpp
  void joint_state(std::vector<double>& q, std::vector<double>& qd) const;
  void group_state(const JointGroup& g, double* q, double* qd) const;
  void prepare_motors();                  // user-mode AMotor axes and angles for this step
  void apply_forces();                    // PD / torques / passive springs / external
  void place_kinematic(const std::vector<double>& q, const detail::Xform& root);
  detail::Xform body_frame(int b) const;  // current world pose of body frame b
  detail::Xform parent_frame(int b) const;

  // world_state.cpp
  void collide();
  void read_contact_forces();  // after the solver: contact_points[i].force from feedback[i]
  static void near_callback(void* data, dGeomID g1, dGeomID g2);
  void read_raw(std::vector<double>& out) const;
  void write_raw(const double* in);
  // Moves every body quaternion to a nearby fixed point of ODE's normalisation, so that
  // writing it back (restore) stores exactly the same bits (ode_quaternion.h). Called after
  // every step and every kinematic placement; changes the state by at most an ulp per component.
  void canonicalize();
  bool check_finite(std::string* why) const;
  // " (body 'b', joints 'j1', 'j2')": the body whose state is furthest out after a fault.
  std::string culprit() const;
};

}  // namespace grove::sim
