// World: construction, controls, and the read-only views of the state.
#include "engine/sim/world.h"

#include <algorithm>
#include <cmath>

#include "engine/model/body_state.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world_impl.h"

namespace grove::sim {

using detail::Q;
using detail::V3;
using detail::Xform;

namespace {
constexpr double kMaxExternalTorque = 1.0e5;  // N m
constexpr double kMaxUnlimitedTarget = 1.0e3; // rad or m, for unlimited joints in position mode
}  // namespace

World::World(std::shared_ptr<const model::ModelSpec> spec, WorldOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!spec) throw std::invalid_argument("World: null ModelSpec");
  ensure_ode_thread();
  impl_->spec = std::move(spec);
  impl_->options = options;
  impl_->build();
  impl_->canonicalize();
  impl_->initial = snapshot();
  impl_->read_raw(impl_->last_good);
}

World::~World() {
  if (!impl_) return;
  ensure_ode_thread();
  // ODE objects that faulted are never destroyed (their teardown asserts): see ode_runtime.h.
  if (impl_->faulted) quarantine(std::shared_ptr<Impl>(impl_.release()));
}

const model::ModelSpec& World::spec() const { return *impl_->spec; }
std::shared_ptr<const model::ModelSpec> World::spec_ptr() const { return impl_->spec; }
const WorldOptions& World::options() const { return impl_->options; }

void World::reset() {
  restore(impl_->initial);
  impl_->warnings = 0;
  // A World out of its fault budget stays down and keeps saying why.
  impl_->last_warning = impl_->faulted ? impl_->last_fault : std::string();
}

void World::set_dof_positions(const std::vector<double>& q) {
  Impl& m = *impl_;
  if (q.size() != m.dofs.size())
    throw std::invalid_argument("World::set_dof_positions: expected " + std::to_string(m.dofs.size()) +
                                " values, got " + std::to_string(q.size()));
  ensure_ode_thread();
  std::vector<double> qq(q);
  for (size_t d = 0; d < qq.size(); ++d) {
    const Dof& dof = m.dofs[d];
    if (!std::isfinite(qq[d])) qq[d] = dof.ref;
    if (dof.limited) qq[d] = std::max(dof.lo, std::min(dof.hi, qq[d]));
  }
  m.place_kinematic(qq, m.body_frame(0));
}

void World::set_root_pose(const model::Vec3& pos, const model::Quat& quat) {
  Impl& m = *impl_;
  ensure_ode_thread();
  Xform root{V3(pos), detail::qnormalized(Q(quat))};
  if (!std::isfinite(root.p.x) || !std::isfinite(root.p.y) || !std::isfinite(root.p.z) ||
      !std::isfinite(root.q.w) || !std::isfinite(root.q.x) || !std::isfinite(root.q.y) ||
      !std::isfinite(root.q.z))
    return;
  std::vector<double> q, qd;
  m.joint_state(q, qd);
  m.place_kinematic(q, root);
}

void World::set_controls(const std::vector<double>& ctrl, ControlMode mode) {
  Impl& m = *impl_;
  const model::ModelSpec& s = *m.spec;
  m.mode = mode;
  const size_t n = std::min(ctrl.size(), m.ctrl.size());
  for (size_t a = 0; a < m.ctrl.size(); ++a) {
    double v = a < n ? ctrl[a] : 0.0;
    const model::ActuatorSpec& as = s.actuators[a];
    int d = m.actuator_dof[a];
    if (mode == ControlMode::Position) {
      // A joint target: non-finite -> the joint's reference, clamped to the joint range.
      double ref = d >= 0 ? m.dofs[d].ref : 0.0;
      if (!std::isfinite(v)) v = ref;
      if (d >= 0 && m.dofs[d].limited)
        v = std::max(m.dofs[d].lo, std::min(m.dofs[d].hi, v));
      else
        v = std::max(-kMaxUnlimitedTarget, std::min(kMaxUnlimitedTarget, v));
    } else {
      if (!std::isfinite(v)) v = 0.0;
      double lo = std::min(as.ctrl_lo, as.ctrl_hi), hi = std::max(as.ctrl_lo, as.ctrl_hi);
      v = std::max(lo, std::min(hi, v));
    }
    m.ctrl[a] = v;
  }
}

void World::set_body_torque(int body, const model::Vec3& torque) {
  Impl& m = *impl_;
  if (body < 0 || body >= (int)m.bodies.size()) return;
  V3 t(torque);
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) t = V3{};
  double n = detail::norm(t);
  if (n > kMaxExternalTorque) t = t * (kMaxExternalTorque / n);
  m.ext_torque[body] = t;
}

void World::clear_external() {
  for (V3& t : impl_->ext_torque) t = V3{};
}

int World::body_count() const { return (int)impl_->bodies.size(); }
int World::dof_count() const { return (int)impl_->dofs.size(); }
int World::actuator_count() const { return (int)impl_->ctrl.size(); }
double World::time() const { return impl_->time; }
int64_t World::steps() const { return impl_->steps; }
Status World::status() const { return impl_->status; }
int World::divergence_warnings() const { return impl_->warnings; }
std::string World::last_warning() const { return impl_->last_warning; }
int World::ode_faults() const { return impl_->faults; }
std::string World::last_fault() const { return impl_->last_fault; }

std::vector<float> World::body_states() const {
  std::vector<float> out(impl_->bodies.size() * kBodyStateWidth);
  body_states(out.data());
  return out;
}

void World::body_states(float* out) const {
  const Impl& m = *impl_;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    dBodyID body = m.bodies[b];
    Q q(dBodyGetQuaternion(body));
    V3 rc = detail::rotate(q, m.com[b]);
    V3 p = V3(dBodyGetPosition(body)) - rc;
    V3 w(dBodyGetAngularVel(body));
    V3 v = V3(dBodyGetLinearVel(body)) - detail::cross(w, rc);  // velocity of the frame origin
    const double vals[model::kBodyStateWidth] = {p.x, p.y, p.z, q.x, q.y, q.z, q.w, v.x, v.y, v.z, w.x, w.y, w.z};
    for (int k = 0; k < model::kBodyStateWidth; ++k) {
      double x = vals[k];
      *out++ = std::isfinite(x) ? (float)x : 0.0f;  // never leaks: the state is checked every step
    }
  }
}

std::vector<double> World::dof_positions() const {
  std::vector<double> q;
  dof_positions(q);
  return q;
}

void World::dof_positions(std::vector<double>& q) const {
  thread_local std::vector<double> qd;  // joint_state fills both; the velocities are not needed
  impl_->joint_state(q, qd);
  for (double& x : q)
    if (!std::isfinite(x)) x = 0.0;
}

std::vector<double> World::dof_velocities() const {
  std::vector<double> q, qd;
  impl_->joint_state(q, qd);
  for (double& x : qd)
    if (!std::isfinite(x)) x = 0.0;
  return qd;
}

std::vector<uint8_t> World::body_contacts() const { return impl_->contacts; }
std::vector<ContactPoint> World::contact_points() const { return impl_->contact_points; }
std::vector<double> World::applied_torques() const { return impl_->applied; }

model::Vec3 World::center_of_mass() const {
  const Impl& m = *impl_;
  double total = 0;
  V3 c;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    c = c + V3(dBodyGetPosition(m.bodies[b])) * m.mass[b];
    total += m.mass[b];
  }
  if (total > 0) c = c * (1.0 / total);
  return {c.x, c.y, c.z};
}

}  // namespace grove::sim
