// Scene: what to draw, built from a ModelSpec and body states without touching OpenGL.
// The renderer turns it into pixels in either style; tests can inspect it directly.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/body_state.h"
#include "engine/model/model_spec.h"
#include "engine/sim/world.h"

namespace grove::render {

using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Mat4f = Eigen::Matrix4f;

// One geom placed in the world. Sizes follow MJCF (see model::GeomSpec).
struct DrawItem {
  model::GeomType type = model::GeomType::Sphere;
  Vec3f size = Vec3f::Zero();
  Mat4f transform = Mat4f::Identity();  // geom frame -> world
  Vec4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  int mesh = -1;   // index into Scene::meshes for Mesh geoms
  int body = -1;   // -1 for world geoms
};

// Body frames in the world: the skeleton pose the studio mannequin is skinned to.
struct Bone {
  std::string name;
  int parent = -1;
  Mat4f world = Mat4f::Identity();
};

struct Line {
  Vec3f a, b;
  Vec4f rgba;
};
struct Marker {
  Vec3f pos;
  float radius;
  Vec4f rgba;
};
// A solid arrow (a cylinder shaft and, with `tip`, a cone at `to`); without the tip, a thick line.
struct Arrow {
  Vec3f from, to;
  float radius;
  Vec4f rgba;
  bool tip = true;
};
// A convex polygon, filled (alpha blends).
struct Polygon {
  std::vector<Vec3f> points;
  Vec4f rgba;
};
// A text label drawn on top; anchored at a world point, or at a pixel when `screen` is set
// (x, y from the top-left corner of the image).
struct Label {
  std::string text;
  Vec3f world = Vec3f::Zero();
  bool screen = false;
  float x = 0, y = 0;
  Vec4f rgba{1, 1, 1, 1};
};

struct Overlays {
  std::vector<Polygon> polygons;  // drawn first (the support polygon lies on the floor)
  std::vector<Line> lines;
  std::vector<Arrow> arrows;
  std::vector<Marker> markers;
  std::vector<Label> labels;
  bool empty() const {
    return polygons.empty() && lines.empty() && arrows.empty() && markers.empty() && labels.empty();
  }
};

struct Scene {
  std::vector<DrawItem> items;       // body geoms and non-plane world geoms
  std::vector<Bone> bones;           // one per body, model order
  const std::vector<model::MeshData>* meshes = nullptr;  // the spec's meshes (not owned)
  bool has_floor = true;
  float floor_z = 0.0f;              // height of the model's plane, or 0 when it has none
  Vec3f bounds_min = Vec3f::Zero();  // of the body geoms
  Vec3f bounds_max = Vec3f::Zero();
  Vec3f root = Vec3f::Zero();        // root body (pelvis) position
  Vec3f com = Vec3f::Zero();         // centre of mass
  float mass = 0.0f;                 // of every body (kg)
  // The support polygon: convex hull (counter-clockwise, floor plane xy) of the contact points
  // on the floor, and whether the CoM's ground projection lies inside it (within 1 cm).
  // Filled only when SceneOptions::contact_points is given.
  std::vector<Eigen::Vector2f> support;
  bool com_supported = false;
  Overlays overlays;
  Vec3f center() const { return 0.5f * (bounds_min + bounds_max); }
  float radius() const { return 0.5f * (bounds_max - bounds_min).norm(); }
};

struct SceneOptions {
  bool skeleton = false;            // lines between body origins, joints as dots
  bool com = false;                 // centre-of-mass marker and its floor projection
  std::vector<uint8_t> contacts;    // per body; touching bodies get a red marker
  // The simulator's contact points of this state with their forces (sim::World::contact_points;
  // plain values, no ODE here). They feed the two overlays below and Scene::support.
  std::vector<sim::ContactPoint> contact_points;
  // A dot at every contact point and an arrow of the force on the body there, force_length
  // metres per body weight (m g): standing on eight points, each arrow is about an eighth.
  bool contact_forces = false;
  float force_length = 1.5f;
  // The support polygon on the floor (green when the CoM's ground projection, marked with a
  // ring, lies inside it; red outside).
  bool support_polygon = false;
  std::vector<Label> labels;
};

// Throws std::invalid_argument when body_states is not [spec.bodies x kBodyStateWidth] or not finite.
Scene build_scene(const model::ModelSpec& spec, const std::vector<float>& body_states,
                  const SceneOptions& options = {});

// Body states of the model's defined pose (every joint at zero, bodies where the file
// puts them; root where the file puts it). Used as the mannequin's bind pose.
std::vector<float> defined_pose_states(const model::ModelSpec& spec);

// Helpers shared by scene, camera and renderer.
Mat4f pose_matrix(const Vec3f& pos, const Eigen::Quaternionf& q);
Eigen::Quaternionf to_quatf(const model::Quat& wxyz);

}  // namespace grove::render
