#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/sim/world.h"
#include "render/support_polygon.h"

namespace grove::render {

Mat4f pose_matrix(const Vec3f& pos, const Eigen::Quaternionf& q) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = pos;
  return m;
}

Eigen::Quaternionf to_quatf(const model::Quat& q) {
  return Eigen::Quaternionf(float(q[0]), float(q[1]), float(q[2]), float(q[3]));
}

std::vector<float> defined_pose_states(const model::ModelSpec& spec) {
  const int n = int(spec.bodies.size());
  std::vector<float> out(size_t(n) * sim::kBodyStateWidth, 0.0f);
  std::vector<Eigen::Affine3d> world(n);
  for (int i = 0; i < n; ++i) {
    const auto& b = spec.bodies[i];
    Eigen::Affine3d local = Eigen::Translation3d(b.pos[0], b.pos[1], b.pos[2]) *
                            Eigen::Quaterniond(b.quat[0], b.quat[1], b.quat[2], b.quat[3]).normalized();
    world[i] = b.parent >= 0 ? world[b.parent] * local : local;
    Eigen::Quaterniond q(world[i].rotation());
    namespace bs = model::body_state;
    float* s = &out[model::body_index(size_t(i))];
    for (int k = 0; k < 3; ++k) s[bs::kPos + k] = float(world[i].translation()[k]);
    s[bs::kQuat] = float(q.x()), s[bs::kQuat + 1] = float(q.y()), s[bs::kQuat + 2] = float(q.z()), s[bs::kQuatW] = float(q.w());
  }
  return out;
}

namespace {

void grow(Vec3f& lo, Vec3f& hi, const Vec3f& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

// Conservative world bounds of one geom (its bounding sphere around the centre).
void grow_geom(Vec3f& lo, Vec3f& hi, const DrawItem& it, const model::ModelSpec& spec) {
  Vec3f c = it.transform.block<3, 1>(0, 3);
  float r = 0;
  switch (it.type) {
    case model::GeomType::Sphere: r = it.size[0]; break;
    case model::GeomType::Capsule: r = it.size[0] + it.size[1]; break;
    case model::GeomType::Cylinder: r = std::hypot(it.size[0], it.size[1]); break;
    case model::GeomType::Box: r = it.size.norm(); break;
    case model::GeomType::Mesh:
      if (it.mesh >= 0 && it.mesh < int(spec.meshes.size())) {
        const auto& v = spec.meshes[it.mesh].vertices;
        for (size_t k = 0; k + 2 < v.size(); k += 3) {
          Eigen::Vector4f p(v[k], v[k + 1], v[k + 2], 1.0f);
          grow(lo, hi, (it.transform * p).head<3>());
        }
      }
      return;
    case model::GeomType::Plane: return;
  }
  grow(lo, hi, c - Vec3f::Constant(r));
  grow(lo, hi, c + Vec3f::Constant(r));
}

}  // namespace

Scene build_scene(const model::ModelSpec& spec, const std::vector<float>& states,
                  const SceneOptions& opt) {
  const int n = int(spec.bodies.size());
  if (states.size() != size_t(n) * sim::kBodyStateWidth)
    throw std::invalid_argument("body states have " + std::to_string(states.size()) +
                                " values; model '" + spec.name + "' needs " + std::to_string(n) +
                                " bodies x " + std::to_string(sim::kBodyStateWidth) + " = " + std::to_string(n * sim::kBodyStateWidth));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 7; ++k)
      if (!std::isfinite(states[size_t(i) * sim::kBodyStateWidth + k]))
        throw std::invalid_argument("body state of '" + spec.bodies[i].name + "' is not finite");

  Scene scene;
  scene.meshes = &spec.meshes;
  scene.bones.resize(n);
  const float inf = std::numeric_limits<float>::infinity();
  Vec3f lo = Vec3f::Constant(inf), hi = Vec3f::Constant(-inf);
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const model::BodyStateView v(states.data(), n);
    Eigen::Quaternionf q(v.quat(i, 3), v.quat(i, 0), v.quat(i, 1), v.quat(i, 2));
    if (q.norm() < 1e-6f) q = Eigen::Quaternionf::Identity();
    Mat4f body = pose_matrix(Vec3f(v.pos(i, 0), v.pos(i, 1), v.pos(i, 2)), q);
    const auto& b = spec.bodies[i];
    scene.bones[i] = {b.name, b.parent, body};
    grow(lo, hi, body.block<3, 1>(0, 3));
    Eigen::Vector4f c(float(b.com[0]), float(b.com[1]), float(b.com[2]), 1.0f);
    com += b.mass * (body * c).head<3>().cast<double>();
    mass += b.mass;
    for (int g : b.geoms) {
      const auto& gs = spec.geoms[g];
      DrawItem it;
      it.type = gs.type;
      it.size = Vec3f(float(gs.size[0]), float(gs.size[1]), float(gs.size[2]));
      it.transform = body * pose_matrix(Vec3f(float(gs.pos[0]), float(gs.pos[1]), float(gs.pos[2])),
                                        to_quatf(gs.quat));
      it.rgba = Vec4f(gs.rgba[0], gs.rgba[1], gs.rgba[2], gs.rgba[3]);
      it.mesh = gs.mesh;
      it.body = i;
      if (it.type == model::GeomType::Plane) continue;  // planes on bodies: not drawn
      grow_geom(lo, hi, it, spec);
      scene.items.push_back(it);
    }
  }
  // World geoms: planes become the floor; anything else is drawn as is.
  scene.has_floor = true;
  bool plane_seen = false;
  for (int g : spec.world_geoms) {
    const auto& gs = spec.geoms[g];
    if (gs.type == model::GeomType::Plane) {
      if (!plane_seen) scene.floor_z = float(gs.pos[2]);
      plane_seen = true;
      continue;
    }
    DrawItem it;
    it.type = gs.type;
    it.size = Vec3f(float(gs.size[0]), float(gs.size[1]), float(gs.size[2]));
    it.transform = pose_matrix(Vec3f(float(gs.pos[0]), float(gs.pos[1]), float(gs.pos[2])),
                               to_quatf(gs.quat));
    it.rgba = Vec4f(gs.rgba[0], gs.rgba[1], gs.rgba[2], gs.rgba[3]);
    it.mesh = gs.mesh;
    scene.items.push_back(it);
  }
  if (n == 0 || !(lo.array() <= hi.array()).all()) lo = hi = Vec3f::Zero();
  scene.bounds_min = lo;
  scene.bounds_max = hi;
  if (n > 0) scene.root = scene.bones[0].world.block<3, 1>(0, 3);
  scene.com = mass > 0 ? Vec3f((com / mass).cast<float>()) : scene.center();
  scene.mass = float(mass);

  // The support polygon from the simulator's floor contacts (world contacts near floor height).
  if (!opt.contact_points.empty()) {
    std::vector<Eigen::Vector2f> floor_points;
    for (const auto& c : opt.contact_points)
      if (c.other < 0 && std::abs(float(c.pos[2]) - scene.floor_z) < 0.05f)
        floor_points.emplace_back(float(c.pos[0]), float(c.pos[1]));
    scene.support = convex_hull(floor_points);
    scene.com_supported = distance_outside(scene.support, scene.com.head<2>()) <= 0.01f;
  }

  // Overlays.
  if (opt.skeleton) {
    const Vec4f line_c(1.0f, 0.85f, 0.2f, 1.0f);
    for (int i = 0; i < n; ++i) {
      Vec3f p = scene.bones[i].world.block<3, 1>(0, 3);
      scene.overlays.markers.push_back({p, 0.02f, line_c});
      if (scene.bones[i].parent >= 0)
        scene.overlays.lines.push_back({scene.bones[scene.bones[i].parent].world.block<3, 1>(0, 3), p, line_c});
    }
  }
  for (int i = 0; i < n && i < int(opt.contacts.size()); ++i)
    if (opt.contacts[i])
      scene.overlays.markers.push_back(
          {scene.bones[i].world.block<3, 1>(0, 3), 0.035f, Vec4f(0.95f, 0.15f, 0.1f, 1.0f)});
  if (opt.com) {
    const Vec4f c(0.1f, 0.6f, 1.0f, 1.0f);
    scene.overlays.markers.push_back({scene.com, 0.04f, c});
    Vec3f ground(scene.com.x(), scene.com.y(), scene.floor_z);
    scene.overlays.lines.push_back({scene.com, ground, c});
    scene.overlays.markers.push_back({ground, 0.025f, c});
  }
  if (opt.contact_forces) {
    // Force arrows: force_length metres per body weight, from the contact point.
    const float weight = std::max(scene.mass * 9.81f, 1e-3f);
    const Vec4f dot_c(0.95f, 0.2f, 0.15f, 1.0f), arrow_c(1.0f, 0.55f, 0.1f, 1.0f);
    for (const auto& c : opt.contact_points) {
      const Vec3f p(float(c.pos[0]), float(c.pos[1]), float(c.pos[2]));
      const Vec3f f(float(c.force[0]), float(c.force[1]), float(c.force[2]));
      scene.overlays.markers.push_back({p, 0.012f, dot_c});
      const Vec3f d = f * (opt.force_length / weight);
      if (d.norm() > 0.01f) scene.overlays.arrows.push_back({p, p + d, 0.006f, arrow_c, true});
    }
  }
  if (opt.support_polygon && !opt.contact_points.empty()) {
    const float z = scene.floor_z + 0.004f;  // just above the floor
    const Vec4f edge = scene.com_supported ? Vec4f(0.2f, 0.85f, 0.35f, 1.0f) : Vec4f(0.95f, 0.25f, 0.2f, 1.0f);
    Polygon poly;
    for (const auto& q : scene.support) poly.points.emplace_back(q.x(), q.y(), z);
    if (poly.points.size() >= 3) {
      poly.rgba = Vec4f(edge.x(), edge.y(), edge.z(), 0.3f);
      scene.overlays.polygons.push_back(poly);
    }
    for (size_t i = 0; poly.points.size() >= 2 && i < poly.points.size(); ++i) {
      if (poly.points.size() == 2 && i == 1) break;
      scene.overlays.arrows.push_back({poly.points[i], poly.points[(i + 1) % poly.points.size()], 0.005f, edge, false});
    }
    // The CoM's ground projection: a ring marker (a flat disc and a dot) in the verdict's colour.
    const Vec3f g(scene.com.x(), scene.com.y(), z);
    scene.overlays.arrows.push_back({g, g + Vec3f(0, 0, 0.002f), 0.045f, edge, false});
    scene.overlays.markers.push_back({g, 0.02f, Vec4f(1, 1, 1, 1)});
  }
  scene.overlays.labels = opt.labels;
  return scene;
}

}  // namespace grove::render
