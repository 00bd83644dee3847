// Stepping, collision, raw state, snapshots and divergence handling.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/model/body_state.h"
#include "engine/sim/ode_quaternion.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/world_impl.h"

namespace grove::sim {

using detail::V3;

namespace {

constexpr int kRawPerBody = 3 + 4 + 3 + 3;  // ODE state: com pos 3, quat wxyz 4, linvel 3, angvel 3
constexpr double kSnapshotMagic = 20261212.0;

}  // namespace

void World::Impl::near_callback(void* data, dGeomID g1, dGeomID g2) {
  auto* self = static_cast<World::Impl*>(data);
  auto* i1 = static_cast<GeomInfo*>(dGeomGetData(g1));
  auto* i2 = static_cast<GeomInfo*>(dGeomGetData(g2));
  if (!i1 || !i2) return;
  if (i1->body == i2->body) return;
  if (i1->body < 0 && i2->body < 0) return;
  const auto& bodies = self->spec->bodies;
  // No contacts between a body and its parent (MuJoCo's rule).
  if (i1->body >= 0 && i2->body >= 0 &&
      (bodies[i1->body].parent == i2->body || bodies[i2->body].parent == i1->body))
    return;
  // Canonical order (by geom index) so the contact set never depends on list order.
  if (i1->index > i2->index) {
    std::swap(g1, g2);
    std::swap(i1, i2);
  }
  PendingContact pc;
  pc.ga = g1;
  pc.gb = g2;
  pc.a = i1->index;
  pc.b = i2->index;
  pc.n = dCollide(g1, g2, 4, pc.c, sizeof(dContactGeom));
  if (pc.n > 0) self->pending.push_back(pc);
}

void World::Impl::collide() {
  pending.clear();
  std::fill(contacts.begin(), contacts.end(), 0);
  if (has_trimesh) {
    std::lock_guard<std::mutex> lock(trimesh_collision_mutex());
    dSpaceCollide(space, this, &near_callback);
  } else {
    dSpaceCollide(space, this, &near_callback);
  }
  // Deterministic joint order whatever order the space reported the pairs in.
  std::sort(pending.begin(), pending.end(), [](const PendingContact& x, const PendingContact& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  // Every contact joint gets a feedback slot; the vector is sized first so the addresses
  // ODE keeps stay valid through the step.
  size_t total = 0;
  for (const PendingContact& pc : pending) total += size_t(pc.n);
  feedback.assign(total, dJointFeedback{});
  contact_points.clear();
  contact_points.reserve(total);
  for (const PendingContact& pc : pending) {
    auto* i1 = static_cast<GeomInfo*>(dGeomGetData(pc.ga));
    auto* i2 = static_cast<GeomInfo*>(dGeomGetData(pc.gb));
    // Contact softness from the geoms' solref (MuJoCo: k = 1/(tc^2 dr^2), b = 2/tc per unit
    // mass), mapped onto ODE's ERP/CFM for this timestep and the contact's effective mass.
    double tc = std::max(0.5 * (i1->timeconst + i2->timeconst), 2.0 * h);
    double dr = std::max(0.5 * (i1->dampratio + i2->dampratio), 1e-3);
    // Effective mass: the mass of the whole articulation a body belongs to (a foot carries the
    // character, not just itself).
    double m1 = i1->body >= 0 ? tree_mass[i1->body] : 0.0, m2 = i2->body >= 0 ? tree_mass[i2->body] : 0.0;
    double meff = (m1 > 0 && m2 > 0) ? m1 * m2 / (m1 + m2) : std::max(m1, m2);
    double k = meff / (tc * tc * dr * dr), c = 2.0 * meff / tc;
    double erp = h * k / (h * k + c);
    double cfm = 1.0 / (h * k + c);
    double mu = std::max(i1->mu, i2->mu);  // MuJoCo takes the max of the two geoms
    if (i1->body >= 0) contacts[i1->body] = 1;
    if (i2->body >= 0) contacts[i2->body] = 1;
    for (int k2 = 0; k2 < pc.n; ++k2) {
      dContact ct;
      std::memset(&ct, 0, sizeof ct);
      ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      ct.surface.mu = mu;
      ct.surface.soft_erp = erp;
      ct.surface.soft_cfm = cfm;
      ct.geom = pc.c[k2];
      dJointID j = dJointCreateContact(world, contact_group, &ct);
      dBodyID first = dGeomGetBody(pc.ga);
      dJointAttach(j, first, dGeomGetBody(pc.gb));
      dJointSetFeedback(j, &feedback[contact_points.size()]);
      // ODE's feedback f1 is the force on the joint's first body; attached with a null first
      // body, ODE swaps them, so f1 is then the force on the second.
      ContactPoint cp;
      for (int a = 0; a < 3; ++a) cp.pos[a] = pc.c[k2].pos[a];
      cp.body = first ? i1->body : i2->body;
      cp.other = first ? i2->body : -1;
      contact_points.push_back(cp);
    }
  }
}

void World::Impl::read_contact_forces() {
  for (size_t i = 0; i < contact_points.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double f = feedback[i].f1[a];
      contact_points[i].force[a] = std::isfinite(f) ? f : 0.0;
    }
}

void World::Impl::read_raw(std::vector<double>& out) const {
  out.resize(bodies.size() * kRawPerBody);
  double* o = out.data();
  for (dBodyID b : bodies) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int k = 0; k < 3; ++k) *o++ = p[k];
    for (int k = 0; k < 4; ++k) *o++ = q[k];
    for (int k = 0; k < 3; ++k) *o++ = v[k];
    for (int k = 0; k < 3; ++k) *o++ = w[k];
  }
}

void World::Impl::canonicalize() {
  for (dBodyID b : bodies) canonicalize_quaternion(b);
}

void World::Impl::write_raw(const double* in) {
  for (dBodyID b : bodies) {
    // The raw snapshot row (kRawPerBody, ODE's quaternion order w x y z), not a body state.
    dBodySetPosition(b, in[0], in[1], in[2]);
    set_body_quaternion_exact(b, in + 3);
    dBodySetLinearVel(b, in[7], in[8], in[9]);     // lint: not a body state
    dBodySetAngularVel(b, in[10], in[11], in[12]);  // lint: not a body state
    in += kRawPerBody;
  }
}

bool World::Impl::check_finite(std::string* why) const {
  const double bound = options.divergence_bound;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies[i]);
    const dReal* q = dBodyGetQuaternion(bodies[i]);
    const dReal* v = dBodyGetLinearVel(bodies[i]);
    const dReal* w = dBodyGetAngularVel(bodies[i]);
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k)
      ok = std::isfinite(p[k]) && std::isfinite(v[k]) && std::isfinite(w[k]) &&
           std::fabs(p[k]) < bound && std::fabs(v[k]) < bound && std::fabs(w[k]) < bound;
    for (int k = 0; k < 4 && ok; ++k) ok = std::isfinite(q[k]);
    if (!ok) {
      if (why)
        *why = "body '" + spec->bodies[i].name + "' diverged at step " + std::to_string(steps + 1) +
               " (t=" + std::to_string(time) + " s): non-finite or beyond " + std::to_string(bound);
      return false;
    }
  }
  return true;
}

double World::joint_anchor_error() const {
  double worst = 0.0;
  for (const JointGroup& g : impl_->groups) {
    if (!g.joint) continue;
    dVector3 a{0, 0, 0}, b{0, 0, 0};
    switch (dJointGetType(g.joint)) {
      case dJointTypeHinge: dJointGetHingeAnchor(g.joint, a); dJointGetHingeAnchor2(g.joint, b); break;
      case dJointTypeUniversal:
        dJointGetUniversalAnchor(g.joint, a);
        dJointGetUniversalAnchor2(g.joint, b);
        break;
      case dJointTypeBall: dJointGetBallAnchor(g.joint, a); dJointGetBallAnchor2(g.joint, b); break;
      default: continue;
    }
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                               (a[2] - b[2]) * (a[2] - b[2]));
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  return worst;
}

// ---- public API: stepping and state -------------------------------------------------

Status World::step() { return step(1); }

Status World::step(int substeps) {
  ensure_ode_thread();
  for (int s = 0; s < substeps; ++s) {
    Impl& m = *impl_;
    if (m.status == Status::Diverged || m.faulted) return Status::Diverged;
    m.read_raw(m.last_good);
    m.prev_applied = m.applied;
    m.prev_contacts = m.contacts;
    // This World's own QuickStep generator (see ode_runtime.h).
    const unsigned long rng_before = m.rng;
    unsigned long saved = dRandGetSeed();
    std::string fault;
    // Everything that calls into ODE is inside the try: a failed internal check (our handler
    // throws OdeError) is caught here, right outside ODE's frames.
    try {
      m.apply_forces();
      m.prepare_motors();
      m.collide();
      dRandSetSeed(m.rng);
      if (m.options.exact_solver)
        dWorldStep(m.world, m.h);
      else
        dWorldQuickStep(m.world, m.h);
      m.rng = dRandGetSeed();
      dRandSetSeed(saved);
      m.read_contact_forces();
      dJointGroupEmpty(m.contact_group);
    } catch (const OdeError& e) {
      dRandSetSeed(saved);
      fault = std::string("ODE failed during step ") + std::to_string(m.steps + 1) + " (t=" + std::to_string(m.time) +
              " s): " + e.what() + m.culprit();
    }
    if (!fault.empty()) {
      m.rng = rng_before;
      contain_fault(fault);
      return Status::Diverged;
    }
    std::string why;
    if (!m.check_finite(&why)) {
      // Roll back to the last good state; stay there until reset()/restore().
      m.write_raw(m.last_good.data());
      for (dBodyID b : m.bodies) {
        dBodySetForce(b, 0, 0, 0);
        dBodySetTorque(b, 0, 0, 0);
      }
      m.applied = m.prev_applied;
      m.contacts = m.prev_contacts;
      m.contact_points.clear();  // forces of a rolled-back step
      for (double& a : m.applied)
        if (!std::isfinite(a)) a = 0.0;
      m.status = Status::Diverged;
      ++m.warnings;
      m.last_warning = why;
      return m.status;
    }
    m.canonicalize();
    m.time += m.h;
    ++m.steps;
  }
  return impl_->status;
}

void World::contain_fault(const std::string& why) {
  Impl& old = *impl_;
  ++old.warnings;
  old.last_warning = why;
  old.last_fault = why;
  ++old.faults;
  old.status = Status::Diverged;
  old.faulted = true;  // its ODE objects are never stepped or destroyed again
  if (old.faults >= kMaxOdeFaults) {
    old.last_fault = why + " (" + std::to_string(old.faults) + " ODE faults: this world is not stepped again)";
    old.last_warning = old.last_fault;
    return;
  }
  // A fresh ODE world from the same ModelSpec, at the last good state.
  auto fresh = std::make_unique<Impl>();
  fresh->spec = old.spec;
  fresh->options = old.options;
  try {
    fresh->build();
  } catch (const std::exception& e) {
    // ODE objects built so far may be half made: never destroyed either.
    quarantine(std::shared_ptr<Impl>(fresh.release()));
    old.last_fault = why + "; rebuilding the world failed: " + e.what();
    old.last_warning = old.last_fault;
    return;
  }
  fresh->write_raw(old.last_good.data());
  fresh->initial = old.initial;
  fresh->last_good = old.last_good;
  fresh->rng = old.rng;
  fresh->mode = old.mode;
  fresh->ctrl = old.ctrl;
  fresh->ext_torque = old.ext_torque;
  fresh->applied = old.prev_applied;
  fresh->contacts = old.prev_contacts;
  for (double& a : fresh->applied)
    if (!std::isfinite(a)) a = 0.0;
  fresh->time = old.time;
  fresh->steps = old.steps;
  fresh->status = Status::Diverged;
  fresh->warnings = old.warnings;
  fresh->last_warning = old.last_warning;
  fresh->faults = old.faults;
  fresh->last_fault = old.last_fault;
  quarantine(std::shared_ptr<Impl>(impl_.release()));
  impl_ = std::move(fresh);
}

std::string World::Impl::culprit() const {
  int worst = -1;
  double worst_mag = -1.0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const dReal* vals[4] = {dBodyGetPosition(bodies[i]), dBodyGetQuaternion(bodies[i]), dBodyGetLinearVel(bodies[i]),
                            dBodyGetAngularVel(bodies[i])};
    double mag = 0.0;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) {
        double v = std::fabs(vals[k][c]);
        mag = std::isfinite(v) ? std::max(mag, v) : INFINITY;
      }
    if (mag > worst_mag) {
      worst_mag = mag;
      worst = (int)i;
    }
  }
  if (worst < 0) return "";
  const model::BodySpec& b = spec->bodies[worst];
  std::string out = " (body '" + b.name + "'";
  std::string joints;
  for (int j : b.joints)
    if (j >= 0 && j < (int)spec->joints.size()) joints += (joints.empty() ? "'" : ", '") + spec->joints[j].name + "'";
  if (!joints.empty()) out += ", joint" + std::string(b.joints.size() > 1 ? "s " : " ") + joints;
  return out + ")";
}

Snapshot World::snapshot() const {
  const Impl& m = *impl_;
  Snapshot s;
  s.time = m.time;
  s.steps = m.steps;
  std::vector<double> raw;
  m.read_raw(raw);
  auto& d = s.data;
  d.reserve(raw.size() + 8 + m.ctrl.size() * 2 + m.bodies.size() * 4);
  d.push_back(kSnapshotMagic);
  d.push_back((double)m.bodies.size());
  d.push_back((double)m.ctrl.size());
  d.insert(d.end(), raw.begin(), raw.end());
  d.push_back((double)m.rng);  // 32-bit generator state: exact in a double
  d.push_back(m.mode == ControlMode::Position ? 1.0 : 0.0);
  d.insert(d.end(), m.ctrl.begin(), m.ctrl.end());
  for (const V3& t : m.ext_torque) {
    d.push_back(t.x);
    d.push_back(t.y);
    d.push_back(t.z);
  }
  for (uint8_t c : m.contacts) d.push_back(c);
  d.insert(d.end(), m.applied.begin(), m.applied.end());
  return s;
}

void World::restore(const Snapshot& s) {
  Impl& m = *impl_;
  ensure_ode_thread();
  const size_t nb = m.bodies.size(), na = m.ctrl.size();
  const size_t expect = 3 + nb * kRawPerBody + 2 + na + nb * 3 + nb + na;
  if (s.data.size() != expect || s.data[0] != kSnapshotMagic || s.data[1] != (double)nb ||
      s.data[2] != (double)na)
    throw std::invalid_argument("World::restore: snapshot is from a different model");
  const double* d = s.data.data() + 3;
  m.write_raw(d);
  d += nb * kRawPerBody;
  m.rng = (unsigned long)*d++;
  m.mode = *d++ != 0.0 ? ControlMode::Position : ControlMode::Torque;
  for (size_t a = 0; a < na; ++a) m.ctrl[a] = *d++;
  for (size_t b = 0; b < nb; ++b, d += 3) m.ext_torque[b] = V3(d[0], d[1], d[2]);
  for (size_t b = 0; b < nb; ++b) m.contacts[b] = (uint8_t)*d++;
  for (size_t a = 0; a < na; ++a) m.applied[a] = *d++;
  m.contact_points.clear();  // not part of the state: inspection output of a step
  m.time = s.time;
  m.steps = s.steps;
  m.status = m.faulted ? Status::Diverged : Status::Ok;  // a World out of fault budget stays down
}

}  // namespace grove::sim
