#include "engine/model/validate.h"

#include <cmath>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "engine/model/mass_properties.h"
#include "engine/model/spatial.h"

namespace grove::model {

namespace {

constexpr double kMaxSize = 1.0e6;  // metres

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

  void finite(const SourceLocation& w, const std::string& what, double v) const {
    if (!std::isfinite(v)) fail(w, what + " is not finite");
  }
  template <size_t N>
  void finite(const SourceLocation& w, const std::string& what, const std::array<double, N>& v) const {
    for (double x : v)
      if (!std::isfinite(x)) fail(w, what + " is not finite");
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
    if (!(s->option.timestep > 0 && s->option.timestep <= 1.0))
      fail(model_loc, "timestep " + format_number(s->option.timestep) + " must be in (0, 1] seconds");
    finite(model_loc, "gravity", s->option.gravity);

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
      finite(w, "pos", b.pos);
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
      finite(w, "pos", jt.pos);
      finite(w, "axis", jt.axis);
      finite(w, "range", jt.range_lo);
      finite(w, "range", jt.range_hi);
      finite(w, "armature", jt.armature);
      finite(w, "damping", jt.damping);
      finite(w, "stiffness", jt.stiffness);
      finite(w, "ref", jt.ref);
      if (jt.armature < 0 || jt.damping < 0 || jt.stiffness < 0)
        fail(w, "armature, damping and stiffness must be >= 0");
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
      finite(w, "pos", gs.pos);
      quat(w, "quat", &gs.quat);
      finite(w, "friction", gs.friction);
      finite(w, "density", gs.density);
      finite(w, "mass", gs.mass);
      finite(w, "solref", gs.solref_timeconst);
      finite(w, "solref", gs.solref_dampratio);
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
        if (std::fabs(v) > kMaxSize)
          fail(w, "absurd geom size " + format_number(v) + " m (limit 1e6 m)");
      if (gs.type == GeomType::Mesh) {
        if (gs.mesh < 0 || gs.mesh >= static_cast<int>(s->meshes.size())) fail(w, "mesh geom without mesh data");
      }
      if (gs.type == GeomType::Plane && geom_owner[g] >= 0 && moving[geom_owner[g]])
        fail(w, "plane geoms are only allowed on static bodies (the world)");
    }
    // Bodies: mass and inertia.
    for (int i = 0; i < nb; ++i) {
      BodySpec& b = s->bodies[i];
      SourceLocation w = at(b.where, "body #" + std::to_string(i));
      finite(w, "mass", b.mass);
      finite(w, "com", b.com);
      finite(w, "inertia", b.inertia);
      if (b.mass < 0) fail(w, "negative mass " + format_number(b.mass));
      if (!moving[i]) continue;  // welded to the world: static, mass irrelevant
      if (!(b.mass > 0)) {
        std::string why = b.geoms.empty() ? " (no <inertial> and no geoms)" : "";
        fail(w, "moving body has no mass" + why + ": mass must be > 0");
      }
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
      double tol = 1e-9 * mx;
      if (ev(0) + ev(1) < ev(2) - tol)
        warn(s, w, "inertia violates the triangle inequality (principal moments " + format_number(ev(0)) + ", " +
                       format_number(ev(1)) + ", " + format_number(ev(2)) + ")", opt);
    }
    for (const MeshData& m : s->meshes) {
      for (float v : m.vertices)
        if (!std::isfinite(v)) fail({m.path, 0, "mesh '" + m.name + "'"}, "non-finite vertex");
      for (float v : m.vertices)
        if (std::fabs(v) > kMaxSize) fail({m.path, 0, "mesh '" + m.name + "'"}, "absurd vertex coordinate (> 1e6 m)");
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
      for (double v : {ac.gear, ac.ctrl_lo, ac.ctrl_hi, ac.force_limit, ac.kp, ac.kd}) finite(w, "actuator value", v);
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
      finite(w, "pos", st.pos);
      quat(w, "quat", &st.quat);
    }
    for (size_t i = 0; i < s->cameras.size(); ++i) {
      CameraSpec& c = s->cameras[i];
      SourceLocation w{s->source_file, 0, "camera '" + c.name + "'"};
      if (c.body < -1 || c.body >= nb) fail(w, "camera body index out of range");
      finite(w, "pos", c.pos);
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
