#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace grove::render {

namespace {
constexpr float kPi = 3.14159265358979f;
float rad(float d) { return d * kPi / 180.0f; }
}  // namespace

Mat4f CameraPose::view() const {
  Vec3f f = (target - eye).normalized();
  Vec3f u0 = up.normalized();
  if (std::abs(f.dot(u0)) > 0.999f) u0 = std::abs(f.z()) < 0.9f ? Vec3f(0, 0, 1) : Vec3f(0, 1, 0);
  Vec3f s = f.cross(u0).normalized();
  Vec3f u = s.cross(f);
  Mat4f m = Mat4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4f CameraPose::projection(float aspect, float n, float f) const {
  float t = 1.0f / std::tan(rad(fovy_deg) * 0.5f);
  Mat4f p = Mat4f::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p;
}

CameraPose OrbitCamera::pose() const {
  CameraPose c;
  float y = rad(yaw_deg), p = rad(pitch_deg);
  Vec3f dir(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
  c.eye = target + distance * dir;
  c.target = target;
  c.up = Vec3f(0, 0, 1);
  c.fovy_deg = fovy_deg;
  return c;
}

OrbitCamera framing_orbit(const Scene& scene, float yaw_deg, float pitch_deg, float fovy_deg, float aspect) {
  OrbitCamera o;
  o.yaw_deg = yaw_deg;
  o.pitch_deg = pitch_deg;
  o.fovy_deg = fovy_deg;
  o.target = scene.center();
  float r = std::max(scene.radius(), 0.25f);
  // The narrower of the two fields holds the bounding sphere.
  const float half_v = rad(fovy_deg) * 0.5f;
  const float half_h = std::atan(std::tan(half_v) * std::max(0.05f, aspect));
  o.distance = 1.08f * r / std::sin(std::min(half_v, half_h));
  return o;
}

namespace {

// Bounding spheres (world centre, radius) of the body geoms; meshes add the scene's box corners.
std::vector<std::pair<Vec3f, float>> body_spheres(const Scene& scene) {
  std::vector<std::pair<Vec3f, float>> out;
  bool mesh = false;
  for (const auto& it : scene.items) {
    if (it.body < 0) continue;
    const Vec3f c = it.transform.block<3, 1>(0, 3);
    switch (it.type) {
      case model::GeomType::Sphere: out.push_back({c, it.size[0]}); break;
      case model::GeomType::Capsule: out.push_back({c, it.size[0] + it.size[1]}); break;
      case model::GeomType::Cylinder: out.push_back({c, std::hypot(it.size[0], it.size[1])}); break;
      case model::GeomType::Box: out.push_back({c, it.size.norm()}); break;
      default: mesh = true;
    }
  }
  if (mesh || out.empty())
    for (int k = 0; k < 8; ++k)
      out.push_back({Vec3f(k & 1 ? scene.bounds_max.x() : scene.bounds_min.x(),
                           k & 2 ? scene.bounds_max.y() : scene.bounds_min.y(),
                           k & 4 ? scene.bounds_max.z() : scene.bounds_min.z()),
                     0.0f});
  return out;
}

}  // namespace

float fit_distance(const Scene& scene, const Vec3f& target, float yaw_deg, float pitch_deg, float fovy_deg,
                   float aspect, float margin) {
  const float y = rad(yaw_deg), p = rad(pitch_deg);
  const Vec3f dir(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
  const Vec3f f = -dir;
  Vec3f up(0, 0, 1);
  Vec3f s = f.cross(up).normalized();
  Vec3f u = s.cross(f);
  const float shrink = std::clamp(1.0f - 2.0f * margin, 0.1f, 1.0f);
  const float ky = std::tan(rad(fovy_deg) * 0.5f) * shrink;
  const float kx = std::tan(rad(fovy_deg) * 0.5f) * std::max(0.05f, aspect) * shrink;
  float d = 0.0f;
  // A sphere stays inside the frustum plane x = k z when (k z - |x|) / sqrt(1 + k^2) >= r,
  // where z = d - q.dir is its depth: solve for d.
  for (const auto& [c, r] : body_spheres(scene)) {
    const Vec3f q = c - target;
    const float along = q.dot(dir);
    d = std::max(d, along + (std::abs(q.dot(s)) + r * std::sqrt(1 + kx * kx)) / kx);
    d = std::max(d, along + (std::abs(q.dot(u)) + r * std::sqrt(1 + ky * ky)) / ky);
  }
  return d;
}

CameraPose track_camera(const Scene& scene, float aspect) {
  // The figure's size sets the usual distance, so motion reads as motion; a pose that would
  // leave the frame (raised arms, a kicking leg) pushes the camera back until it fits.
  OrbitCamera o;
  o.yaw_deg = -35.0f;
  o.pitch_deg = 12.0f;
  o.target = scene.root;
  o.target.z() = 0.5f * (scene.floor_z + scene.bounds_max.z());
  const float extent = std::max(scene.bounds_max.z() - scene.floor_z, 1.0f);
  const float usual = 1.4f * extent / (2.0f * std::tan(rad(o.fovy_deg) * 0.5f));
  o.distance = std::max(usual, fit_distance(scene, o.target, o.yaw_deg, o.pitch_deg, o.fovy_deg, aspect, 0.08f));
  return o.pose();
}

CameraPose ring_camera(const Scene& scene, int count, int view, float aspect) {
  if (count <= 0) count = 1;
  view = ((view % count) + count) % count;
  return framing_orbit(scene, 360.0f * float(view) / float(count), 12.0f, 45.0f, aspect).pose();
}

CameraPose model_camera(const model::ModelSpec& spec, const Scene& scene, int index) {
  const auto& cs = spec.cameras.at(index);
  Mat4f local = pose_matrix(Vec3f(float(cs.pos[0]), float(cs.pos[1]), float(cs.pos[2])), to_quatf(cs.quat));
  Mat4f world = local;
  if (cs.body >= 0 && cs.body < int(scene.bones.size())) {
    const Mat4f& b = scene.bones[cs.body].world;
    if (cs.track) {
      // Position follows the body, orientation stays as in the world-aligned defined pose.
      world = local;
      world.block<3, 1>(0, 3) += b.block<3, 1>(0, 3);
    } else {
      world = b * local;
    }
  }
  CameraPose c;
  c.eye = world.block<3, 1>(0, 3);
  Eigen::Matrix3f r = world.block<3, 3>(0, 0);
  c.target = c.eye - r.col(2);
  c.up = r.col(1);
  c.fovy_deg = float(cs.fovy_deg);
  return c;
}

std::vector<std::string> camera_names(const model::ModelSpec& spec) {
  std::vector<std::string> names{"free", "track", "ring:N"};
  // A model camera named like a built-in is shadowed by it (resolve_camera tries built-ins first).
  for (const auto& c : spec.cameras)
    if (!c.name.empty() && c.name != "free" && c.name != "track" && c.name.rfind("ring:", 0) != 0)
      names.push_back(c.name);
  return names;
}

int ring_count(const std::string& name) {
  if (name.rfind("ring:", 0) != 0) return 0;
  const std::string num = name.substr(5);
  int n = 0;
  bool ok = !num.empty() && num.size() <= 3;
  for (char ch : num) ok = ok && ch >= '0' && ch <= '9';
  if (ok) n = std::stoi(num);
  if (!ok || n < 1 || n > 360)
    throw UnknownCamera("bad ring camera '" + name + "': use ring:N with N from 1 to 360");
  return n;
}

CameraPose resolve_camera(const std::string& name, int view, const model::ModelSpec& spec,
                          const Scene& scene, float aspect) {
  if (name == "free") return framing_orbit(scene, -30.0f, 15.0f, 45.0f, aspect).pose();
  if (name == "track") return track_camera(scene, aspect);
  if (int n = ring_count(name)) return ring_camera(scene, n, view, aspect);
  for (size_t i = 0; i < spec.cameras.size(); ++i)
    if (spec.cameras[i].name == name) return model_camera(spec, scene, int(i));
  std::string valid;
  for (const auto& v : camera_names(spec)) valid += (valid.empty() ? "" : ", ") + v;
  throw UnknownCamera("unknown camera '" + name + "' for model '" + spec.name + "' (valid: " + valid + ")");
}

}  // namespace grove::render
