// The MJCF element readers: one element each (geom, joint, site, camera, inertial,
// actuator) and the orientation attributes they share.
#include <cmath>

#include "engine/model/mass_properties.h"
#include "engine/model/mjcf_importer_impl.h"
#include "engine/model/spatial.h"

namespace grove::model::mjcf_detail {

Quat Importer::orientation(const XMLElement* e, const std::string& tag, int cls, const SourceLocation& w) const {
  static const char* kAttrs[] = {"quat", "axisangle", "xyaxes", "zaxis", "euler"};
  int own = 0;
  for (const char* a : kAttrs)
    if (e->Attribute(a)) ++own;
  if (own > 1) throw ModelError(w, "more than one orientation attribute (quat, axisangle, xyaxes, zaxis, euler)");
  const char* which = nullptr;
  for (const char* a : kAttrs)
    if (e->Attribute(a)) which = a;
  if (!which)
    for (const char* a : kAttrs)
      if (get(e, tag, cls, a)) { which = a; break; }
  if (!which) return kIdentityQuat;
  std::string k = which;
  if (k == "quat") {
    auto v = nums(e, tag, cls, "quat", 4, 4, w);
    Quat q{v[0], v[1], v[2], v[3]};
    if (!(qnorm(q) > 1e-12)) throw ModelError(w, "attribute 'quat': zero quaternion");
    return qnormalized(q);
  }
  if (k == "axisangle") {
    auto v = nums(e, tag, cls, "axisangle", 4, 4, w);
    Vec3 ax{v[0], v[1], v[2]};
    if (!(norm(ax) > 1e-12)) throw ModelError(w, "attribute 'axisangle': zero-length axis");
    return qaxisangle(ax, angle(v[3]));
  }
  if (k == "xyaxes") {
    auto v = nums(e, tag, cls, "xyaxes", 6, 6, w);
    Vec3 x{v[0], v[1], v[2]}, y{v[3], v[4], v[5]};
    if (!(norm(x) > 1e-12)) throw ModelError(w, "attribute 'xyaxes': zero-length x axis");
    x = normalized(x);
    y = sub(y, scale(x, dot(x, y)));
    if (!(norm(y) > 1e-12)) throw ModelError(w, "attribute 'xyaxes': y axis is zero or parallel to x");
    y = normalized(y);
    Vec3 z = cross(x, y);
    Mat3 m{x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]};
    return mattoq(m);
  }
  if (k == "zaxis") {
    auto v = nums(e, tag, cls, "zaxis", 3, 3, w);
    Vec3 z{v[0], v[1], v[2]};
    if (!(norm(z) > 1e-12)) throw ModelError(w, "attribute 'zaxis': zero-length axis");
    return qfromz(z);
  }
  // euler
  auto v = nums(e, tag, cls, "euler", 3, 3, w);
  Quat q = kIdentityQuat;
  for (int i = 0; i < 3; ++i) {
    char c = eulerseq_[i];
    char lc = static_cast<char>(std::tolower(c));
    Vec3 ax{lc == 'x' ? 1.0 : 0.0, lc == 'y' ? 1.0 : 0.0, lc == 'z' ? 1.0 : 0.0};
    Quat r = qaxisangle(ax, angle(v[i]));
    q = (c == lc) ? qmul(q, r) : qmul(r, q);  // lower case: moving axes; upper: fixed axes
  }
  return qnormalized(q);
}

GeomSpec Importer::read_geom(const XMLElement* e, int cls, int body) {
  check_attributes(e, "geom");
  int index = static_cast<int>(spec_.geoms.size());
  std::string what = e->Attribute("name") ? std::string("geom '") + e->Attribute("name") + "'"
                                          : "geom #" + std::to_string(index);
  SourceLocation w = loc(e, what);
  GeomSpec g;
  g.where = w;
  if (e->Attribute("name")) g.name = e->Attribute("name");
  std::string type = get(e, "geom", cls, "type") ? get(e, "geom", cls, "type") : "sphere";
  if (type == "sphere") g.type = GeomType::Sphere;
  else if (type == "capsule") g.type = GeomType::Capsule;
  else if (type == "cylinder") g.type = GeomType::Cylinder;
  else if (type == "box") g.type = GeomType::Box;
  else if (type == "plane") g.type = GeomType::Plane;
  else if (type == "mesh") g.type = GeomType::Mesh;
  else if (type == "ellipsoid" || type == "hfield" || type == "sdf") {
    g.type = GeomType::Plane;  // marker: skipped by the caller
    g.name = "\x01skip";
    warn_once("geom-type-" + type, w, "geom type '" + type + "' is not supported; the geom was ignored");
    return g;
  } else {
    throw ModelError(w, "unknown geom type '" + type + "'");
  }
  std::vector<double> size;
  if (get(e, "geom", cls, "size")) size = nums(e, "geom", cls, "size", 1, 3, w);
  for (size_t i = 0; i < size.size(); ++i) g.size[i] = size[i];
  g.pos = vec3(e, "geom", cls, "pos", {0, 0, 0}, w);
  g.quat = orientation(e, "geom", cls, w);
  if (const char* ft = get(e, "geom", cls, "fromto")) {
    auto v = xml::parse_numbers(ft, "fromto", 6, 6, w);
    if (g.type != GeomType::Capsule && g.type != GeomType::Cylinder && g.type != GeomType::Box)
      throw ModelError(w, "attribute 'fromto' is only supported for capsule, cylinder and box geoms");
    Vec3 a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]};
    Vec3 d = sub(b, a);
    double len = norm(d);
    if (!(len > 1e-12)) throw ModelError(w, "attribute 'fromto': the two end points coincide");
    g.pos = scale(add(a, b), 0.5);
    g.quat = qfromz(d);
    if (g.type == GeomType::Box) {
      if (size.size() < 2) throw ModelError(w, "box with fromto needs size with 2 values (half x, half y)");
      g.size[2] = len / 2;
    } else {
      g.size[1] = len / 2;
    }
  } else {
    size_t need = g.type == GeomType::Sphere ? 1 : g.type == GeomType::Box || g.type == GeomType::Plane ? 3
                  : g.type == GeomType::Mesh ? 0 : 2;
    if (size.size() < need)
      throw ModelError(w, std::string(to_string(g.type)) + " geom needs 'size' with " + std::to_string(need) +
                              " value(s), got " + std::to_string(size.size()));
  }
  if (g.type == GeomType::Mesh) {
    const char* m = get(e, "geom", cls, "mesh");
    if (!m) throw ModelError(w, "mesh geom without a 'mesh' attribute");
    auto it = mesh_index_.find(m);
    if (it == mesh_index_.end()) throw ModelError(w, std::string("unknown mesh '") + m + "'");
    g.mesh = it->second;
    const MeshData& md = spec_.meshes[g.mesh];
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (size_t i = 0; i < md.vertices.size(); ++i) {
      lo[i % 3] = std::fmin(lo[i % 3], md.vertices[i]);
      hi[i % 3] = std::fmax(hi[i % 3], md.vertices[i]);
    }
    for (int k = 0; k < 3; ++k) g.size[k] = md.vertices.empty() ? 0.0 : (hi[k] - lo[k]) / 2;
  }
  g.density = num(e, "geom", cls, "density", 1000.0, w);
  if (get(e, "geom", cls, "mass")) {
    g.mass = num(e, "geom", cls, "mass", 0.0, w);
    if (g.mass < 0) throw ModelError(w, "attribute 'mass': negative mass " + format_number(g.mass));
  }
  if (g.density < 0) throw ModelError(w, "attribute 'density': negative density");
  if (get(e, "geom", cls, "friction")) {
    auto f = nums(e, "geom", cls, "friction", 1, 3, w);
    for (size_t i = 0; i < f.size(); ++i) g.friction[i] = f[i];
  }
  if (get(e, "geom", cls, "contype")) g.contype = xml::parse_int(get(e, "geom", cls, "contype"), "contype", w);
  if (get(e, "geom", cls, "conaffinity"))
    g.conaffinity = xml::parse_int(get(e, "geom", cls, "conaffinity"), "conaffinity", w);
  if (get(e, "geom", cls, "solref")) {
    auto s = nums(e, "geom", cls, "solref", 2, 2, w);
    if (s[0] <= 0 || s[1] <= 0) {
      warn_once("geom@solref-direct", w, "solref with non-positive values (direct stiffness/damping) is not supported; default used");
    } else {
      g.solref_timeconst = s[0];
      g.solref_dampratio = s[1];
    }
  }
  if (get(e, "geom", cls, "rgba")) {
    auto c = nums(e, "geom", cls, "rgba", 4, 4, w);
    g.rgba = {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
  } else if (const char* mat = get(e, "geom", cls, "material")) {
    auto it = materials_.find(mat);
    if (it != materials_.end()) g.rgba = it->second;
  }
  (void)body;
  return g;
}

void Importer::read_joint(const XMLElement* e, int cls, int body, bool freejoint) {
  check_attributes(e, freejoint ? "freejoint" : "joint");
  int index = static_cast<int>(spec_.joints.size());
  std::string what = e->Attribute("name") ? std::string("joint '") + e->Attribute("name") + "'"
                                          : "joint #" + std::to_string(index);
  SourceLocation w = loc(e, what);
  JointSpec j;
  j.where = w;
  if (e->Attribute("name")) j.name = e->Attribute("name");
  std::string type = freejoint ? "free" : (get(e, "joint", cls, "type") ? get(e, "joint", cls, "type") : "hinge");
  if (type == "hinge") j.type = JointType::Hinge;
  else if (type == "slide") j.type = JointType::Slide;
  else if (type == "ball") j.type = JointType::Ball;
  else if (type == "free") j.type = JointType::Free;
  else throw ModelError(w, "unknown joint type '" + type + "'");
  if (j.type == JointType::Free) {
    if (spec_.bodies[body].parent != -1)
      throw ModelError(w, "a free joint is only allowed on a body directly under <worldbody>");
    spec_.joints.push_back(j);
    spec_.bodies[body].joints.push_back(index);
    return;
  }
  j.pos = vec3(e, "joint", cls, "pos", {0, 0, 0}, w);
  j.axis = vec3(e, "joint", cls, "axis", {0, 0, 1}, w);
  bool angular = j.type != JointType::Slide;
  const char* range = get(e, "joint", cls, "range");
  if (range) {
    auto r = xml::parse_numbers(range, "range", 2, 2, w);
    j.range_lo = angular ? angle(r[0]) : r[0];
    j.range_hi = angular ? angle(r[1]) : r[1];
  }
  std::string limited = get(e, "joint", cls, "limited") ? get(e, "joint", cls, "limited") : "auto";
  if (limited == "true") j.limited = true;
  else if (limited == "false") j.limited = false;
  else if (limited == "auto") j.limited = autolimits_ && range != nullptr;
  else throw ModelError(w, "attribute 'limited': expected true, false or auto, got '" + limited + "'");
  if (j.limited && !range) throw ModelError(w, "limited joint without a 'range'");
  j.armature = num(e, "joint", cls, "armature", 0.0, w);
  j.damping = num(e, "joint", cls, "damping", 0.0, w);
  j.stiffness = num(e, "joint", cls, "stiffness", 0.0, w);
  double ref = num(e, "joint", cls, "ref", 0.0, w);
  j.ref = (j.type == JointType::Hinge) ? angle(ref) : ref;
  if (j.armature < 0) throw ModelError(w, "attribute 'armature': negative");
  if (j.damping < 0) throw ModelError(w, "attribute 'damping': negative");
  if (j.stiffness < 0) throw ModelError(w, "attribute 'stiffness': negative");
  // Joint-level attributes set only in defaults are checked there; still flag physics ones.
  for (const char* a : {"springref", "frictionloss"}) {
    const char* v = get(e, "joint", cls, a);
    if (v && !e->Attribute(a)) {
      try {
        if (xml::parse_number(v, a, w) != 0.0)
          warn_once(std::string("joint@") + a, w, std::string("attribute '") + a + "' of <joint> is not supported and was ignored");
      } catch (const ModelError&) {
      }
    }
  }
  spec_.joints.push_back(j);
  spec_.bodies[body].joints.push_back(index);
}

void Importer::read_site(const XMLElement* e, int cls, int body) {
  check_attributes(e, "site");
  SourceLocation w = loc(e);
  SiteSpec s;
  if (e->Attribute("name")) s.name = e->Attribute("name");
  s.body = body;
  s.pos = vec3(e, "site", cls, "pos", {0, 0, 0}, w);
  s.quat = orientation(e, "site", cls, w);
  if (const char* ft = get(e, "site", cls, "fromto")) {
    auto v = xml::parse_numbers(ft, "fromto", 6, 6, w);
    Vec3 a{v[0], v[1], v[2]}, b{v[3], v[4], v[5]};
    s.pos = scale(add(a, b), 0.5);
    if (norm(sub(b, a)) > 1e-12) s.quat = qfromz(sub(b, a));
  }
  spec_.sites.push_back(s);
}

void Importer::read_camera(const XMLElement* e, int cls, int body) {
  check_attributes(e, "camera");
  SourceLocation w = loc(e);
  CameraSpec c;
  if (e->Attribute("name")) c.name = e->Attribute("name");
  c.body = body;
  c.pos = vec3(e, "camera", cls, "pos", {0, 0, 0}, w);
  c.quat = orientation(e, "camera", cls, w);
  c.fovy_deg = num(e, "camera", cls, "fovy", 45.0, w);
  if (!(c.fovy_deg > 0 && c.fovy_deg < 180)) throw ModelError(w, "attribute 'fovy': must be in (0, 180) degrees");
  std::string mode = get(e, "camera", cls, "mode") ? get(e, "camera", cls, "mode") : "fixed";
  if (mode == "track" || mode == "trackcom") c.track = true;
  else if (mode == "fixed") c.track = false;
  else if (mode == "targetbody" || mode == "targetbodycom")
    warn_once("camera-mode", w, "camera mode '" + mode + "' is not supported; the camera is fixed");
  else throw ModelError(w, "unknown camera mode '" + mode + "'");
  spec_.cameras.push_back(c);
}

void Importer::read_inertial(const XMLElement* e, BodySpec* b) {
  check_attributes(e, "inertial");
  SourceLocation w = loc(e, "inertial of " + (b->name.empty() ? std::string("body") : "body '" + b->name + "'"));
  if (!e->Attribute("pos")) throw ModelError(w, "inertial without 'pos'");
  if (!e->Attribute("mass")) throw ModelError(w, "inertial without 'mass'");
  Vec3 pos = vec3(e, "inertial", -1, "pos", {0, 0, 0}, w);
  Quat q = orientation(e, "inertial", -1, w);
  double mass = xml::parse_number(e->Attribute("mass"), "mass", w);
  if (mass < 0) throw ModelError(w, "attribute 'mass': negative mass " + format_number(mass));
  Mat3 I{};
  if (e->Attribute("diaginertia") && e->Attribute("fullinertia"))
    throw ModelError(w, "both 'diaginertia' and 'fullinertia' given");
  if (const char* d = e->Attribute("diaginertia")) {
    auto v = xml::parse_numbers(d, "diaginertia", 3, 3, w);
    I = rotate_inertia(Mat3{v[0], 0, 0, 0, v[1], 0, 0, 0, v[2]}, q);
  } else if (const char* f = e->Attribute("fullinertia")) {
    auto v = xml::parse_numbers(f, "fullinertia", 6, 6, w);
    if (e->Attribute("quat") || e->Attribute("euler") || e->Attribute("axisangle") || e->Attribute("xyaxes") ||
        e->Attribute("zaxis"))
      throw ModelError(w, "'fullinertia' cannot be combined with an orientation");
    I = inertia_matrix({v[0], v[1], v[2], v[3], v[4], v[5]});
  } else {
    throw ModelError(w, "inertial needs 'diaginertia' or 'fullinertia'");
  }
  MassProps mp{mass, pos, I};
  store(mp, b);
  b->where.line = b->where.line ? b->where.line : e->GetLineNum();
}

void Importer::read_actuator(const XMLElement* e, int cls) {
  std::string tag = e->Name();
  int index = static_cast<int>(spec_.actuators.size());
  std::string what = e->Attribute("name") ? std::string("actuator '") + e->Attribute("name") + "'"
                                          : tag + " #" + std::to_string(index);
  SourceLocation w = loc(e, what);
  if (tag != "motor" && tag != "position") {
    warn_once("actuator/" + tag, w, "actuator type <" + tag + "> is not supported and was ignored");
    return;
  }
  for (const char* tr : {"tendon", "site", "body", "jointinparent", "cranksite", "slidersite", "refsite"}) {
    if (e->Attribute(tr)) {
      warn_once(std::string("actuator-transmission-") + tr, w,
                std::string("actuator transmission '") + tr + "' is not supported; the actuator was ignored");
      return;
    }
  }
  check_attributes(e, tag);
  ActuatorSpec a;
  a.where = w;
  if (e->Attribute("name")) a.name = e->Attribute("name");
  const char* jn = e->Attribute("joint");
  if (!jn) throw ModelError(w, "actuator without a 'joint'");
  a.joint = spec_.joint_index(jn);
  if (a.joint < 0) throw ModelError(w, std::string("actuator references unknown joint '") + jn + "'");
  if (get(e, tag, cls, "gear")) {
    auto g = nums(e, tag, cls, "gear", 1, 6, w);
    a.gear = g[0];
    for (size_t i = 1; i < g.size(); ++i)
      if (g[i] != 0) warn_once("actuator-gear6", w, "gear components after the first are not supported and were ignored");
  }
  const char* cr = get(e, tag, cls, "ctrlrange");
  std::string cl = get(e, tag, cls, "ctrllimited") ? get(e, tag, cls, "ctrllimited") : "auto";
  bool climited = cl == "true" || (cl == "auto" && autolimits_ && cr);
  if (cl != "true" && cl != "false" && cl != "auto")
    throw ModelError(w, "attribute 'ctrllimited': expected true, false or auto, got '" + cl + "'");
  if (climited) {
    if (!cr) throw ModelError(w, "ctrllimited actuator without a 'ctrlrange'");
    auto r = xml::parse_numbers(cr, "ctrlrange", 2, 2, w);
    a.ctrl_lo = r[0];
    a.ctrl_hi = r[1];
    if (r[0] > r[1]) throw ModelError(w, "attribute 'ctrlrange': lower bound is above the upper bound");
  } else {
    a.ctrl_lo = -kUnlimitedCtrl;
    a.ctrl_hi = kUnlimitedCtrl;
  }
  const char* fr = get(e, tag, cls, "forcerange");
  std::string fl = get(e, tag, cls, "forcelimited") ? get(e, tag, cls, "forcelimited") : "auto";
  bool flimited = fl == "true" || (fl == "auto" && autolimits_ && fr);
  double force = 0.0;
  if (flimited) {
    if (!fr) throw ModelError(w, "forcelimited actuator without a 'forcerange'");
    auto r = xml::parse_numbers(fr, "forcerange", 2, 2, w);
    if (r[0] > r[1]) throw ModelError(w, "attribute 'forcerange': lower bound is above the upper bound");
    force = std::fmax(std::fabs(r[0]), std::fabs(r[1]));
    if (std::fabs(std::fabs(r[0]) - std::fabs(r[1])) > 1e-9 * force)
      warn_once("actuator-asym-force", w, "asymmetric forcerange is not supported; max |force| used both ways");
  }
  if (tag == "motor") {
    a.kp = std::fabs(a.gear);
    a.kd = 0.1 * std::fabs(a.gear);
    a.force_limit = force;
  } else {
    a.kp = num(e, tag, cls, "kp", 1.0, w);
    a.kd = num(e, tag, cls, "kv", 0.0, w);
    if (a.kp < 0 || a.kd < 0) throw ModelError(w, "negative position gains kp/kv");
    if (std::fabs(a.gear - 1.0) > 0) {
      // PD servo on gear * q; fold it into the gains.
      a.kp *= a.gear * a.gear;
      a.kd *= a.gear * a.gear;
      a.gear = 1.0;
    }
    if (flimited) a.force_limit = force;
    else if (climited) a.force_limit = a.kp * (a.ctrl_hi - a.ctrl_lo);
    else a.force_limit = a.kp * kPi;
  }
  spec_.actuators.push_back(a);
}

}  // namespace grove::model::mjcf_detail
