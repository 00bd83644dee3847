#include "engine/model/validate.h"

#include <cmath>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "engine/model/mass_properties.h"
#include "engine/model/spatial.h"

namespace grove::model {

namespace {

// Plausibility bounds (MuJoCo bounds its numbers the same way at compile time): values outside
// them are typos or hostile input, and some of them (subnormal damping, positions near 1e308)
// make ODE fail an internal check or abort. Every bound is named in the message that cites it.
constexpr double kMaxLength = 1.0e4;        // |position|, size, com, vertex coordinate (m)
constexpr double kMinMass = 1.0e-6, kMaxMass = 1.0e6;  // kg, a moving body
constexpr double kMaxMassRatio = 1.0e7;     // heaviest / lightest moving body
constexpr double kMaxInertia = 1.0e6;       // kg m^2, a principal moment
constexpr double kMinTimestep = 1.0e-5, kMaxTimestep = 0.1;  // s
constexpr double kMaxGravity = 1.0e3;       // m/s^2
constexpr double kMaxAngle = 1.0e4;         // |range|, |ref| (rad, or m for slides)
constexpr double kMaxFriction = 1.0e3;
constexpr double kMaxDensity = 1.0e6;       // kg/m^3
constexpr double kMaxSolref = 1.0e3;        // s (time constant) or ratio
constexpr double kMaxGear = 1.0e5, kMaxCtrl = 1.0e6, kMaxForce = 1.0e7;  // unlimited ctrlrange is +-1e6
constexpr double kMaxKp = 1.0e7, kMaxKd = 1.0e6;
// Passive joint terms: 0 (off) or within [lo, hi]. A subnormal damping becomes an infinite
// constraint force mixing in ODE's damping motor.
struct Range {
  double lo, hi;
};
constexpr Range kDamping{1.0e-9, 1.0e6};    // N m s/rad
constexpr Range kStiffness{1.0e-9, 1.0e7};  // N m/rad
constexpr Range kArmature{1.0e-9, 1.0e4};   // kg m^2

std::string range_text(const Range& r) { return "0 or [" + format_number(r.lo) + ", " + format_number(r.hi) + "]"; }

struct Checker {
  ModelSpec* s;
  const LoadOptions& opt;

  SourceLocation at(const SourceLocation& w, const std::string& fallback) const {
    SourceLocation r = w;
    if (r.file.empty()) r.file = s->source_file;
    if (r.element.empty()) r.element = fallback;
    return r;
  }
  [[noreturn]] void fail(const SourceLocation& w, const std::string& msg) const { throw ModelError(w, msg); }

  // Finite and not subnormal (a subnormal is either a typo or an attack on the solver).
  void finite(const SourceLocation& w, const std::string& what, double v) const {
    if (!std::isfinite(v)) fail(w, what + " is not finite");
    if (std::fpclassify(v) == FP_SUBNORMAL)
      fail(w, what + " " + format_number(v) + " is a subnormal number: use 0 or a value of normal size");
  }
  template <size_t N>
  void finite(const SourceLocation& w, const std::string& what, const std::array<double, N>& v) const {
    for (double x : v) finite(w, what, x);
  }
  void at_most(const SourceLocation& w, const std::string& what, double v, double limit,
               const char* unit) const {
    finite(w, what, v);
    if (std::fabs(v) > limit)
      fail(w, what + " " + format_number(v) + " is outside the allowed range [-" + format_number(limit) + ", " +
                  format_number(limit) + "]" + unit);
  }
  template <size_t N>
  void at_most(const SourceLocation& w, const std::string& what, const std::array<double, N>& v, double limit,
               const char* unit) const {
    for (double x : v) at_most(w, what, x, limit, unit);
  }
  void zero_or(const SourceLocation& w, const std::string& what, double v, const Range& r) const {
    finite(w, what, v);
    if (v != 0.0 && !(v >= r.lo && v <= r.hi))
      fail(w, what + " " + format_number(v) + " is outside the allowed range: " + range_text(r));
  }
  void quat(const SourceLocation& w, const std::string& what, Quat* q) const {
    finite(w, what, *q);
    if (!(qnorm(*q) > 1e-12)) fail(w, what + " is a zero quaternion");
    *q = qnormalized(*q);
  }
  template <class V>
  void unique_names(const V& v, const char* kind, const std::vector<SourceLocation>& where) const {
    std::map<std::string, size_t> seen;
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string& n = v[i].name;
      if (n.empty()) continue;
      auto [it, fresh] = seen.emplace(n, i);
      if (!fresh) {
        SourceLocation w = i < where.size() ? where[i] : SourceLocation{s->source_file, 0, ""};
        w = at(w, std::string(kind) + " '" + n + "'");
        std::string first;
        if (it->second < where.size() && where[it->second].line > 0)
          first = " (first defined at line " + std::to_string(where[it->second].line) + ")";
        fail(w, std::string("duplicate ") + kind + " name '" + n + "'" + first);
      }
    }
  }

  void run() {
    SourceLocation model_loc = at(s->option.where, "option");
    finite(model_loc, "timestep", s->option.timestep);
    if (!(s->option.timestep >= kMinTimestep && s->option.timestep <= kMaxTimestep))
      fail(model_loc, "timestep " + format_number(s->option.timestep) + " must be in [" + format_number(kMinTimestep) +
                          ", " + format_number(kMaxTimestep) + "] seconds");
    at_most(model_loc, "gravity", s->option.gravity, kMaxGravity, " m/s^2");

    const int nb = static_cast<int>(s->bodies.size());
    const int nj = static_cast<int>(s->joints.size());
    const int ng = static_cast<int>(s->geoms.size());
    std::vector<int> joint_owner(nj, -1), geom_owner(ng, -2);
    std::vector<int> depth(nb, 0);
    std::vector<bool> moving(nb, false);
    for (int i = 0; i < nb; ++i) {
      BodySpec& b = s->bodies[i];
      SourceLocation w = at(b.where, "body #" + std::to_string(i));
      if (b.parent < -1 || b.parent >= i)
        fail(w, "body tree is not parents-first (parent " + std::to_string(b.parent) + " of body " +
                    std::to_string(i) + "): cycle or forward reference");
      depth[i] = b.parent < 0 ? 1 : depth[b.parent] + 1;
      if (depth[i] > opt.max_body_depth)
        fail(w, "bodies nested deeper than " + std::to_string(opt.max_body_depth) + " levels");
      at_most(w, "pos", b.pos, kMaxLength, " m");
      quat(w, "quat", &b.quat);
      for (int j : b.joints) {
        if (j < 0 || j >= nj) fail(w, "joint index out of range");
        if (joint_owner[j] >= 0) fail(w, "joint " + std::to_string(j) + " attached to two bodies");
        joint_owner[j] = i;
        if (s->joints[j].type != JointType::Fixed) moving[i] = true;
      }
      if (b.parent >= 0 && moving[b.parent]) moving[i] = true;
      for (int g : b.geoms) {
        if (g < 0 || g >= ng) fail(w, "geom index out of range");
        if (geom_owner[g] != -2) fail(w, "geom " + std::to_string(g) + " attached twice");
        geom_owner[g] = i;
      }
    }
    for (int g : s->world_geoms) {
      if (g < 0 || g >= ng) fail({s->source_file, 0, "worldbody"}, "world geom index out of range");
      if (geom_owner[g] != -2) fail(at(s->geoms[g].where, "geom"), "geom attached twice");
      geom_owner[g] = -1;
    }
    // Joints.
    for (int j = 0; j < nj; ++j) {
      JointSpec& jt = s->joints[j];
      SourceLocation w = at(jt.where, "joint #" + std::to_string(j));
      if (joint_owner[j] < 0) fail(w, "joint is not attached to any body");
      at_most(w, "pos", jt.pos, kMaxLength, " m");
      finite(w, "axis", jt.axis);
      at_most(w, "range", jt.range_lo, kMaxAngle, "");
      at_most(w, "range", jt.range_hi, kMaxAngle, "");
      finite(w, "armature", jt.armature);
      finite(w, "damping", jt.damping);
      finite(w, "stiffness", jt.stiffness);
      at_most(w, "ref", jt.ref, kMaxAngle, "");
      if (jt.armature < 0 || jt.damping < 0 || jt.stiffness < 0)
        fail(w, "armature, damping and stiffness must be >= 0");
      zero_or(w, "damping", jt.damping, kDamping);
      zero_or(w, "stiffness", jt.stiffness, kStiffness);
      zero_or(w, "armature", jt.armature, kArmature);
      if (jt.type == JointType::Hinge || jt.type == JointType::Slide) {
        double n = norm(jt.axis);
        if (!(n > 1e-9)) fail(w, "joint axis has zero length");
        jt.axis = scale(jt.axis, 1.0 / n);
      }
      if (jt.limited && jt.range_lo > jt.range_hi)
        fail(w, "joint range lower bound " + format_number(jt.range_lo) + " is above upper bound " +
                    format_number(jt.range_hi));
      if (jt.type == JointType::Free) {
        const BodySpec& b = s->bodies[joint_owner[j]];
        if (b.parent != -1) fail(w, "a free joint is only allowed on a root body (directly under the world)");
        if (b.joints.size() != 1) fail(w, "a body with a free joint cannot have other joints");
      }
    }
    // Geoms.
    for (int g = 0; g < ng; ++g) {
      GeomSpec& gs = s->geoms[g];
      SourceLocation w = at(gs.where, "geom #" + std::to_string(g));
      if (geom_owner[g] == -2) fail(w, "geom is attached to no body");
      finite(w, "size", gs.size);
      at_most(w, "pos", gs.pos, kMaxLength, " m");
      quat(w, "quat", &gs.quat);
      at_most(w, "friction", gs.friction, kMaxFriction, "");
      at_most(w, "density", gs.density, kMaxDensity, " kg/m^3");
      at_most(w, "mass", gs.mass, kMaxMass, " kg");
      at_most(w, "solref", gs.solref_timeconst, kMaxSolref, "");
      at_most(w, "solref", gs.solref_dampratio, kMaxSolref, "");
      for (float c : gs.rgba)
        if (!std::isfinite(c)) fail(w, "rgba is not finite");
      for (double f : gs.friction)
        if (f < 0) fail(w, "friction must be >= 0");
      int n = 0;
      bool allow_zero = false;
      switch (gs.type) {
        case GeomType::Sphere: n = 1; break;
        case GeomType::Capsule:
        case GeomType::Cylinder: n = 2; break;
        case GeomType::Box: n = 3; break;
        case GeomType::Plane: n = 3; allow_zero = true; break;
        case GeomType::Mesh: n = 0; break;
      }
      for (int k = 0; k < n; ++k) {
        double v = gs.size[k];
        if (allow_zero ? v < 0 : !(v > 0))
          fail(w, std::string(to_string(gs.type)) + " size[" + std::to_string(k) + "] = " + format_number(v) +
                      " must be " + (allow_zero ? ">= 0" : "> 0"));
      }
      for (double v : gs.size)
        if (std::fabs(v) > kMaxLength)
          fail(w, "absurd geom size " + format_number(v) + " m (allowed range [-1e4, 1e4] m)");
      if (gs.type == GeomType::Mesh) {
        if (gs.mesh < 0 || gs.mesh >= static_cast<int>(s->meshes.size())) fail(w, "mesh geom without mesh data");
      }
      if (gs.type == GeomType::Plane && geom_owner[g] >= 0 && moving[geom_owner[g]])
        fail(w, "plane geoms are only allowed on static bodies (the world)");
    }
    // Bodies: mass and inertia.
    int heaviest = -1, lightest = -1;
    for (int i = 0; i < nb; ++i) {
      BodySpec& b = s->bodies[i];
      SourceLocation w = at(b.where, "body #" + std::to_string(i));
      finite(w, "mass", b.mass);
      at_most(w, "com", b.com, kMaxLength, " m");
      finite(w, "inertia", b.inertia);
      if (b.mass < 0) fail(w, "negative mass " + format_number(b.mass));
      if (!moving[i]) continue;  // welded to the world: static, mass irrelevant
      if (!(b.mass > 0)) {
        std::string why = b.geoms.empty() ? " (no <inertial> and no geoms)" : "";
        fail(w, "moving body has no mass" + why + ": mass must be > 0");
      }
      if (b.mass < kMinMass || b.mass > kMaxMass)
        fail(w, "mass " + format_number(b.mass) + " kg is outside the allowed range [" + format_number(kMinMass) +
                    ", " + format_number(kMaxMass) + "] kg for a moving body");
      if (heaviest < 0 || b.mass > s->bodies[heaviest].mass) heaviest = i;
      if (lightest < 0 || b.mass < s->bodies[lightest].mass) lightest = i;
      Mat3 I = inertia_matrix(b.inertia);
      Eigen::Matrix3d M;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M(r, c) = I[r * 3 + c];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M, Eigen::EigenvaluesOnly);
      Eigen::Vector3d ev = es.eigenvalues();
      double mx = ev.cwiseAbs().maxCoeff();
      if (!(ev.minCoeff() > 0) || ev.minCoeff() < 1e-12 * mx || mx == 0)
        fail(w, "inertia is not positive definite (principal moments " + format_number(ev(0)) + ", " +
                    format_number(ev(1)) + ", " + format_number(ev(2)) + ")");
      if (mx > kMaxInertia || ev.minCoeff() < 1e-15)
        fail(w, "inertia principal moments " + format_number(ev(0)) + ", " + format_number(ev(1)) + ", " +
                    format_number(ev(2)) + " kg m^2 are outside the allowed range [1e-15, " +
                    format_number(kMaxInertia) + "]");
      double tol = 1e-9 * mx;
      if (ev(0) + ev(1) < ev(2) - tol)
        warn(s, w, "inertia violates the triangle inequality (principal moments " + format_number(ev(0)) + ", " +
                       format_number(ev(1)) + ", " + format_number(ev(2)) + ")", opt);
    }
    if (heaviest >= 0 && s->bodies[heaviest].mass > kMaxMassRatio * s->bodies[lightest].mass)
      fail(at(s->bodies[heaviest].where, "body #" + std::to_string(heaviest)),
           "mass ratio between body '" + s->bodies[heaviest].name + "' (" + format_number(s->bodies[heaviest].mass) +
               " kg) and body '" + s->bodies[lightest].name + "' (" + format_number(s->bodies[lightest].mass) +
               " kg) is above " + format_number(kMaxMassRatio) + ": ODE cannot integrate it stably");
    for (const MeshData& m : s->meshes) {
      for (float v : m.vertices)
        if (!std::isfinite(v)) fail({m.path, 0, "mesh '" + m.name + "'"}, "non-finite vertex");
      for (float v : m.vertices)
        if (std::fabs(v) > kMaxLength)
          fail({m.path, 0, "mesh '" + m.name + "'"}, "absurd vertex coordinate (allowed range [-1e4, 1e4] m)");
    }
    // Actuators.
    for (size_t a = 0; a < s->actuators.size(); ++a) {
      ActuatorSpec& ac = s->actuators[a];
      SourceLocation w = at(ac.where, "actuator #" + std::to_string(a));
      if (ac.joint < 0 || ac.joint >= nj) fail(w, "actuator references no joint");
      const JointSpec& jt = s->joints[ac.joint];
      if (jt.type != JointType::Hinge && jt.type != JointType::Slide)
        fail(w, std::string("actuator drives ") + to_string(jt.type) + " joint '" + jt.name +
                    "'; only 1-DoF joints (hinge, slide) can be actuated");
      at_most(w, "gear", ac.gear, kMaxGear, "");
      at_most(w, "ctrlrange", ac.ctrl_lo, kMaxCtrl, "");
      at_most(w, "ctrlrange", ac.ctrl_hi, kMaxCtrl, "");
      at_most(w, "kp", ac.kp, kMaxKp, "");
      at_most(w, "kd", ac.kd, kMaxKd, "");
      at_most(w, "force limit", ac.force_limit, kMaxForce, "");
      if (ac.ctrl_lo > ac.ctrl_hi) fail(w, "control range lower bound is above the upper bound");
      if (ac.force_limit < 0) fail(w, "force limit must be >= 0");
      if (ac.kp < 0 || ac.kd < 0) fail(w, "PD gains must be >= 0");
      if (ac.gear == 0) warn(s, w, "actuator gear is 0: it has no effect", opt);
    }
    // Sites and cameras.
    for (size_t i = 0; i < s->sites.size(); ++i) {
      SiteSpec& st = s->sites[i];
      SourceLocation w{s->source_file, 0, "site '" + st.name + "'"};
      if (st.body < -1 || st.body >= nb) fail(w, "site body index out of range");
      at_most(w, "pos", st.pos, kMaxLength, " m");
      quat(w, "quat", &st.quat);
    }
    for (size_t i = 0; i < s->cameras.size(); ++i) {
      CameraSpec& c = s->cameras[i];
      SourceLocation w{s->source_file, 0, "camera '" + c.name + "'"};
      if (c.body < -1 || c.body >= nb) fail(w, "camera body index out of range");
      at_most(w, "pos", c.pos, kMaxLength, " m");
      quat(w, "quat", &c.quat);
      finite(w, "fovy", c.fovy_deg);
      if (!(c.fovy_deg > 0 && c.fovy_deg < 180)) fail(w, "fovy must be in (0, 180) degrees");
    }
    // Unique names per kind.
    auto locs = [](const auto& v) {
      std::vector<SourceLocation> out;
      for (const auto& x : v) out.push_back(x.where);
      return out;
    };
    unique_names(s->bodies, "body", locs(s->bodies));
    unique_names(s->joints, "joint", locs(s->joints));
    unique_names(s->geoms, "geom", locs(s->geoms));
    unique_names(s->actuators, "actuator", locs(s->actuators));
    unique_names(s->sites, "site", {});
    unique_names(s->cameras, "camera", {});
  }
};

}  // namespace

void warn(ModelSpec* spec, const SourceLocation& where, const std::string& message, const LoadOptions& options) {
  if (options.strict) throw ModelError(where, message + " (strict mode)");
  spec->warnings.push_back(ModelError::format(where, message));
}

void validate(ModelSpec* spec, const LoadOptions& options) {
  Checker c{spec, options};
  c.run();
}

}  // namespace grove::model
