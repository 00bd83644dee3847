#include "engine/model/urdf_importer.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "engine/model/mass_properties.h"
#include "engine/model/mesh_loader.h"
#include "engine/model/spatial.h"
#include "engine/model/validate.h"
#include "engine/model/xml_util.h"

namespace grove::model {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

struct Link {
  std::string name;
  const XMLElement* e = nullptr;
  int parent_joint = -1;        // index into joints_
  std::vector<int> child_joints;
  int body = -1;
  // Pose of this link's frame in its body's frame: identity unless the link was lumped
  // into an ancestor's body through fixed joints.
  Vec3 off_pos{0, 0, 0};
  Quat off_quat = kIdentityQuat;
};

struct Joint {
  std::string name, type, parent, child;
  const XMLElement* e = nullptr;
};

class UrdfImporter {
 public:
  UrdfImporter(const XMLDocument& doc, const std::string& file, const LoadOptions& opt)
      : doc_(doc), file_(file), opt_(opt), dir_(xml::dirname(file)) {}
  ModelSpec run();

 private:
  SourceLocation loc(const XMLElement* e, const std::string& what) const { return xml::location(file_, e, what); }
  void warn(const SourceLocation& w, const std::string& m) { grove::model::warn(&spec_, w, m, opt_); }
  void origin(const XMLElement* parent, const SourceLocation& w, Vec3* pos, Quat* quat) const;
  std::string resolve_mesh(const std::string& filename, const SourceLocation& w) const;
  void add_geoms(const XMLElement* link_e, const Link& link, int body);
  // The link's <inertial> in its body frame (re-expressed through the link's offset), or
  // a zero mass when it has none.
  MassProps read_inertial(const XMLElement* link_e, const Link& link);
  void read_joint(const Joint& j, int body, const std::string& link_name);

  const XMLDocument& doc_;
  std::string file_;
  const LoadOptions& opt_;
  std::string dir_;
  ModelSpec spec_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::map<std::string, int> link_index_;
  std::map<std::string, std::array<float, 4>> materials_;
  std::map<std::string, int> mesh_cache_;
};

void UrdfImporter::origin(const XMLElement* parent, const SourceLocation& w, Vec3* pos, Quat* quat) const {
  *pos = {0, 0, 0};
  *quat = kIdentityQuat;
  const XMLElement* o = parent->FirstChildElement("origin");
  if (!o) return;
  SourceLocation ow = w;
  ow.line = o->GetLineNum();
  if (const char* xyz = o->Attribute("xyz")) {
    auto v = xml::parse_numbers(xyz, "xyz", 3, 3, ow);
    *pos = {v[0], v[1], v[2]};
  }
  if (const char* rpy = o->Attribute("rpy")) {
    auto v = xml::parse_numbers(rpy, "rpy", 3, 3, ow);
    *quat = qnormalized(qmul(qmul(qaxisangle({0, 0, 1}, v[2]), qaxisangle({0, 1, 0}, v[1])),
                             qaxisangle({1, 0, 0}, v[0])));
  }
}

std::string UrdfImporter::resolve_mesh(const std::string& filename, const SourceLocation& w) const {
  std::vector<std::string> cands;
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    std::string rest = f.substr(10);
    auto slash = rest.find('/');
    std::string pkg = slash == std::string::npos ? rest : rest.substr(0, slash);
    std::string path = slash == std::string::npos ? "" : rest.substr(slash + 1);
    cands.push_back(xml::join_path(xml::join_path(dir_, ".."), path));
    cands.push_back(xml::join_path(dir_, path));
    for (const auto& s : opt_.search_paths) {
      cands.push_back(xml::join_path(xml::join_path(s, pkg), path));
      cands.push_back(xml::join_path(s, path));
    }
  } else if (xml::is_absolute(f)) {
    cands.push_back(f);
  } else {
    cands.push_back(xml::join_path(dir_, f));
    for (const auto& s : opt_.search_paths) cands.push_back(xml::join_path(s, f));
  }
  for (const auto& c : cands)
    if (xml::file_exists(c)) return c;
  std::string tried;
  for (const auto& c : cands) tried += (tried.empty() ? "" : ", ") + c;
  throw ModelError(w, "mesh file '" + filename + "' not found (tried " + tried + ")");
}

void UrdfImporter::add_geoms(const XMLElement* link_e, const Link& link, int body) {
  for (const char* kind : {"collision", "visual"}) {
    bool visual = !std::strcmp(kind, "visual");
    int k = 0;
    for (const XMLElement* c = link_e->FirstChildElement(kind); c; c = c->NextSiblingElement(kind), ++k) {
      std::string what = "link '" + link.name + "' " + kind + (k ? " #" + std::to_string(k) : "");
      SourceLocation w = loc(c, what);
      GeomSpec g;
      g.where = w;
      if (c->Attribute("name")) g.name = c->Attribute("name");
      origin(c, w, &g.pos, &g.quat);
      compose(link.off_pos, link.off_quat, g.pos, g.quat, &g.pos, &g.quat);
      const XMLElement* geo = c->FirstChildElement("geometry");
      if (!geo) throw ModelError(w, std::string("<") + kind + "> without <geometry>");
      const XMLElement* shape = geo->FirstChildElement();
      if (!shape) throw ModelError(w, "empty <geometry>");
      SourceLocation sw = loc(shape, what + " " + shape->Name());
      std::string t = shape->Name();
      if (t == "box") {
        auto v = xml::parse_numbers(shape->Attribute("size"), "size", 3, 3, sw);
        g.type = GeomType::Box;
        g.size = {v[0] / 2, v[1] / 2, v[2] / 2};
      } else if (t == "cylinder") {
        g.type = GeomType::Cylinder;
        g.size = {xml::parse_number(shape->Attribute("radius"), "radius", sw),
                  xml::parse_number(shape->Attribute("length"), "length", sw) / 2, 0};
      } else if (t == "sphere") {
        g.type = GeomType::Sphere;
        g.size = {xml::parse_number(shape->Attribute("radius"), "radius", sw), 0, 0};
      } else if (t == "mesh") {
        const char* fn = shape->Attribute("filename");
        if (!fn || !*fn) throw ModelError(sw, "mesh without a 'filename'");
        Vec3 scl{1, 1, 1};
        if (const char* s = shape->Attribute("scale")) {
          auto v = xml::parse_numbers(s, "scale", 1, 3, sw);
          scl = v.size() == 1 ? Vec3{v[0], v[0], v[0]} : v.size() == 3 ? Vec3{v[0], v[1], v[2]} : scl;
          if (v.size() == 2) throw ModelError(sw, "attribute 'scale': expected 1 or 3 numbers");
        }
        std::string path = resolve_mesh(fn, sw);
        std::string key = path + "|" + std::to_string(scl[0]) + "," + std::to_string(scl[1]) + "," +
                          std::to_string(scl[2]);
        auto it = mesh_cache_.find(key);
        if (it == mesh_cache_.end()) {
          MeshData m = load_mesh(path, scl, sw);
          it = mesh_cache_.emplace(key, static_cast<int>(spec_.meshes.size())).first;
          spec_.meshes.push_back(std::move(m));
        }
        g.type = GeomType::Mesh;
        g.mesh = it->second;
        const auto& v = spec_.meshes[g.mesh].vertices;
        Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        for (size_t i = 0; i < v.size(); ++i) {
          lo[i % 3] = std::fmin(lo[i % 3], v[i]);
          hi[i % 3] = std::fmax(hi[i % 3], v[i]);
        }
        for (int a = 0; a < 3; ++a) g.size[a] = (hi[a] - lo[a]) / 2;
      } else {
        throw ModelError(sw, "unsupported URDF geometry <" + t + ">");
      }
      if (visual) {
        g.visual_only = true;
        g.contype = 0;
        g.conaffinity = 0;
        g.density = 0.0;
        if (const XMLElement* m = c->FirstChildElement("material")) {
          if (const XMLElement* col = m->FirstChildElement("color")) {
            auto v = xml::parse_numbers(col->Attribute("rgba"), "rgba", 4, 4, loc(col, what + " material"));
            g.rgba = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
          } else if (const char* n = m->Attribute("name")) {
            auto mi = materials_.find(n);
            if (mi != materials_.end()) g.rgba = mi->second;
          }
        }
      }
      int gi = static_cast<int>(spec_.geoms.size());
      spec_.geoms.push_back(std::move(g));
      spec_.bodies[body].geoms.push_back(gi);
    }
  }
}

MassProps UrdfImporter::read_inertial(const XMLElement* link_e, const Link& link) {
  const XMLElement* in = link_e->FirstChildElement("inertial");
  if (!in) return MassProps{};
  SourceLocation w = loc(in, "link '" + link.name + "' inertial");
  Vec3 pos;
  Quat q;
  origin(in, w, &pos, &q);
  const XMLElement* m = in->FirstChildElement("mass");
  if (!m) throw ModelError(w, "<inertial> without <mass>");
  double mass = xml::parse_number(m->Attribute("value"), "value", loc(m, "link '" + link.name + "' mass"));
  if (mass < 0) throw ModelError(loc(m, "link '" + link.name + "' mass"), "negative mass " + format_number(mass));
  const XMLElement* ie = in->FirstChildElement("inertia");
  if (!ie) throw ModelError(w, "<inertial> without <inertia>");
  SourceLocation iw = loc(ie, "link '" + link.name + "' inertia");
  auto val = [&](const char* a) {
    const char* v = ie->Attribute(a);
    return v ? xml::parse_number(v, a, iw) : 0.0;
  };
  Mat3 I{val("ixx"), val("ixy"), val("ixz"), val("ixy"), val("iyy"), val("iyz"), val("ixz"), val("iyz"), val("izz")};
  compose(link.off_pos, link.off_quat, pos, q, &pos, &q);
  return MassProps{mass, pos, rotate_inertia(I, q)};
}

void UrdfImporter::read_joint(const Joint& j, int body, const std::string& link_name) {
  SourceLocation w = loc(j.e, "joint '" + j.name + "'");
  BodySpec& b = spec_.bodies[body];
  origin(j.e, w, &b.pos, &b.quat);
  if (j.type == "fixed") return;
  if (j.type == "planar") {
    warn(w, "planar joints are not supported; the link is welded to its parent");
    return;
  }
  JointSpec js;
  js.name = j.name;
  js.where = w;
  if (j.type == "floating") {
    js.type = JointType::Free;
    if (b.parent != -1) throw ModelError(w, "a floating joint is only supported from the world (root link)");
    int ji = static_cast<int>(spec_.joints.size());
    spec_.joints.push_back(js);
    b.joints.push_back(ji);
    return;
  }
  if (j.type == "revolute" || j.type == "continuous") js.type = JointType::Hinge;
  else if (j.type == "prismatic") js.type = JointType::Slide;
  else throw ModelError(w, "unknown joint type '" + j.type + "'");
  js.axis = {1, 0, 0};
  if (const XMLElement* ax = j.e->FirstChildElement("axis")) {
    auto v = xml::parse_numbers(ax->Attribute("xyz"), "xyz", 3, 3, loc(ax, "joint '" + j.name + "' axis"));
    js.axis = {v[0], v[1], v[2]};
  }
  double effort = 0.0;
  const XMLElement* lim = j.e->FirstChildElement("limit");
  if (lim) {
    SourceLocation lw = loc(lim, "joint '" + j.name + "' limit");
    auto get = [&](const char* a, double def) {
      const char* v = lim->Attribute(a);
      return v ? xml::parse_number(v, a, lw) : def;
    };
    effort = get("effort", 0.0);
    if (effort < 0) throw ModelError(lw, "attribute 'effort': negative");
    (void)get("velocity", 0.0);
    if (j.type != "continuous") {
      js.limited = true;
      js.range_lo = get("lower", 0.0);
      js.range_hi = get("upper", 0.0);
      if (js.range_lo > js.range_hi)
        throw ModelError(lw, "joint range lower " + format_number(js.range_lo) + " is above upper " +
                                 format_number(js.range_hi));
    }
  } else if (j.type != "continuous") {
    throw ModelError(w, j.type + " joint requires a <limit> element");
  }
  if (const XMLElement* dyn = j.e->FirstChildElement("dynamics")) {
    SourceLocation dw = loc(dyn, "joint '" + j.name + "' dynamics");
    if (const char* d = dyn->Attribute("damping")) js.damping = xml::parse_number(d, "damping", dw);
    if (const char* f = dyn->Attribute("friction"))
      if (xml::parse_number(f, "friction", dw) != 0.0) warn(dw, "joint friction is not supported and was ignored");
  }
  if (const XMLElement* mm = j.e->FirstChildElement("mimic"))
    warn(loc(mm, "joint '" + j.name + "' mimic"), "<mimic> is not supported; the joint moves independently");
  int ji = static_cast<int>(spec_.joints.size());
  spec_.joints.push_back(js);
  b.joints.push_back(ji);
  if (effort > 0) {
    ActuatorSpec a;
    a.name = j.name;
    a.joint = ji;
    a.gear = 1.0;
    a.ctrl_lo = -effort;
    a.ctrl_hi = effort;
    a.force_limit = effort;
    a.kp = kUrdfKpPerEffort * effort;
    a.kd = kUrdfKdPerKp * a.kp;
    a.where = w;
    spec_.actuators.push_back(a);
  }
  (void)link_name;
}

ModelSpec UrdfImporter::run() {
  const XMLElement* root = doc_.RootElement();
  if (!root || std::strcmp(root->Name(), "robot") != 0)
    throw ModelError(xml::location(file_, root, ""), "URDF root element must be <robot>");
  spec_.source_file = file_;
  spec_.name = root->Attribute("name") ? root->Attribute("name") : xml::basename(file_);
  for (const XMLElement* m = root->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
    const char* n = m->Attribute("name");
    const XMLElement* c = m->FirstChildElement("color");
    if (n && c) {
      auto v = xml::parse_numbers(c->Attribute("rgba"), "rgba", 4, 4, loc(c, std::string("material '") + n + "'"));
      materials_[n] = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
    }
  }
  for (const XMLElement* l = root->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* n = l->Attribute("name");
    if (!n || !*n) throw ModelError(loc(l, "link"), "link without a name");
    if (link_index_.count(n)) throw ModelError(loc(l, std::string("link '") + n + "'"), std::string("duplicate link name '") + n + "'");
    link_index_[n] = static_cast<int>(links_.size());
    links_.push_back(Link{n, l, -1, {}, -1});
  }
  if (links_.empty()) throw ModelError(loc(root, "robot"), "URDF has no links");
  std::map<std::string, int> joint_names;
  for (const XMLElement* j = root->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    Joint jt;
    jt.e = j;
    jt.name = j->Attribute("name") ? j->Attribute("name") : "";
    SourceLocation w = loc(j, "joint '" + jt.name + "'");
    if (jt.name.empty()) throw ModelError(w, "joint without a name");
    if (joint_names.count(jt.name)) throw ModelError(w, "duplicate joint name '" + jt.name + "'");
    jt.type = j->Attribute("type") ? j->Attribute("type") : "";
    if (jt.type.empty()) throw ModelError(w, "joint without a 'type'");
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
    if (!p || !p->Attribute("link")) throw ModelError(w, "joint without <parent link=...>");
    if (!c || !c->Attribute("link")) throw ModelError(w, "joint without <child link=...>");
    jt.parent = p->Attribute("link");
    jt.child = c->Attribute("link");
    if (!link_index_.count(jt.parent)) throw ModelError(w, "parent link '" + jt.parent + "' does not exist (missing link)");
    if (!link_index_.count(jt.child)) throw ModelError(w, "child link '" + jt.child + "' does not exist (missing link)");
    if (jt.parent == jt.child) throw ModelError(w, "joint connects link '" + jt.parent + "' to itself (cycle)");
    int ci = link_index_[jt.child];
    int ji = static_cast<int>(joints_.size());
    if (links_[ci].parent_joint >= 0)
      throw ModelError(w, "link '" + jt.child + "' has two parent joints ('" + joints_[links_[ci].parent_joint].name +
                              "' and '" + jt.name + "'): the links form a loop, not a tree");
    links_[ci].parent_joint = ji;
    links_[link_index_[jt.parent]].child_joints.push_back(ji);
    joint_names[jt.name] = ji;
    joints_.push_back(jt);
  }
  std::vector<int> roots;
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].parent_joint < 0) roots.push_back(static_cast<int>(i));
  if (roots.empty())
    throw ModelError(loc(root, "robot"), "no root link: every link is a child (the joints form a cycle)");
  if (roots.size() > 1) {
    std::string names;
    for (int r : roots) names += (names.empty() ? "'" : ", '") + links_[r].name + "'";
    throw ModelError(loc(links_[roots[1]].e, "link '" + links_[roots[1]].name + "'"),
                     "more than one root link (" + names + "): every link but one needs a parent joint");
  }
  int root_link = roots[0];
  const Link& rl = links_[root_link];
  bool world_link = rl.name == "world" && !rl.e->FirstChildElement("inertial") &&
                    !rl.e->FirstChildElement("visual") && !rl.e->FirstChildElement("collision");
  // Depth-first, parents first, iteratively (a deep chain must not overflow the stack).
  struct Item { int link; int parent_body; int parent_link; int depth; };
  std::vector<Item> stack;
  if (world_link) {
    for (auto it = rl.child_joints.rbegin(); it != rl.child_joints.rend(); ++it)
      stack.push_back({link_index_[joints_[*it].child], -1, -1, 1});
  } else {
    stack.push_back({root_link, -1, -1, 1});
  }
  size_t visited = world_link ? 1 : 0;
  // Mass parts per body: a body lumps its own link and every link fixed to it.
  std::vector<std::vector<MassProps>> parts;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    Link& L = links_[it.link];
    if (L.body >= 0) throw ModelError(loc(L.e, "link '" + L.name + "'"), "link reached twice (cycle)");
    if (it.depth > opt_.max_body_depth)
      throw ModelError(loc(L.e, "link '" + L.name + "'"),
                       "links nested deeper than " + std::to_string(opt_.max_body_depth) + " levels");
    ++visited;
    const Joint* pj = L.parent_joint >= 0 ? &joints_[L.parent_joint] : nullptr;
    int bi;
    if (pj && pj->type == "fixed" && it.parent_body >= 0) {
      // Links joined by a fixed joint are one rigid body (as in MuJoCo and PyBullet): the link
      // is lumped into its parent's body, its frame kept as a site of that body.
      const Link& P = links_[it.parent_link];
      Vec3 jp;
      Quat jq;
      origin(pj->e, loc(pj->e, "joint '" + pj->name + "'"), &jp, &jq);
      compose(P.off_pos, P.off_quat, jp, jq, &L.off_pos, &L.off_quat);
      bi = it.parent_body;
      L.body = bi;
      spec_.sites.push_back(SiteSpec{L.name, bi, L.off_pos, L.off_quat});
    } else {
      bi = static_cast<int>(spec_.bodies.size());
      L.body = bi;
      BodySpec b;
      b.name = L.name;
      b.parent = it.parent_body;
      b.where = loc(L.e, "link '" + L.name + "'");
      spec_.bodies.push_back(b);
      parts.emplace_back();
      if (pj) {
        read_joint(*pj, bi, L.name);
        if (it.parent_link >= 0) {
          // The joint origin is given in the parent link's frame, which may be lumped.
          const Link& P = links_[it.parent_link];
          BodySpec& nb = spec_.bodies[bi];
          compose(P.off_pos, P.off_quat, nb.pos, nb.quat, &nb.pos, &nb.quat);
        }
      }
    }
    MassProps mp = read_inertial(L.e, L);
    if (mp.mass > 0 || L.e->FirstChildElement("inertial")) parts[bi].push_back(mp);
    add_geoms(L.e, L, bi);
    for (auto c = L.child_joints.rbegin(); c != L.child_joints.rend(); ++c)
      stack.push_back({link_index_[joints_[*c].child], bi, it.link, it.depth + 1});
  }
  // One link: its inertial as written; several: the sum about the combined centre of mass
  // (parallel axis theorem, in combine()).
  for (size_t b = 0; b < parts.size(); ++b) {
    if (parts[b].size() == 1) store(parts[b][0], &spec_.bodies[b]);
    else if (parts[b].size() > 1) store(combine(parts[b]), &spec_.bodies[b]);
  }
  if (visited != links_.size()) {
    for (const Link& L : links_)
      if (L.body < 0 && !(world_link && &L == &rl))
        throw ModelError(loc(L.e, "link '" + L.name + "'"), "link is part of a cycle (not reachable from the root link)");
  }
  if (opt_.urdf_floating_base && !spec_.bodies.empty() && spec_.bodies[0].joints.empty()) {
    JointSpec fj;
    fj.name = spec_.bodies[0].name + "_floating_base";
    fj.type = JointType::Free;
    fj.where = spec_.bodies[0].where;
    // First in joint order, like an MJCF free root.
    for (auto& b : spec_.bodies)
      for (int& j : b.joints) ++j;
    for (auto& a : spec_.actuators) ++a.joint;
    spec_.joints.insert(spec_.joints.begin(), fj);
    spec_.bodies[0].joints.insert(spec_.bodies[0].joints.begin(), 0);
  }
  // Joints come in body order already; actuators follow their joints.
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string t = e->Name();
    if (t == "link" || t == "joint" || t == "material" || t == "transmission" || t == "gazebo") continue;
    warn(loc(e, "<" + t + ">"), "element <" + t + "> is not supported and was ignored");
  }
  validate(&spec_, opt_);
  return std::move(spec_);
}

}  // namespace

ModelSpec import_urdf(const XMLDocument& doc, const std::string& file, const LoadOptions& options) {
  UrdfImporter imp(doc, file, options);
  return imp.run();
}

}  // namespace grove::model
