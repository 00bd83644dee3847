#include "engine/model/mjcf_defaults.h"

namespace grove::model::mjcf {

Defaults::Defaults() { classes_.push_back(DefaultClass{"main", -1, {}, 0}); }

int Defaults::add(const std::string& name, int parent, int line) {
  if (find(name) >= 0) return -1;
  classes_.push_back(DefaultClass{name, parent, {}, line});
  return static_cast<int>(classes_.size()) - 1;
}

int Defaults::find(const std::string& name) const {
  for (size_t i = 0; i < classes_.size(); ++i)
    if (classes_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Defaults::kind_key(const std::string& tag) {
  static const char* kActuators[] = {"general", "motor", "position", "velocity", "intvelocity",
                                     "damper", "cylinder", "muscle", "adhesion"};
  for (const char* a : kActuators)
    if (tag == a) return "actuator";
  return tag;
}

const char* Defaults::lookup(const tinyxml2::XMLElement* e, const std::string& tag, int cls,
                             const char* attr) const {
  if (e) {
    if (const char* v = e->Attribute(attr)) return v;
  }
  std::string key = kind_key(tag);
  int guard = 0;
  for (int c = cls; c >= 0 && guard < 10000; c = classes_[c].parent, ++guard) {
    auto it = classes_[c].elements.find(key);
    if (it == classes_[c].elements.end()) continue;
    for (auto d = it->second.rbegin(); d != it->second.rend(); ++d)
      if (const char* v = (*d)->Attribute(attr)) return v;
  }
  return nullptr;
}

}  // namespace grove::model::mjcf
