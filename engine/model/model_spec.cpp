#include "engine/model/model_spec.h"

namespace grove::model {

std::string SourceLocation::str() const {
  std::string s = file;
  if (line > 0) s += (s.empty() ? "line " : ":") + std::to_string(line);
  if (!element.empty()) s += (s.empty() ? "" : ": ") + element;
  return s;
}

const char* to_string(GeomType t) {
  switch (t) {
    case GeomType::Sphere: return "sphere";
    case GeomType::Capsule: return "capsule";
    case GeomType::Cylinder: return "cylinder";
    case GeomType::Box: return "box";
    case GeomType::Plane: return "plane";
    case GeomType::Mesh: return "mesh";
  }
  return "?";
}

const char* to_string(JointType t) {
  switch (t) {
    case JointType::Hinge: return "hinge";
    case JointType::Slide: return "slide";
    case JointType::Ball: return "ball";
    case JointType::Free: return "free";
    case JointType::Fixed: return "fixed";
  }
  return "?";
}

namespace {
template <class V>
int index_by_name(const V& v, const std::string& name) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int ModelSpec::body_index(const std::string& n) const { return index_by_name(bodies, n); }
int ModelSpec::joint_index(const std::string& n) const { return index_by_name(joints, n); }
int ModelSpec::actuator_index(const std::string& n) const { return index_by_name(actuators, n); }
int ModelSpec::camera_index(const std::string& n) const { return index_by_name(cameras, n); }

int ModelSpec::dof_count() const {
  int n = 0;
  for (const auto& j : joints) {
    switch (j.type) {
      case JointType::Hinge:
      case JointType::Slide: n += 1; break;
      case JointType::Ball: n += 3; break;
      case JointType::Free: n += 6; break;
      case JointType::Fixed: break;
    }
  }
  return n;
}

double ModelSpec::total_mass() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

}  // namespace grove::model
