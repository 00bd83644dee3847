// MJCF default classes (internal to the MJCF importer): nested <default class=...>,
// lookup of an attribute on an element, then up its class chain to "main".
#pragma once

#include <map>
#include <string>
#include <vector>

#include <tinyxml2.h>

namespace grove::model::mjcf {

struct DefaultClass {
  std::string name;
  int parent = -1;
  // Per element kind ("geom", "joint", "site", "camera", "mesh", "actuator", ...):
  // the default elements declared directly in this class, in document order.
  std::map<std::string, std::vector<const tinyxml2::XMLElement*>> elements;
  int line = 0;
};

class Defaults {
 public:
  Defaults();  // holds "main" (index 0), empty
  int add(const std::string& name, int parent, int line);  // -1 if the name exists
  int find(const std::string& name) const;                 // -1 when absent
  DefaultClass& at(int i) { return classes_[i]; }
  const DefaultClass& at(int i) const { return classes_[i]; }
  size_t size() const { return classes_.size(); }
  // Actuator kinds share one default (MuJoCo semantics).
  static std::string kind_key(const std::string& tag);
  // The value of `attr` for an element of kind `tag` in class `cls`: the element's own
  // attribute, else the nearest class in the chain that sets it; nullptr when unset.
  const char* lookup(const tinyxml2::XMLElement* e, const std::string& tag, int cls, const char* attr) const;

 private:
  std::vector<DefaultClass> classes_;
};

}  // namespace grove::model::mjcf
