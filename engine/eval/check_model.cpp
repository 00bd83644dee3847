#include "engine/eval/check_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/model/body_state.h"
#include "engine/model/kinematics.h"
#include "engine/model/spatial.h"
#include "engine/reward/author/offline_vocabulary.h"

namespace grove::eval {

namespace {

using model::Quat;
using model::Vec3;

V3 to_v3(const Vec3& v) { return {v[0], v[1], v[2]}; }

void add_geom_probes(const model::ModelSpec& spec, const model::GeomSpec& g, std::vector<GroundProbe>& out) {
  auto at = [&](const Vec3& local_in_geom) { return to_v3(model::add(g.pos, model::qrotate(g.quat, local_in_geom))); };
  switch (g.type) {
    case model::GeomType::Sphere:
      out.push_back({at({0, 0, 0}), g.size[0]});
      break;
    case model::GeomType::Capsule:
    case model::GeomType::Cylinder:
      for (double s : {-1.0, 0.0, 1.0}) out.push_back({at({0, 0, s * g.size[1]}), g.size[0]});
      break;
    case model::GeomType::Box:
      for (int c = 0; c < 8; ++c)
        out.push_back({at({(c & 1 ? 1 : -1) * g.size[0], (c & 2 ? 1 : -1) * g.size[1], (c & 4 ? 1 : -1) * g.size[2]}), 0.0});
      break;
    case model::GeomType::Mesh: {
      if (g.mesh < 0 || g.mesh >= static_cast<int>(spec.meshes.size())) break;
      const auto& v = spec.meshes[size_t(g.mesh)].vertices;
      if (v.size() < 3) break;
      Vec3 lo{v[0], v[1], v[2]}, hi = lo;
      for (size_t i = 0; i + 2 < v.size(); i += 3)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(v[i + k])), hi[k] = std::max(hi[k], double(v[i + k]));
      for (int c = 0; c < 8; ++c) out.push_back({at({c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]}), 0.0});
      break;
    }
    case model::GeomType::Plane:
      break;
  }
}

}  // namespace

SkillCheckModel make_check_model(const model::ModelSpec& spec) {
  SkillCheckModel m;
  m.info = reward::reward_model_info(spec);
  for (int g : spec.world_geoms)
    if (spec.geoms[size_t(g)].type == model::GeomType::Plane) {
      m.floor_z = spec.geoms[size_t(g)].pos[2];
      break;
    }
  using reward::offline::resolve_part;
  m.pelvis = resolve_part(m.info, "pelvis");
  m.torso = resolve_part(m.info, "torso");
  m.head = resolve_part(m.info, "head");
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    std::string p = sides[s];
    m.hand[s] = resolve_part(m.info, p + "_hand");
    m.upper_arm[s] = resolve_part(m.info, p + "_upper_arm");
    m.lower_arm[s] = resolve_part(m.info, p + "_lower_arm");
    m.thigh[s] = resolve_part(m.info, p + "_thigh");
    m.shin[s] = resolve_part(m.info, p + "_shin");
    m.foot[s] = resolve_part(m.info, p + "_foot");
  }
  m.standing_height = model::standing_height(spec);
  m.total_mass = spec.total_mass();
  m.gravity = std::abs(spec.option.gravity[2]);
  if (m.head >= 0) {
    m.standing_head_z = m.info.rest_pos[size_t(m.head)][2] - m.floor_z;
    model::ZExtent z = model::geom_z_extent(spec, model::body_poses(spec, {}));
    double top = z.empty ? m.info.rest_pos[size_t(m.head)][2] : z.hi;
    m.head_top_offset = std::max(0.0, top - m.info.rest_pos[size_t(m.head)][2]);
  }
  if (m.pelvis >= 0) m.standing_pelvis_z = m.info.rest_pos[size_t(m.pelvis)][2] - m.floor_z;
  if (m.thigh[0] >= 0 && m.thigh[1] >= 0) {
    const auto& a = m.info.rest_pos[size_t(m.thigh[0])];
    const auto& b = m.info.rest_pos[size_t(m.thigh[1])];
    m.hip_width = std::hypot(a[0] - b[0], a[1] - b[1]);
  }
  m.probes.resize(spec.bodies.size());
  m.joints.resize(spec.bodies.size());
  for (size_t b = 0; b < spec.bodies.size(); ++b) {
    const model::BodySpec& body = spec.bodies[b];
    bool any_collision = false;
    for (int g : body.geoms) any_collision = any_collision || !spec.geoms[size_t(g)].visual_only;
    for (int g : body.geoms)
      if (!any_collision || !spec.geoms[size_t(g)].visual_only) add_geom_probes(spec, spec.geoms[size_t(g)], m.probes[b]);
    BodyJoints& bj = m.joints[b];
    bj.parent = body.parent;
    bj.rest_rel = body.quat;
    for (int j : body.joints) {
      const model::JointSpec& js = spec.joints[size_t(j)];
      if (js.type == model::JointType::Hinge) {
        bj.dofs.push_back({js.name, to_v3(model::normalized(js.axis)), js.ref, js.limited, js.range_lo, js.range_hi});
      } else if (js.type == model::JointType::Ball) {
        const char* ax[3] = {"_x", "_y", "_z"};
        for (int k = 0; k < 3; ++k) {
          V3 a{0, 0, 0};
          a[size_t(k)] = 1.0;
          bj.dofs.push_back({js.name + ax[k], a, 0.0, js.limited, js.range_lo, js.range_hi});
        }
      } else if (js.type == model::JointType::Slide) {
        bj.has_slide = true;
      }
    }
  }
  return m;
}

V3 FrameReader::pos(int f, int b) const {
  const model::BodyStateView v(t_.states + model::frame_offset(static_cast<size_t>(f), static_cast<size_t>(t_.bodies)), t_.bodies);
  return {v.pos(b, 0), v.pos(b, 1), v.pos(b, 2) - m_.floor_z};
}

model::Quat FrameReader::quat(int f, int b) const {
  const model::BodyStateView v(t_.states + model::frame_offset(static_cast<size_t>(f), static_cast<size_t>(t_.bodies)), t_.bodies);
  return model::qnormalized({v.quat(b, 3), v.quat(b, 0), v.quat(b, 1), v.quat(b, 2)});  // w x y z
}

V3 FrameReader::point(int f, int b, const V3& local) const {
  V3 p = pos(f, b);
  model::Vec3 r = model::qrotate(quat(f, b), {local[0], local[1], local[2]});
  return {p[0] + r[0], p[1] + r[1], p[2] + r[2]};
}

double FrameReader::lowest(int f, int b) const {
  double lo = std::numeric_limits<double>::infinity();
  for (const GroundProbe& p : m_.probes[size_t(b)]) lo = std::min(lo, point(f, b, p.local)[2] - p.radius);
  return lo;
}

V3 FrameReader::crown(int f) const { return point(f, m_.head, {0, 0, m_.head_top_offset}); }

V3 FrameReader::mouth(int f) const {
  // The front of the largest head probe sphere, a little below its centre.
  const GroundProbe* best = nullptr;
  for (const GroundProbe& p : m_.probes[size_t(m_.head)])
    if (!best || p.radius > best->radius) best = &p;
  if (!best || best->radius <= 0) return point(f, m_.head, {0.1, 0, 0.6 * m_.head_top_offset});
  return point(f, m_.head, {best->local[0] + best->radius, best->local[1], best->local[2] - 0.3 * best->radius});
}

double FrameReader::heading(int f) const {
  int b = m_.pelvis >= 0 ? m_.pelvis : 0;
  model::Vec3 x = model::qrotate(quat(f, b), {1, 0, 0});
  if (std::hypot(x[0], x[1]) < 0.3) {
    // Pitched far (lying face up or down): the body's local z projected gives the heading.
    model::Vec3 z = model::qrotate(quat(f, b), {0, 0, 1});
    // Pitched forward (local x down): local z points ahead; pitched back: behind.
    return x[2] < 0 ? std::atan2(z[1], z[0]) : std::atan2(-z[1], -z[0]);
  }
  return std::atan2(x[1], x[0]);
}

V3 FrameReader::to_heading(int f, const V3& w) const {
  double h = heading(f), c = std::cos(h), s = std::sin(h);
  return {c * w[0] + s * w[1], -s * w[0] + c * w[1], w[2]};
}

V3 FrameReader::rel(int f, int b, int ref) const {
  V3 a = pos(f, b), r = pos(f, ref);
  return to_heading(f, {a[0] - r[0], a[1] - r[1], a[2] - r[2]});
}

V3 FrameReader::velocity(int f, int b) const {
  if (t_.frames < 2) return {0, 0, 0};
  int a = std::max(0, f - 1), c = std::min(t_.frames - 1, f + 1);
  if (a == c) return {0, 0, 0};
  V3 p0 = pos(a, b), p1 = pos(c, b);
  double d = (c - a) * t_.dt;
  return {(p1[0] - p0[0]) / d, (p1[1] - p0[1]) / d, (p1[2] - p0[2]) / d};
}

}  // namespace grove::eval
