#include "engine/model/kinematics.h"

#include <cmath>
#include <stdexcept>

#include "engine/model/body_state.h"
#include "engine/model/spatial.h"

namespace grove::model {

namespace {
std::string joint_name(const ModelSpec& s, int j) {
  return s.joints[j].name.empty() ? "joint" + std::to_string(j) : s.joints[j].name;
}
}  // namespace

std::vector<DofInfo> dof_layout(const ModelSpec& spec) {
  std::vector<DofInfo> out;
  for (int j = 0; j < static_cast<int>(spec.joints.size()); ++j) {
    const JointSpec& jt = spec.joints[j];
    if (jt.type == JointType::Hinge || jt.type == JointType::Slide) {
      out.push_back({joint_name(spec, j), j, 0, jt.type, jt.limited, jt.range_lo, jt.range_hi});
    } else if (jt.type == JointType::Ball) {
      static const char* kSuffix[] = {"_x", "_y", "_z"};
      for (int c = 0; c < 3; ++c)
        out.push_back({joint_name(spec, j) + kSuffix[c], j, c, jt.type, jt.limited, -jt.range_hi, jt.range_hi});
    }
  }
  return out;
}

std::vector<std::string> dof_names(const ModelSpec& spec) {
  std::vector<std::string> n;
  for (auto& d : dof_layout(spec)) n.push_back(d.name);
  return n;
}

int dof_index(const ModelSpec& spec, const std::string& name) {
  auto l = dof_layout(spec);
  for (size_t i = 0; i < l.size(); ++i)
    if (l[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> default_dof_positions(const ModelSpec& spec) {
  std::vector<double> q;
  for (auto& d : dof_layout(spec)) q.push_back(d.type == JointType::Ball ? 0.0 : spec.joints[d.joint].ref);
  return q;
}

namespace {
std::vector<BodyPose> poses_impl(const ModelSpec& spec, const std::vector<double>& dofs, const Vec3* root_pos,
                                 const Quat* root_quat) {
  auto layout = dof_layout(spec);
  std::vector<double> q = dofs.empty() ? default_dof_positions(spec) : dofs;
  if (q.size() != layout.size())
    throw std::invalid_argument("forward_kinematics: expected " + std::to_string(layout.size()) +
                                " dof values, got " + std::to_string(q.size()));
  // First dof of every joint.
  std::vector<int> first(spec.joints.size(), -1);
  for (size_t i = layout.size(); i-- > 0;) first[layout[i].joint] = static_cast<int>(i);

  std::vector<BodyPose> out(spec.bodies.size());
  for (size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& bs = spec.bodies[b];
    Vec3 p;
    Quat r;
    if (b == 0 && root_pos) {
      p = *root_pos;
      r = qnormalized(*root_quat);
    } else if (bs.parent < 0) {
      p = bs.pos;
      r = qnormalized(bs.quat);
    } else {
      compose(out[bs.parent].pos, out[bs.parent].quat, bs.pos, qnormalized(bs.quat), &p, &r);
    }
    if (!(b == 0 && root_pos)) {
      for (int j : bs.joints) {
        const JointSpec& jt = spec.joints[j];
        int d = first[j];
        if (jt.type == JointType::Hinge || jt.type == JointType::Ball) {
          Quat loc;
          if (jt.type == JointType::Hinge) {
            loc = qaxisangle(jt.axis, q[d] - jt.ref);
          } else {
            loc = qmul(qmul(qaxisangle({1, 0, 0}, q[d]), qaxisangle({0, 1, 0}, q[d + 1])),
                       qaxisangle({0, 0, 1}, q[d + 2]));
          }
          Vec3 anchor = add(p, qrotate(r, jt.pos));
          r = qnormalized(qmul(r, loc));
          p = sub(anchor, qrotate(r, jt.pos));
        } else if (jt.type == JointType::Slide) {
          p = add(p, qrotate(r, scale(normalized(jt.axis), q[d] - jt.ref)));
        }
      }
    }
    out[b] = {p, r};
  }
  return out;
}

std::vector<float> to_states(const std::vector<BodyPose>& poses) {
  std::vector<float> s(poses.size() * kBodyStateWidth, 0.0f);
  for (size_t b = 0; b < poses.size(); ++b) {
    float* o = &s[body_index(b)];
    namespace bs = body_state;
    for (int k = 0; k < 3; ++k) o[bs::kPos + k] = float(poses[b].pos[k]);
    // Quat is w x y z; the body state stores x y z w.
    for (int k = 0; k < 3; ++k) o[bs::kQuat + k] = float(poses[b].quat[1 + k]);
    o[bs::kQuatW] = float(poses[b].quat[0]);
  }
  return s;
}
}  // namespace

std::vector<BodyPose> body_poses(const ModelSpec& spec, const std::vector<double>& dofs, const Vec3& root_pos,
                                 const Quat& root_quat) {
  return poses_impl(spec, dofs, &root_pos, &root_quat);
}
std::vector<BodyPose> body_poses(const ModelSpec& spec, const std::vector<double>& dofs) {
  return poses_impl(spec, dofs, nullptr, nullptr);
}
std::vector<float> forward_kinematics(const ModelSpec& spec, const std::vector<double>& dofs, const Vec3& root_pos,
                                      const Quat& root_quat) {
  return to_states(body_poses(spec, dofs, root_pos, root_quat));
}
std::vector<float> forward_kinematics(const ModelSpec& spec, const std::vector<double>& dofs) {
  return to_states(body_poses(spec, dofs));
}

namespace {
// z extent of each body's geoms: [0] collision geoms, [1] all of them.
void body_extents(const ModelSpec& spec, const std::vector<BodyPose>& poses, size_t b, ZExtent z[2]) {
    for (int gi : spec.bodies[b].geoms) {
      const GeomSpec& g = spec.geoms[gi];
      if (g.type == GeomType::Plane) continue;
      Vec3 c;
      Quat r;
      compose(poses[b].pos, poses[b].quat, g.pos, g.quat, &c, &r);
      Mat3 R = qtomat(r);
      // Row 2 of R: the world z component of each local axis.
      double a0 = std::fabs(R[6]), a1 = std::fabs(R[7]), a2 = std::fabs(R[8]);  // lint: not a body state
      double lo, hi;
      const Vec3& s = g.size;
      switch (g.type) {
        case GeomType::Sphere: lo = c[2] - s[0]; hi = c[2] + s[0]; break;
        case GeomType::Capsule: {
          double e = a2 * s[1] + s[0];
          lo = c[2] - e; hi = c[2] + e;
          break;
        }
        case GeomType::Cylinder: {
          double e = a2 * s[1] + s[0] * std::sqrt(std::fmax(0.0, 1.0 - a2 * a2));
          lo = c[2] - e; hi = c[2] + e;
          break;
        }
        case GeomType::Box: {
          double e = a0 * s[0] + a1 * s[1] + a2 * s[2];
          lo = c[2] - e; hi = c[2] + e;
          break;
        }
        case GeomType::Mesh: {
          lo = 1e300; hi = -1e300;
          if (g.mesh >= 0 && g.mesh < static_cast<int>(spec.meshes.size())) {
            const auto& v = spec.meshes[g.mesh].vertices;
            for (size_t i = 0; i + 2 < v.size(); i += 3) {
              double zz = c[2] + R[6] * v[i] + R[7] * v[i + 1] + R[8] * v[i + 2];  // lint: not a body state
              lo = std::fmin(lo, zz);
              hi = std::fmax(hi, zz);
            }
          }
          if (lo > hi) continue;
          break;
        }
        default: continue;
      }
      for (int k = 0; k < 2; ++k) {
        if (k == 0 && g.visual_only) continue;
        if (z[k].empty) { z[k].lo = lo; z[k].hi = hi; z[k].empty = false; }
        else { z[k].lo = std::fmin(z[k].lo, lo); z[k].hi = std::fmax(z[k].hi, hi); }
      }
    }
}
void merge(ZExtent& into, const ZExtent& e) {
  if (e.empty) return;
  if (into.empty) into = e;
  else { into.lo = std::fmin(into.lo, e.lo); into.hi = std::fmax(into.hi, e.hi); }
}
}  // namespace

ZExtent geom_z_extent(const ModelSpec& spec, const std::vector<BodyPose>& poses) {
  ZExtent z[2];  // [0] collision geoms, [1] all body geoms
  for (size_t b = 0; b < spec.bodies.size() && b < poses.size(); ++b) {
    ZExtent e[2];
    body_extents(spec, poses, b, e);
    merge(z[0], e[0]);
    merge(z[1], e[1]);
  }
  return z[0].empty ? z[1] : z[0];
}

std::vector<ZExtent> body_z_extents(const ModelSpec& spec, const std::vector<BodyPose>& poses) {
  std::vector<ZExtent> out(std::min(spec.bodies.size(), poses.size()));
  for (size_t b = 0; b < out.size(); ++b) {
    ZExtent e[2];
    body_extents(spec, poses, b, e);
    out[b] = e[0].empty ? e[1] : e[0];
  }
  return out;
}

double standing_height(const ModelSpec& spec) {
  ZExtent z = geom_z_extent(spec, body_poses(spec, {}));
  return z.empty ? 0.0 : z.hi - z.lo;
}

}  // namespace grove::model
