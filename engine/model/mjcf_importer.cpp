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
#include "engine/model/mjcf_importer_impl.h"
#include "engine/model/xml_util.h"

namespace grove::model {

namespace mjcf_detail {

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
    {
      // Nested includes chain: "b.xml:4 (in the file included at main.xml:3)".
      std::string site = file_of(c) + ":" + std::to_string(c->GetLineNum());
      auto outer = included_from_.find(c->GetDocument());
      if (outer != included_from_.end()) site += " (in the file included at " + outer->second + ")";
      included_from_[doc.get()] = site;
    }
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

}  // namespace mjcf_detail

ModelSpec import_mjcf(const tinyxml2::XMLDocument& doc, const std::string& file, const LoadOptions& options) {
  mjcf_detail::Importer imp(doc, file, options);
  return imp.run();
}

}  // namespace grove::model
