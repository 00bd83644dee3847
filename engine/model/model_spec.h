// ModelSpec: a character or robot as plain, validated, immutable data.
//
// Importers (MJCF, URDF) produce it; the simulator, renderer, reward prompt and
// learners read it. Conventions, fixed for the whole project:
//   - SI units, radians, z up.
//   - Quaternions in ModelSpec are (w, x, y, z) like MJCF and ODE. (Body *states*
//     exported by the World use x, y, z, w like the GROVE state_embeds.)
//   - Every pose (pos/quat) is relative to the parent body frame; geoms, joints,
//     sites and cameras are relative to their own body frame.
//   - Bodies are stored parents-first: parent < child for every body, body 0 is
//     the first body under the world (the root), parent == -1 means the world.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace grove::model {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z

inline constexpr Quat kIdentityQuat{1.0, 0.0, 0.0, 0.0};

// Where a value came from, so every later error can point back at the file.
struct SourceLocation {
  std::string file;
  int line = 0;          // 1-based; 0 when unknown
  std::string element;   // e.g. "body 'left_shin'" or "geom #3"
  std::string str() const;  // "file:line: element"
};

enum class GeomType { Sphere, Capsule, Cylinder, Box, Plane, Mesh };
enum class JointType { Hinge, Slide, Ball, Free, Fixed };

const char* to_string(GeomType t);
const char* to_string(JointType t);

// A triangle mesh, loaded by the importer (through assimp) and already scaled.
struct MeshData {
  std::string name;
  std::string path;                 // resolved file path it was loaded from
  std::vector<float> vertices;      // x y z per vertex, in the geom frame
  std::vector<unsigned> indices;    // 3 per triangle
};

struct GeomSpec {
  std::string name;  // may be empty
  GeomType type = GeomType::Sphere;
  // MJCF semantics: sphere {r}; capsule/cylinder {r, half_length} along local z;
  // box {half_x, half_y, half_z}; plane {half_x, half_y, grid} (infinite in sim).
  Vec3 size{0.0, 0.0, 0.0};
  Vec3 pos{0.0, 0.0, 0.0};
  Quat quat = kIdentityQuat;
  int mesh = -1;                    // index into ModelSpec::meshes for Mesh geoms
  Vec3 friction{1.0, 0.005, 0.0001};  // sliding, torsional, rolling (MJCF order)
  double solref_timeconst = 0.02;   // contact softness (MJCF solref[0])
  double solref_dampratio = 1.0;    // MJCF solref[1]
  int contype = 1;
  int conaffinity = 1;
  double density = 1000.0;          // used when mass < 0
  double mass = -1.0;               // explicit mass, or < 0 to use density
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
  bool visual_only = false;         // URDF <visual> without collision
  SourceLocation where;
};

struct JointSpec {
  std::string name;
  JointType type = JointType::Hinge;
  Vec3 pos{0.0, 0.0, 0.0};   // anchor in the body frame
  Vec3 axis{0.0, 0.0, 1.0};  // unit length after validation (hinge, slide)
  bool limited = false;
  double range_lo = 0.0;     // radians (hinge) or metres (slide)
  double range_hi = 0.0;
  double armature = 0.0;
  double damping = 0.0;
  double stiffness = 0.0;
  double ref = 0.0;          // the joint value of the model's defined pose
  SourceLocation where;
};

struct BodySpec {
  std::string name;
  int parent = -1;                 // index into ModelSpec::bodies, -1 = world
  Vec3 pos{0.0, 0.0, 0.0};         // relative to the parent frame
  Quat quat = kIdentityQuat;
  // Inertial properties in the body frame. The importer fills these from
  // <inertial> or from the geoms (MJCF inertiafromgeom behaviour).
  double mass = 0.0;
  Vec3 com{0.0, 0.0, 0.0};
  std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};  // about com: Ixx Iyy Izz Ixy Ixz Iyz
  std::vector<int> geoms;          // indices into ModelSpec::geoms
  std::vector<int> joints;         // indices into ModelSpec::joints (to the parent)
  SourceLocation where;
};

// One actuated degree of freedom. The World applies either a torque
// (ctrl * gear, clamped) or a PD servo tau = kp (q* - q) - kd qd, clamped
// to force_limit (seed 002 eq. 8).
struct ActuatorSpec {
  std::string name;
  int joint = -1;               // index into ModelSpec::joints (hinge or slide)
  double gear = 1.0;
  double ctrl_lo = -1.0;        // control range
  double ctrl_hi = 1.0;
  double force_limit = 0.0;     // |tau| bound; 0 = gear * max|ctrl|
  double kp = 0.0;              // PD gains for position targets
  double kd = 0.0;
  SourceLocation where;
};

struct SiteSpec {
  std::string name;
  int body = -1;
  Vec3 pos{0.0, 0.0, 0.0};
  Quat quat = kIdentityQuat;
};

struct CameraSpec {
  std::string name;
  int body = -1;                // -1 = fixed in the world
  Vec3 pos{0.0, 0.0, 0.0};
  Quat quat = kIdentityQuat;    // MJCF camera frame: looks along -z, y up
  double fovy_deg = 45.0;
  bool track = false;           // MJCF mode="track"/"trackcom": follows its body's position
};

struct OptionSpec {
  double timestep = 0.002;
  Vec3 gravity{0.0, 0.0, -9.81};
  SourceLocation where;             // the <option> element, when there is one
};

struct ModelSpec {
  std::string name;
  std::string source_file;
  OptionSpec option;
  std::vector<BodySpec> bodies;        // parents first
  std::vector<GeomSpec> geoms;         // world geoms have no body: see world_geoms
  std::vector<int> world_geoms;        // geoms attached to the world (floor, ...)
  std::vector<JointSpec> joints;
  std::vector<ActuatorSpec> actuators;
  std::vector<SiteSpec> sites;
  std::vector<CameraSpec> cameras;
  std::vector<MeshData> meshes;
  std::vector<std::string> warnings;   // unsupported features, each with its location

  int body_index(const std::string& name) const;      // -1 when absent
  int joint_index(const std::string& name) const;
  int actuator_index(const std::string& name) const;
  int camera_index(const std::string& name) const;
  int dof_count() const;  // number of velocity DoF over all joints (free 6, ball 3)
  double total_mass() const;
};

}  // namespace grove::model
