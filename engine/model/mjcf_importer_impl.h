// INTERNAL to engine/model: the MJCF importer's state and element readers, shared by
// mjcf_importer.cpp (document structure: compiler, option, defaults, assets, bodies,
// the run) and mjcf_elements.cpp (one element each: geom, joint, site, camera,
// inertial, actuator, orientations).
#pragma once

#include <array>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "engine/model/mjcf_defaults.h"
#include "engine/model/model_error.h"
#include "engine/model/model_loader.h"
#include "engine/model/xml_util.h"

namespace grove::model::mjcf_detail {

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

// The attribute tables of every element kind (mjcf_importer.cpp).
const std::map<std::string, AttrTable>& attr_tables();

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
  // Elements of an included file also name the <include> that brought them in.
  SourceLocation loc(const XMLElement* e, const std::string& what) const {
    return xml::location(file_of(e), e, what + included_from(e));
  }
  std::string included_from(const XMLElement* e) const {
    auto it = included_from_.find(e->GetDocument());
    return it == included_from_.end() ? std::string() : " (in the file included at " + it->second + ")";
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
  std::map<const XMLDocument*, std::string> included_from_;  // "main.xml:12" of the <include>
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

}  // namespace grove::model::mjcf_detail
