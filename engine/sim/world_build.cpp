// ModelSpec -> ODE: bodies (at their centre of mass), geoms (with offsets, contact
// filtering bits and per-geom contact parameters), joints (hinge / universal / slider /
// fixed / ball + angular motor), limits and passive damping.
#include <cmath>
#include <stdexcept>

#include "engine/sim/ode_runtime.h"
#include "engine/sim/world_impl.h"

namespace grove::sim {

using detail::Q;
using detail::V3;
using detail::Xform;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Passive damping is an implicit velocity motor: force <= this bound.
constexpr double kDampingFmax = 1.0e5;

std::string body_label(const model::ModelSpec& s, int b) {
  return "body '" + s.bodies[b].name + "' (#" + std::to_string(b) + ")";
}

double clamp_angle(double a) { return std::max(-kPi, std::min(kPi, a)); }

// Joint limits of one axis (sign: ODE's angle = sign * (q - ref)).
void set_limits(dJointID j, int axis, const Dof& d, double sign, int type) {
  // axis 0/1/2 -> dParam* offsets for the 1st/2nd/3rd axis.
  const int base = axis * dParamGroup;
  auto set = [&](int p, double v) {
    switch (type) {
      case dJointTypeHinge: dJointSetHingeParam(j, p + base, v); break;
      case dJointTypeUniversal: dJointSetUniversalParam(j, p + base, v); break;
      case dJointTypeSlider: dJointSetSliderParam(j, p + base, v); break;
      case dJointTypeAMotor: dJointSetAMotorParam(j, p + base, v); break;
      default: break;
    }
  };
  if (d.limited) {
    double lo = (d.lo - d.ref) * sign, hi = (d.hi - d.ref) * sign;
    if (lo > hi) std::swap(lo, hi);
    if (!d.linear) {
      lo = clamp_angle(lo);
      hi = clamp_angle(hi);
    }
    // Order matters for ODE (hi must never be set below lo).
    set(dParamHiStop, dInfinity);
    set(dParamLoStop, lo);
    set(dParamHiStop, hi);
  }
}

// Passive joint damping as a separate velocity motor (AMotor / LMotor without stops):
// J v+ = -CFM f  ->  f = -damping * v+, i.e. implicit viscous damping. It must not share a
// joint with the stops: ODE pushes a powered joint that sits at a stop with its full FMax.
dJointID make_damper(dWorldID world, dBodyID child, dBodyID parent, const JointGroup& g,
                     const std::vector<Dof>& dofs, const Xform& X, bool linear) {
  bool any = false;
  for (int d : g.dofs) any = any || dofs[d].damping > 0;
  if (!any) return nullptr;
  const int n = (int)g.dofs.size();
  dJointID m = linear ? dJointCreateLMotor(world, nullptr) : dJointCreateAMotor(world, nullptr);
  dJointAttach(m, child, parent);
  if (linear) {
    dJointSetLMotorNumAxes(m, 1);
    V3 a = detail::rotate(X.q, g.axes[0]);
    dJointSetLMotorAxis(m, 0, 1, a.x, a.y, a.z);
  } else {
    dJointSetAMotorMode(m, dAMotorUser);
    dJointSetAMotorNumAxes(m, n);
    for (int k = 0; k < n; ++k) {
      V3 a = detail::rotate(X.q, g.axes[k]);
      // Hinge: fixed in the child (rel 1). Universal: axis 1 in the parent (rel 2), axis 2 in
      // the child. Euler: global, refreshed every step (rel 0).
      int rel = g.kind == GroupKind::Euler ? 0 : (g.kind == GroupKind::Universal && k == 0 ? 2 : 1);
      if (rel == 2 && !parent) rel = 0;  // parent is the world: a global axis stays put
      dJointSetAMotorAxis(m, k, rel, a.x, a.y, a.z);
    }
  }
  for (int k = 0; k < n; ++k) {
    const Dof& d = dofs[g.dofs[k]];
    const int base = k * dParamGroup;
    auto set = [&](int p, double v) {
      if (linear) dJointSetLMotorParam(m, p + base, v);
      else dJointSetAMotorParam(m, p + base, v);
    };
    set(dParamVel, 0.0);
    if (d.damping > 0) {
      set(dParamFMax, kDampingFmax);
      set(dParamCFM, 1.0 / d.damping);
    } else {
      set(dParamFMax, 0.0);
    }
  }
  return m;
}

// Measures the sign of ODE's two universal angles against q by turning the child slightly.
void calibrate_universal(JointGroup& g, dBodyID child, dBodyID parent, const Xform& X) {
  (void)parent;
  const dReal* q0 = dBodyGetQuaternion(child);
  const dReal saved[4] = {q0[0], q0[1], q0[2], q0[3]};
  const double e1 = 0.1, e2 = 0.05;
  Q r = X.q * detail::axis_angle(g.axes[0], e1) * detail::axis_angle(g.axes[1], e2);
  dQuaternion qq{r.w, r.x, r.y, r.z};
  dBodySetQuaternion(child, qq);
  double a1 = dJointGetUniversalAngle1(g.joint), a2 = dJointGetUniversalAngle2(g.joint);
  g.sign[0] = a1 * e1 >= 0 ? 1.0 : -1.0;
  g.sign[1] = a2 * e2 >= 0 ? 1.0 : -1.0;
  dQuaternion back{saved[0], saved[1], saved[2], saved[3]};
  dBodySetQuaternion(child, back);
}

}  // namespace

World::Impl::~Impl() {
  if (contact_group) dJointGroupDestroy(contact_group);
  for (dGeomID g : geoms) dGeomDestroy(g);
  if (space) dSpaceDestroy(space);
  for (dTriMeshDataID d : trimesh_data) dGeomTriMeshDataDestroy(d);
  if (world) {
    // Detach the world's own threading implementation before freeing it (ODE's demos do
    // the same): the world drops its references to it, then it is released.
    if (threading) dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
    dWorldDestroy(world);  // destroys bodies and joints
  }
  if (threading) dThreadingFreeImplementation(threading);
}

void World::Impl::build() {
  const model::ModelSpec& s = *spec;
  if (s.bodies.empty()) throw std::invalid_argument("World: model '" + s.name + "' has no bodies");
  h = s.option.timestep;
  if (!(h > 0) || !std::isfinite(h) || h > 1.0)
    throw std::invalid_argument("World: invalid timestep " + std::to_string(h));
  for (const auto& g : s.option.gravity)
    if (!std::isfinite(g)) throw std::invalid_argument("World: gravity is not finite");

  world = dWorldCreate();
  // Own threading implementation per World (see world_impl.h): concurrent steps of different
  // Worlds then share nothing inside ODE's stepper. Memory: every world already has its own
  // stepper arena context (allocated lazily on the first step from the default malloc-based
  // manager, which is stateless), so no per-world memory manager is needed.
  threading = dThreadingAllocateSelfThreadedImplementation();
  if (!threading) throw std::runtime_error("World: ODE could not allocate a threading implementation");
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
  // Islands are stepped one after another on the calling thread (no pool is attached anyway).
  dWorldSetStepIslandsProcessingMaxThreadCount(world, 1);
  dWorldSetGravity(world, s.option.gravity[0], s.option.gravity[1], s.option.gravity[2]);
  dWorldSetQuickStepNumIterations(world, std::max(1, options.solver_iterations));
  dWorldSetERP(world, 0.2);
  dWorldSetCFM(world, 1e-7);
  dWorldSetContactSurfaceLayer(world, 0.0005);
  dWorldSetContactMaxCorrectingVel(world, 2.0);
  dWorldSetAutoDisableFlag(world, 0);
  space = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(space, 0);
  contact_group = dJointGroupCreate(0);

  build_bodies();
  build_geoms();
  build_joints();

  ctrl.assign(s.actuators.size(), 0.0);
  applied.assign(s.actuators.size(), 0.0);
  contacts.assign(s.bodies.size(), 0);
  ext_torque.assign(s.bodies.size(), V3{});
  q.assign(dofs.size(), 0.0);
  qd.assign(dofs.size(), 0.0);
  actuator_dof.assign(s.actuators.size(), -1);
  for (size_t a = 0; a < s.actuators.size(); ++a) {
    int j = s.actuators[a].joint;
    if (j >= 0 && j < (int)s.joints.size() &&
        (s.joints[j].type == model::JointType::Hinge || s.joints[j].type == model::JointType::Slide))
      actuator_dof[a] = joint_dof[j];
  }
}

void World::Impl::build_bodies() {
  const model::ModelSpec& s = *spec;
  const int nb = (int)s.bodies.size();
  bodies.resize(nb);
  com.resize(nb);
  mass.resize(nb);
  rest_rel.resize(nb);
  rest_world.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const model::BodySpec& bs = s.bodies[b];
    if (bs.parent >= b) throw std::invalid_argument("World: " + body_label(s, b) + " is listed before its parent");
    rest_rel[b] = Xform{V3(bs.pos), detail::qnormalized(Q(bs.quat))};
    rest_world[b] = bs.parent < 0 ? rest_rel[b] : rest_world[bs.parent] * rest_rel[b];
    com[b] = V3(bs.com);
    mass[b] = bs.mass;
    if (!(bs.mass > 0) || !std::isfinite(bs.mass))
      throw std::invalid_argument("World: " + body_label(s, b) + " has no positive mass");

    // Inertia about the com in body axes, plus armature of the body's hinges
    // (armature a about unit axis u adds a u u^T: the rotor inertia of MuJoCo's armature).
    double I[6];
    for (int k = 0; k < 6; ++k) I[k] = bs.inertia[k];
    for (int ji : bs.joints) {
      const model::JointSpec& js = s.joints[ji];
      if (js.type != model::JointType::Hinge || !(js.armature > 0)) continue;
      V3 u = detail::normalized(V3(js.axis));
      I[0] += js.armature * u.x * u.x;
      I[1] += js.armature * u.y * u.y;
      I[2] += js.armature * u.z * u.z;
      I[3] += js.armature * u.x * u.y;
      I[4] += js.armature * u.x * u.z;
      I[5] += js.armature * u.y * u.z;
    }
    dMass m;
    dMassSetZero(&m);
    dMassSetParameters(&m, bs.mass, 0, 0, 0, I[0], I[1], I[2], I[3], I[4], I[5]);
    if (!dMassCheck(&m))
      throw std::invalid_argument("World: " + body_label(s, b) + " has an invalid inertia tensor");
    dBodyID body = dBodyCreate(world);
    dBodySetMass(body, &m);
    const Xform& X = rest_world[b];
    V3 p = X.apply(com[b]);
    dBodySetPosition(body, p.x, p.y, p.z);
    dQuaternion qq{X.q.w, X.q.x, X.q.y, X.q.z};
    dBodySetQuaternion(body, qq);
    dBodySetData(body, reinterpret_cast<void*>(static_cast<intptr_t>(b)));
    bodies[b] = body;
  }
  // Articulation (tree) masses, for the contact softness.
  std::vector<int> root(nb);
  std::vector<double> sum(nb, 0.0);
  for (int b = 0; b < nb; ++b) {
    root[b] = s.bodies[b].parent < 0 ? b : root[s.bodies[b].parent];
    sum[root[b]] += mass[b];
  }
  tree_mass.resize(nb);
  for (int b = 0; b < nb; ++b) tree_mass[b] = sum[root[b]];
}

void World::Impl::build_geoms() {
  const model::ModelSpec& s = *spec;
  auto make = [&](int gi, int b) {
    const model::GeomSpec& g = s.geoms[gi];
    if (g.visual_only || (g.contype == 0 && g.conaffinity == 0)) return;  // never collides
    dGeomID geom = nullptr;
    switch (g.type) {
      case model::GeomType::Sphere: geom = dCreateSphere(nullptr, g.size[0]); break;
      case model::GeomType::Capsule: geom = dCreateCapsule(nullptr, g.size[0], 2 * g.size[1]); break;
      case model::GeomType::Cylinder: geom = dCreateCylinder(nullptr, g.size[0], 2 * g.size[1]); break;
      case model::GeomType::Box:
        geom = dCreateBox(nullptr, 2 * g.size[0], 2 * g.size[1], 2 * g.size[2]);
        break;
      case model::GeomType::Plane: {
        if (b >= 0) return;  // ODE planes are static; a plane on a moving body does not collide
        V3 n = detail::rotate(Q(g.quat), V3{0, 0, 1});
        V3 p(g.pos);
        geom = dCreatePlane(nullptr, n.x, n.y, n.z, detail::dot(n, p));
        break;
      }
      case model::GeomType::Mesh: {
        if (g.mesh < 0 || g.mesh >= (int)s.meshes.size()) return;
        const model::MeshData& md = s.meshes[g.mesh];
        if (md.indices.size() < 3 || md.vertices.size() < 9) return;
        dTriMeshDataID data = dGeomTriMeshDataCreate();
        dGeomTriMeshDataBuildSingle(data, md.vertices.data(), 3 * sizeof(float),
                                    (int)(md.vertices.size() / 3), md.indices.data(),
                                    (int)md.indices.size(), 3 * sizeof(unsigned));
        trimesh_data.push_back(data);
        geom = dCreateTriMesh(nullptr, data, nullptr, nullptr, nullptr);
        has_trimesh = true;
        break;
      }
    }
    if (!geom) return;
    auto info = std::make_unique<GeomInfo>();
    info->body = b;
    info->index = gi;
    info->mu = g.friction[0];
    info->timeconst = g.solref_timeconst;
    info->dampratio = g.solref_dampratio;
    // ODE's filter is MuJoCo's: collide if (cat1 & col2) || (cat2 & col1).
    dGeomSetCategoryBits(geom, (unsigned long)(unsigned)g.contype);
    dGeomSetCollideBits(geom, (unsigned long)(unsigned)g.conaffinity);
    dGeomSetData(geom, info.get());
    if (b >= 0) {
      dGeomSetBody(geom, bodies[b]);
      V3 off = V3(g.pos) - com[b];
      dGeomSetOffsetPosition(geom, off.x, off.y, off.z);
      dQuaternion qq{g.quat[0], g.quat[1], g.quat[2], g.quat[3]};
      dGeomSetOffsetQuaternion(geom, qq);
    } else if (g.type != model::GeomType::Plane) {
      dGeomSetPosition(geom, g.pos[0], g.pos[1], g.pos[2]);
      dQuaternion qq{g.quat[0], g.quat[1], g.quat[2], g.quat[3]};
      dGeomSetQuaternion(geom, qq);
    }
    dSpaceAdd(space, geom);
    geoms.push_back(geom);
    geom_info.push_back(std::move(info));
  };
  for (int gi : s.world_geoms) make(gi, -1);
  for (int b = 0; b < (int)s.bodies.size(); ++b)
    for (int gi : s.bodies[b].geoms) make(gi, b);
}

void World::Impl::build_joints() {
  const model::ModelSpec& s = *spec;
  const int nb = (int)s.bodies.size();

  // Dof numbering: ModelSpec joint order; hinge/slide 1, ball 3, free/fixed 0.
  joint_dof.assign(s.joints.size(), -1);
  dofs.clear();
  std::vector<int> dof_joint;
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const model::JointSpec& js = s.joints[j];
    int n = (js.type == model::JointType::Hinge || js.type == model::JointType::Slide) ? 1
            : js.type == model::JointType::Ball ? 3 : 0;
    if (n == 0) continue;
    joint_dof[j] = (int)dofs.size();
    for (int k = 0; k < n; ++k) {
      Dof d;
      d.joint = (int)j;
      d.linear = js.type == model::JointType::Slide;
      d.ref = js.type == model::JointType::Ball ? 0.0 : js.ref;
      d.limited = js.limited && js.type != model::JointType::Ball;
      d.lo = js.range_lo;
      d.hi = js.range_hi;
      d.damping = js.damping;
      d.stiffness = js.stiffness;
      dofs.push_back(d);
    }
  }

  groups.assign(nb, JointGroup{});
  for (int b = 0; b < nb; ++b) {
    const model::BodySpec& bs = s.bodies[b];
    JointGroup& g = groups[b];
    g.body = b;
    g.parent = bs.parent;
    dBodyID child = bodies[b];
    dBodyID parent = bs.parent >= 0 ? bodies[bs.parent] : nullptr;
    const Xform& X = rest_world[b];

    int hinges = 0, slides = 0, balls = 0, frees = 0, fixeds = 0;
    for (int ji : bs.joints) {
      switch (s.joints[ji].type) {
        case model::JointType::Hinge: ++hinges; break;
        case model::JointType::Slide: ++slides; break;
        case model::JointType::Ball: ++balls; break;
        case model::JointType::Free: ++frees; break;
        case model::JointType::Fixed: ++fixeds; break;
      }
    }
    for (int ji : bs.joints) {
      const model::JointSpec& js = s.joints[ji];
      int d0 = joint_dof[ji];
      if (d0 < 0) continue;
      int n = js.type == model::JointType::Ball ? 3 : 1;
      for (int k = 0; k < n; ++k) {
        g.dofs.push_back(d0 + k);
        if (js.type == model::JointType::Ball)
          g.axes.push_back(k == 0 ? V3{1, 0, 0} : (k == 1 ? V3{0, 1, 0} : V3{0, 0, 1}));
        else
          g.axes.push_back(detail::normalized(V3(js.axis)));
      }
      if (g.dofs.size() == (size_t)n) g.anchor = V3(js.pos);
    }
    for (size_t k = 0; k < g.dofs.size(); ++k) {
      dofs[g.dofs[k]].body = b;
      dofs[g.dofs[k]].group = b;
      dofs[g.dofs[k]].slot = (int)k;
    }

    if (frees > 0) {
      if (bs.joints.size() != 1)
        throw std::invalid_argument("World: " + body_label(s, b) + " combines a free joint with other joints");
      g.kind = GroupKind::None;
      continue;
    }
    if (bs.joints.empty() || (fixeds > 0 && g.dofs.empty())) {
      g.kind = GroupKind::Fixed;
      g.joint = dJointCreateFixed(world, nullptr);
      dJointAttach(g.joint, child, parent);
      dJointSetFixed(g.joint);
      continue;
    }
    if (slides > 0) {
      if (slides != 1 || hinges != 0 || balls != 0)
        throw std::invalid_argument("World: " + body_label(s, b) +
                                    ": only a single slide joint per body is supported");
      g.kind = GroupKind::Slider;
      g.joint = dJointCreateSlider(world, nullptr);
      dJointAttach(g.joint, child, parent);
      V3 a = detail::rotate(X.q, g.axes[0]);
      dJointSetSliderAxis(g.joint, a.x, a.y, a.z);
      set_limits(g.joint, 0, dofs[g.dofs[0]], 1.0, dJointTypeSlider);
      g.damper = make_damper(world, child, parent, g, dofs, X, true);
      continue;
    }
    const int n = (int)g.dofs.size();
    if (n > 3)
      throw std::invalid_argument("World: " + body_label(s, b) + " has " + std::to_string(n) +
                                  " rotational dofs; at most 3 per body are supported");
    V3 anchor_w = X.apply(g.anchor);
    // (A universal joint to the world is avoided: ODE flips it internally; the Euler path is exact.)
    bool perpendicular = n == 2 && parent && std::fabs(detail::dot(g.axes[0], g.axes[1])) < 1e-6;
    if (n == 1) {
      g.kind = GroupKind::Hinge;
      g.joint = dJointCreateHinge(world, nullptr);
      dJointAttach(g.joint, child, parent);  // angle = rotation of child about the axis
      dJointSetHingeAnchor(g.joint, anchor_w.x, anchor_w.y, anchor_w.z);
      V3 a = detail::rotate(X.q, g.axes[0]);
      dJointSetHingeAxis(g.joint, a.x, a.y, a.z);
      set_limits(g.joint, 0, dofs[g.dofs[0]], 1.0, dJointTypeHinge);
    } else if (perpendicular) {
      // Axis 1 is fixed in the parent (body1), axis 2 in the child: R = R(a1, q1) R(a2, q2).
      // ODE's angle signs depend on the attachment (and on a world parent): calibrated.
      g.kind = GroupKind::Universal;
      g.joint = dJointCreateUniversal(world, nullptr);
      dJointAttach(g.joint, parent, child);
      dJointSetUniversalAnchor(g.joint, anchor_w.x, anchor_w.y, anchor_w.z);
      V3 a1 = detail::rotate(X.q, g.axes[0]);
      V3 a2 = detail::rotate(X.q, g.axes[1]);
      // ODE complains (dRFrom2Axes) when a new axis is parallel to the other current one
      // (defaults x and y): order the calls so that never happens.
      auto set1 = [&](const V3& a) { dJointSetUniversalAxis1(g.joint, a.x, a.y, a.z); };
      auto set2 = [&](const V3& a) { dJointSetUniversalAxis2(g.joint, a.x, a.y, a.z); };
      auto parallel = [](const V3& a, const V3& b) { return std::fabs(detail::dot(a, b)) > 0.99; };
      if (!parallel(a1, V3{0, 1, 0})) {
        set1(a1);
        set2(a2);
      } else if (!parallel(a2, V3{1, 0, 0})) {
        set2(a2);
        set1(a1);
      } else {
        set2(V3{0, 0, 1});
        set1(a1);
        set2(a2);
      }
      calibrate_universal(g, child, parent, X);
      set_limits(g.joint, 0, dofs[g.dofs[0]], g.sign[0], dJointTypeUniversal);
      set_limits(g.joint, 1, dofs[g.dofs[1]], g.sign[1], dJointTypeUniversal);
    } else {
      // Ball + user-mode angular motor: the World computes the joint coordinates itself
      // and refreshes the motor axes and angles before every step (prepare_motors);
      // the motor carries the limits and the implicit damping.
      g.kind = GroupKind::Euler;
      if (n == 3) {
        const V3 &a = g.axes[0], &b2 = g.axes[1], &c = g.axes[2];
        g.orthonormal = std::fabs(detail::dot(a, b2)) < 1e-6 && std::fabs(detail::dot(b2, c)) < 1e-6 &&
                        std::fabs(detail::dot(a, c)) < 1e-6;
        g.flip_last = detail::dot(detail::cross(a, b2), c) < 0;
      }
      g.joint = dJointCreateBall(world, nullptr);
      dJointAttach(g.joint, child, parent);
      dJointSetBallAnchor(g.joint, anchor_w.x, anchor_w.y, anchor_w.z);
      g.amotor = dJointCreateAMotor(world, nullptr);
      dJointAttach(g.amotor, child, parent);
      dJointSetAMotorMode(g.amotor, dAMotorUser);
      dJointSetAMotorNumAxes(g.amotor, n);
      for (int k = 0; k < n; ++k) {
        V3 a = detail::rotate(X.q, g.axes[k]);
        dJointSetAMotorAxis(g.amotor, k, 0, a.x, a.y, a.z);
        dJointSetAMotorAngle(g.amotor, k, 0.0);
        set_limits(g.amotor, k, dofs[g.dofs[k]], 1.0, dJointTypeAMotor);
      }
    }
    if (g.kind != GroupKind::Slider) g.damper = make_damper(world, child, parent, g, dofs, X, false);
  }
}

}  // namespace grove::sim
