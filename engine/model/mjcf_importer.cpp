#include "engine/model/mjcf_importer.h"

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "engine/model/mass_properties.h"
#include "engine/model/mesh_loader.h"
#include "engine/model/mjcf_defaults.h"
#include "engine/model/spatial.h"
#include "engine/model/validate.h"
#include "engine/model/xml_util.h"

namespace grove::model {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using mjcf::Defaults;

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnlimitedCtrl = 1.0e6;

enum class InertiaFromGeom { False, True, Auto };

// What the importer knows about each element kind's attributes.
struct AttrTable {
  std::set<std::string> supported;
  std::set<std::string> harmless;
  // attribute -> value that makes it a no-op (any other value gives a warning)
  std::map<std::string, std::string> neutral;
};

const std::map<std::string, AttrTable>& attr_tables() {
  static const std::set<std::string> kPose{"pos", "quat", "euler", "axisangle", "xyaxes", "zaxis"};
  auto with_pose = [&](std::set<std::string> s) {
    s.insert(kPose.begin(), kPose.end());
    return s;
  };
  static const std::map<std::string, AttrTable> t = {
      {"mujoco", {{"model"}, {}, {}}},
      {"compiler",
       {{"angle", "eulerseq", "meshdir", "assetdir", "inertiafromgeom", "autolimits", "coordinate"},
        {"texturedir", "discardvisual", "strippath", "fusestatic", "convexhull", "usethread", "saveinertial",
         "fitaabb", "exactmeshinertia", "lengthrange"},
        {{"alignfree", "false"}, {"balanceinertia", "false"}, {"boundmass", "0"}, {"boundinertia", "0"},
         {"settotalmass", "-1"}}}},
      {"option",
       {{"timestep", "gravity"},
        {"integrator", "iterations", "ls_iterations", "solver", "tolerance", "ls_tolerance", "noslip_iterations",
         "noslip_tolerance", "mpr_iterations", "mpr_tolerance", "ccd_iterations", "ccd_tolerance", "jacobian",
         "cone", "apirate", "sdf_iterations", "sdf_initpoints", "actuatorgroupdisable"},
        {{"density", "0"}, {"viscosity", "0"}, {"impratio", "1"}, {"wind", "0 0 0"}, {"magnetic", "0 -0.5 0"},
         {"o_margin", "0"}}}},
      {"body", {with_pose({"name", "childclass"}), {"user"}, {{"mocap", "false"}, {"gravcomp", "0"}}}},
      {"geom",
       {with_pose({"name", "class", "type", "size", "fromto", "density", "mass", "friction", "contype",
                   "conaffinity", "rgba", "solref", "material", "mesh"}),
        {"group", "user", "hfield"},
        {{"condim", "3"}, {"margin", "0"}, {"gap", "0"}, {"priority", "0"}, {"solmix", "1"},
         {"shellinertia", "false"}, {"fluidshape", "none"}}}},
      {"joint",
       {{"name", "class", "type", "pos", "axis", "range", "limited", "armature", "damping", "stiffness", "ref"},
        {"group", "user"},
        {{"springref", "0"}, {"frictionloss", "0"}, {"margin", "0"}, {"actuatorfrclimited", "false"},
         {"actuatorgravcomp", "false"}}}},
      {"freejoint", {{"name"}, {"group"}, {{"align", "false"}}}},
      {"inertial", {with_pose({"mass", "diaginertia", "fullinertia"}), {}, {}}},
      {"site", {with_pose({"name", "class"}), {"type", "size", "rgba", "group", "material", "user", "fromto"}, {}}},
      {"camera",
       {with_pose({"name", "class", "fovy", "mode", "target"}),
        {"ipd", "resolution", "focal", "focalpixel", "principal", "principalpixel", "sensorsize", "orthographic",
         "user"},
        {}}},
      {"motor",
       {{"name", "class", "joint", "gear", "ctrlrange", "ctrllimited", "forcerange", "forcelimited"},
        {"group", "user"},
        {}}},
      {"position",
       {{"name", "class", "joint", "gear", "ctrlrange", "ctrllimited", "forcerange", "forcelimited", "kp", "kv"},
        {"group", "user"},
        {{"dampratio", "0"}, {"timeconst", "0"}, {"inheritrange", "0"}}}},
      {"mesh", {{"name", "class", "file", "scale", "vertex", "face"}, {"smoothnormal", "maxhullvert", "content_type"},
                {{"refpos", "0 0 0"}, {"refquat", "1 0 0 0"}}}},
      {"material", {{"name", "class", "rgba"}, {"texture", "texrepeat", "texuniform", "emission", "specular",
                                                "shininess", "reflectance", "metallic", "roughness"}, {}}},
  };
  return t;
}

struct PendingWarning {
  SourceLocation where;
  std::string message;
  int count = 0;
};

class Importer {
 public:
  Importer(const XMLDocument& doc, const std::string& file, const LoadOptions& opt)
      : doc_(doc), file_(file), opt_(opt) {
    doc_files_[&doc] = file;
    base_dir_ = xml::dirname(file);
  }

  ModelSpec run();

 private:
  // ---- locations and warnings ----
  std::string file_of(const XMLElement* e) const {
    auto it = doc_files_.find(e->GetDocument());
    return it == doc_files_.end() ? file_ : it->second;
  }
  SourceLocation loc(const XMLElement* e, const std::string& what) const {
    return xml::location(file_of(e), e, what);
  }
  SourceLocation loc(const XMLElement* e) const { return loc(e, describe(e)); }
  std::string describe(const XMLElement* e) const {
    std::string s = e->Name();
    const tinyxml2::XMLNode* p = e->Parent();
    if (p && p->ToElement() && !std::strcmp(p->ToElement()->Value(), "default")) {
      const char* c = p->ToElement()->Attribute("class");
      s = std::string("default '") + (c ? c : "main") + "' " + s;
      return s;
    }
    if (const char* n = e->Attribute("name")) return s + " '" + n + "'";
    return s;
  }
  // One aggregated warning per key; strict mode throws at the first.
  void warn_once(const std::string& key, const SourceLocation& where, const std::string& message) {
    if (opt_.strict) throw ModelError(where, message + " (strict mode)");
    auto it = pending_.find(key);
    if (it == pending_.end()) {
      pending_[key] = PendingWarning{where, message, 1};
      order_.push_back(key);
    } else {
      it->second.count++;
    }
  }
  void check_attributes(const XMLElement* e, const std::string& tag);

  // ---- structure ----
  std::vector<const XMLElement*> children(const XMLElement* e, int depth = 0);
  void read_compiler(const XMLElement* e);
  void read_option(const XMLElement* e);
  void read_defaults(const XMLElement* e, int parent, int depth);
  void read_assets(const XMLElement* e);
  void read_body(const XMLElement* e, int parent, int childclass, int depth);
  void read_world(const XMLElement* e);
  void read_actuators(const XMLElement* e);
  int element_class(const XMLElement* e, int childclass);

  // ---- elements ----
  const char* get(const XMLElement* e, const std::string& tag, int cls, const char* attr) const {
    return defaults_.lookup(e, tag, cls, attr);
  }
  std::vector<double> nums(const XMLElement* e, const std::string& tag, int cls, const char* attr, size_t lo,
                           size_t hi, const SourceLocation& where) const {
    return xml::parse_numbers(get(e, tag, cls, attr), attr, lo, hi, where);
  }
  Vec3 vec3(const XMLElement* e, const std::string& tag, int cls, const char* attr, const Vec3& def,
            const SourceLocation& where) const {
    if (!get(e, tag, cls, attr)) return def;
    auto v = nums(e, tag, cls, attr, 3, 3, where);
    return {v[0], v[1], v[2]};
  }
  double num(const XMLElement* e, const std::string& tag, int cls, const char* attr, double def,
             const SourceLocation& where) const {
    const char* v = get(e, tag, cls, attr);
    return v ? xml::parse_number(v, attr, where) : def;
  }
  double angle(double v) const { return degrees_ ? v * kPi / 180.0 : v; }
  Quat orientation(const XMLElement* e, const std::string& tag, int cls, const SourceLocation& where) const;
  GeomSpec read_geom(const XMLElement* e, int cls, int body);
  void read_joint(const XMLElement* e, int cls, int body, bool freejoint);
  void read_site(const XMLElement* e, int cls, int body);
  void read_camera(const XMLElement* e, int cls, int body);
  void read_inertial(const XMLElement* e, BodySpec* b);
  void read_actuator(const XMLElement* e, int cls);

  const XMLDocument& doc_;
  std::string file_, base_dir_;
  const LoadOptions& opt_;
  std::map<const XMLDocument*, std::string> doc_files_;
  std::vector<std::unique_ptr<XMLDocument>> includes_;
  std::map<std::string, PendingWarning> pending_;
  std::vector<std::string> order_;
  Defaults defaults_;
  ModelSpec spec_;

  bool degrees_ = true;
  std::string eulerseq_ = "xyz";
  std::string meshdir_;
  InertiaFromGeom inertia_from_geom_ = InertiaFromGeom::Auto;
  bool autolimits_ = true;
  std::map<std::string, std::array<float, 4>> materials_;
  std::map<std::string, int> mesh_index_;
};

void Importer::check_attributes(const XMLElement* e, const std::string& tag) {
  auto it = attr_tables().find(tag);
  if (it == attr_tables().end()) return;
  const AttrTable& t = it->second;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    std::string n = a->Name();
    if (t.supported.count(n) || t.harmless.count(n)) continue;
    auto nz = t.neutral.find(n);
    if (nz != t.neutral.end()) {
      // Numerically neutral values ("0", "0 0 0", "1") compare as numbers when possible.
      std::string v = a->Value();
      if (v == nz->second) continue;
      try {
        auto a1 = xml::parse_numbers(v.c_str(), n.c_str(), 1, 16, {});
        auto a2 = xml::parse_numbers(nz->second.c_str(), n.c_str(), 1, 16, {});
        if (a1 == a2) continue;
      } catch (const ModelError&) {
      }
      warn_once(tag + "@" + n, loc(e),
                "attribute '" + n + "=\"" + v + "\"' of <" + tag + "> is not supported and was ignored");
      continue;
    }
    warn_once(tag + "@" + n, loc(e), "attribute '" + n + "' of <" + tag + "> is not supported and was ignored");
  }
}

std::vector<const XMLElement*> Importer::children(const XMLElement* e, int depth) {
  std::vector<const XMLElement*> out;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), "include") != 0) {
      out.push_back(c);
      continue;
    }
    const char* f = c->Attribute("file");
    if (!f) throw ModelError(loc(c), "include without a 'file' attribute");
    if (depth > 16) throw ModelError(loc(c), "includes nested too deeply (more than 16 levels)");
    std::string path = xml::join_path(xml::dirname(file_of(c)), f);
    std::string text;
    try {
      text = xml::read_file(path);
    } catch (const ModelError& err) {
      throw ModelError(loc(c), "included file '" + path + "': " + err.message());
    }
    auto doc = xml::parse_document(text, path);
    const XMLElement* root = doc->RootElement();
    if (std::strcmp(root->Name(), "mujoco") != 0)
      throw ModelError(xml::location(path, root, root->Name()), "included file must have a <mujoco> root element");
    doc_files_[doc.get()] = path;
    includes_.push_back(std::move(doc));
    for (const XMLElement* ic : children(root, depth + 1)) out.push_back(ic);
  }
  return out;
}

void Importer::read_compiler(const XMLElement* e) {
  check_attributes(e, "compiler");
  SourceLocation w = loc(e, "compiler");
  if (const char* a = e->Attribute("angle")) {
    if (!std::strcmp(a, "degree")) degrees_ = true;
    else if (!std::strcmp(a, "radian")) degrees_ = false;
    else throw ModelError(w, std::string("attribute 'angle': expected degree or radian, got '") + a + "'");
  }
  if (const char* s = e->Attribute("eulerseq")) {
    std::string q = s;
    if (q.size() != 3 || q.find_first_not_of("xyzXYZ") != std::string::npos)
      throw ModelError(w, "attribute 'eulerseq': expected 3 letters from xyzXYZ, got '" + q + "'");
    eulerseq_ = q;
  }
  if (const char* d = e->Attribute("assetdir")) meshdir_ = d;
  if (const char* d = e->Attribute("meshdir")) meshdir_ = d;
  if (const char* a = e->Attribute("inertiafromgeom")) {
    std::string s = a;
    if (s == "true") inertia_from_geom_ = InertiaFromGeom::True;
    else if (s == "false") inertia_from_geom_ = InertiaFromGeom::False;
    else if (s == "auto") inertia_from_geom_ = InertiaFromGeom::Auto;
    else throw ModelError(w, "attribute 'inertiafromgeom': expected true, false or auto, got '" + s + "'");
  }
  if (const char* a = e->Attribute("autolimits")) autolimits_ = xml::parse_bool(a, "autolimits", w);
  if (const char* c = e->Attribute("coordinate")) {
    if (std::strcmp(c, "local") != 0)
      throw ModelError(w, std::string("coordinate='") + c + "' is not supported (only local coordinates)");
  }
}

void Importer::read_option(const XMLElement* e) {
  check_attributes(e, "option");
  SourceLocation w = loc(e, "option");
  spec_.option.where = w;
  if (const char* t = e->Attribute("timestep")) spec_.option.timestep = xml::parse_number(t, "timestep", w);
  if (const char* g = e->Attribute("gravity")) {
    auto v = xml::parse_numbers(g, "gravity", 3, 3, w);
    spec_.option.gravity = {v[0], v[1], v[2]};
  }
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!std::strcmp(c->Name(), "flag")) {
      for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a; a = a->Next()) {
        std::string n = a->Name(), v = a->Value();
        static const std::set<std::string> kPhysicsOn{"constraint", "equality", "frictionloss", "limit",
                                                      "contact",    "passive",  "gravity",      "actuation",
                                                      "filterparent", "clampctrl"};
        bool matters = (kPhysicsOn.count(n) && v == "disable") || (n == "override" && v == "enable");
        if (!matters) continue;
        warn_once("flag@" + n, loc(c, "option/flag"),
                  "option flag '" + n + "=\"" + v + "\"' is not supported and was ignored");
      }
    }
  }
}

void Importer::read_defaults(const XMLElement* e, int parent, int depth) {
  if (depth > 100) throw ModelError(loc(e, "default"), "default classes nested too deeply");
  int idx = 0;
  if (parent >= 0) {
    const char* name = e->Attribute("class");
    if (!name) throw ModelError(loc(e, "default"), "nested <default> without a 'class' attribute");
    idx = defaults_.add(name, parent, e->GetLineNum());
    if (idx < 0) throw ModelError(loc(e, std::string("default '") + name + "'"), "duplicate default class name");
  } else if (const char* name = e->Attribute("class")) {
    if (std::strcmp(name, "main") != 0) {
      // A top-level default with its own class name: treat as a child of main.
      idx = defaults_.add(name, 0, e->GetLineNum());
      if (idx < 0) throw ModelError(loc(e, std::string("default '") + name + "'"), "duplicate default class name");
    }
  }
  for (const XMLElement* c : children(e)) {
    std::string tag = c->Name();
    if (tag == "default") {
      read_defaults(c, idx, depth + 1);
      continue;
    }
    check_attributes(c, tag);
    defaults_.at(idx).elements[Defaults::kind_key(tag)].push_back(c);
  }
}

int Importer::element_class(const XMLElement* e, int childclass) {
  if (const char* c = e->Attribute("class")) {
    int i = defaults_.find(c);
    if (i < 0) throw ModelError(loc(e), std::string("unknown default class '") + c + "'");
    return i;
  }
  return childclass;
}

void Importer::read_assets(const XMLElement* e) {
  for (const XMLElement* c : children(e)) {
    std::string tag = c->Name();
    if (tag == "material") {
      check_attributes(c, tag);
      int cls = element_class(c, 0);
      const char* n = c->Attribute("name");
      SourceLocation w = loc(c);
      if (n && get(c, "material", cls, "rgba")) {
        auto v = nums(c, "material", cls, "rgba", 4, 4, w);
        materials_[n] = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
      }
    } else if (tag == "mesh") {
      check_attributes(c, tag);
      int cls = element_class(c, 0);
      SourceLocation w = loc(c);
      const char* file = c->Attribute("file");
      std::string name = c->Attribute("name") ? c->Attribute("name") : "";
      Vec3 scl = vec3(c, "mesh", cls, "scale", {1, 1, 1}, w);
      MeshData m;
      if (file) {
        if (name.empty()) {
          name = xml::basename(file);
          auto dot = name.find_last_of('.');
          if (dot != std::string::npos) name = name.substr(0, dot);
        }
        std::string dir = xml::join_path(xml::dirname(file_of(c)), meshdir_);
        std::string path = xml::join_path(dir, file);
        if (!xml::file_exists(path)) {
          for (const auto& sp : opt_.search_paths) {
            std::string cand = xml::join_path(sp, file);
            if (xml::file_exists(cand)) { path = cand; break; }
          }
        }
        m = load_mesh(path, scl, w);
      } else if (c->Attribute("vertex")) {
        auto v = xml::parse_numbers(c->Attribute("vertex"), "vertex", 9, 1u << 30, w);
        if (v.size() % 3) throw ModelError(w, "attribute 'vertex': count is not a multiple of 3");
        auto f = xml::parse_numbers(c->Attribute("face") ? c->Attribute("face") : "", "face", 3, 1u << 30, w);
        if (f.size() % 3) throw ModelError(w, "attribute 'face': count is not a multiple of 3");
        for (size_t i = 0; i < v.size(); ++i) m.vertices.push_back(float(v[i] * scl[i % 3]));
        for (double x : f) {
          if (x < 0 || x >= double(v.size() / 3)) throw ModelError(w, "attribute 'face': vertex index out of range");
          m.indices.push_back(unsigned(x));
        }
        m.name = name;
        m.path = file_of(c);
      } else {
        throw ModelError(w, "mesh without 'file' (or 'vertex'/'face')");
      }
      if (name.empty()) throw ModelError(w, "mesh without a name");
      m.name = name;
      if (mesh_index_.count(name)) throw ModelError(w, "duplicate mesh name '" + name + "'");
      mesh_index_[name] = static_cast<int>(spec_.meshes.size());
      spec_.meshes.push_back(std::move(m));
    } else if (tag == "hfield" || tag == "skin") {
      warn_once("asset/" + tag, loc(c), "<" + tag + "> assets are not supported and were ignored");
    }
    // texture, model, ...: visual only
  }
}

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

void Importer::read_body(const XMLElement* e, int parent, int childclass, int depth) {
  if (depth > opt_.max_body_depth)
    throw ModelError(loc(e), "bodies nested deeper than " + std::to_string(opt_.max_body_depth) + " levels");
  check_attributes(e, "body");
  int bi = static_cast<int>(spec_.bodies.size());
  {
    BodySpec b;
    if (e->Attribute("name")) b.name = e->Attribute("name");
    b.parent = parent;
    b.where = loc(e, b.name.empty() ? "body #" + std::to_string(bi) : "body '" + b.name + "'");
    b.pos = vec3(e, "body", -1, "pos", {0, 0, 0}, b.where);
    b.quat = orientation(e, "body", -1, b.where);
    spec_.bodies.push_back(std::move(b));
  }
  if (const char* cc = e->Attribute("childclass")) {
    childclass = defaults_.find(cc);
    if (childclass < 0) throw ModelError(spec_.bodies[bi].where, std::string("unknown childclass '") + cc + "'");
  }
  const XMLElement* inertial = nullptr;
  std::vector<MassProps> parts;
  for (const XMLElement* c : children(e)) {
    std::string tag = c->Name();
    if (tag == "body") {
      read_body(c, bi, childclass, depth + 1);
    } else if (tag == "geom") {
      GeomSpec g = read_geom(c, element_class(c, childclass), bi);
      if (g.name == "\x01skip") continue;
      int gi = static_cast<int>(spec_.geoms.size());
      parts.push_back(geom_mass_props(g, g.mesh >= 0 ? &spec_.meshes[g.mesh] : nullptr));
      if (g.type == GeomType::Plane) parts.pop_back();
      spec_.geoms.push_back(std::move(g));
      spec_.bodies[bi].geoms.push_back(gi);
    } else if (tag == "joint") {
      read_joint(c, element_class(c, childclass), bi, false);
    } else if (tag == "freejoint") {
      read_joint(c, -1, bi, true);
    } else if (tag == "inertial") {
      if (inertial) throw ModelError(loc(c), "more than one <inertial> in a body");
      inertial = c;
    } else if (tag == "site") {
      read_site(c, element_class(c, childclass), bi);
    } else if (tag == "camera") {
      read_camera(c, element_class(c, childclass), bi);
    } else if (tag == "light") {
      // visual only
    } else {
      warn_once("body/" + tag, loc(c), "element <" + tag + "> inside a body is not supported and was ignored");
    }
  }
  BodySpec& b = spec_.bodies[bi];
  bool use_geoms = inertia_from_geom_ == InertiaFromGeom::True ||
                   (inertia_from_geom_ == InertiaFromGeom::Auto && !inertial);
  if (use_geoms) {
    store(combine(parts), &b);
  } else if (inertial) {
    int line = b.where.line;
    read_inertial(inertial, &b);
    b.where.line = line;
  }
}

void Importer::read_world(const XMLElement* e) {
  for (const XMLElement* c : children(e)) {
    std::string tag = c->Name();
    if (tag == "body") {
      read_body(c, -1, element_class(c, 0), 1);
    } else if (tag == "geom") {
      GeomSpec g = read_geom(c, element_class(c, 0), -1);
      if (g.name == "\x01skip") continue;
      spec_.world_geoms.push_back(static_cast<int>(spec_.geoms.size()));
      spec_.geoms.push_back(std::move(g));
    } else if (tag == "site") {
      read_site(c, element_class(c, 0), -1);
    } else if (tag == "camera") {
      read_camera(c, element_class(c, 0), -1);
    } else if (tag == "joint" || tag == "freejoint") {
      throw ModelError(loc(c), "joints cannot be attached to the world body");
    } else if (tag == "light") {
    } else {
      warn_once("worldbody/" + tag, loc(c), "element <" + tag + "> in worldbody is not supported and was ignored");
    }
  }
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

void Importer::read_actuators(const XMLElement* e) {
  for (const XMLElement* c : children(e)) read_actuator(c, element_class(c, 0));
}

ModelSpec Importer::run() {
  const XMLElement* root = doc_.RootElement();
  if (!root || std::strcmp(root->Name(), "mujoco") != 0)
    throw ModelError(xml::location(file_, root, root ? root->Name() : ""), "MJCF root element must be <mujoco>");
  check_attributes(root, "mujoco");
  spec_.source_file = file_;
  spec_.name = root->Attribute("model") ? root->Attribute("model") : xml::basename(file_);
  auto sections = children(root);
  // Order of processing: compiler, option, default, asset, worldbody, actuator, the rest.
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "compiler")) read_compiler(s);
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "option")) read_option(s);
  int ndefaults = 0;
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "default")) {
      if (ndefaults++ > 0 && !s->Attribute("class"))
        warn_once("default-multi", loc(s, "default"), "several top-level <default> sections; merged into 'main'");
      read_defaults(s, -1, 0);
    }
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "asset")) read_assets(s);
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "worldbody")) read_world(s);
  for (const XMLElement* s : sections)
    if (!std::strcmp(s->Name(), "actuator")) read_actuators(s);
  static const std::set<std::string> kHandled{"compiler", "option", "default", "asset", "worldbody", "actuator"};
  static const std::set<std::string> kHarmless{"visual", "statistic", "size", "sensor", "keyframe", "custom"};
  for (const XMLElement* s : sections) {
    std::string tag = s->Name();
    if (kHandled.count(tag) || kHarmless.count(tag)) continue;
    if (tag == "contact") {
      for (const XMLElement* c = s->FirstChildElement(); c; c = c->NextSiblingElement())
        warn_once(std::string("contact/") + c->Name(), loc(c),
                  std::string("contact <") + c->Name() + "> is not supported and was ignored");
      continue;
    }
    if ((tag == "tendon" || tag == "equality") && !s->FirstChildElement()) continue;
    warn_once("section/" + tag, loc(s, tag), "<" + tag + "> is not supported and was ignored");
  }
  for (const auto& k : order_) {
    const PendingWarning& p = pending_[k];
    std::string m = p.where.str() + ": " + p.message;
    if (p.count > 1) m += " (" + std::to_string(p.count) + " occurrences)";
    spec_.warnings.push_back(m);
  }
  validate(&spec_, opt_);
  return std::move(spec_);
}

}  // namespace

ModelSpec import_mjcf(const XMLDocument& doc, const std::string& file, const LoadOptions& options) {
  Importer imp(doc, file, options);
  return imp.run();
}

}  // namespace grove::model
