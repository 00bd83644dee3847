#include "render/mannequin_builder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace grove::render {

namespace {

using Mat3f = Eigen::Matrix3f;

float smin(float a, float b, float k) {
  if (k <= 0) return std::min(a, b);
  float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}

// One primitive of the body surface, owned by one bone.
struct Part {
  enum Kind { Ellipsoid, Cone } kind = Ellipsoid;
  int bone = 0;
  Vec3f c = Vec3f::Zero();      // ellipsoid centre
  Mat3f axes = Mat3f::Identity();  // rows: local axes in world
  Vec3f r = Vec3f::Ones();      // ellipsoid radii along the axes
  Vec3f a = Vec3f::Zero(), b = Vec3f::Zero();  // cone end points
  float r1 = 0, r2 = 0;
  float dist(const Vec3f& p) const {
    if (kind == Cone) {
      Vec3f ba = b - a;
      float t = std::clamp((p - a).dot(ba) / std::max(ba.squaredNorm(), 1e-9f), 0.0f, 1.0f);
      return (p - (a + t * ba)).norm() - (r1 + (r2 - r1) * t);
    }
    Vec3f q = axes * (p - c);
    float k0 = q.cwiseQuotient(r).norm();
    float k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
    if (k1 < 1e-9f) return -r.minCoeff();
    return k0 * (k0 - 1.0f) / k1;
  }
};

struct Body {
  std::vector<Part> parts;
  std::vector<int> parent;  // per bone
  float dist(const Vec3f& p, std::vector<float>* per_bone = nullptr) const {
    const int nb = int(parent.size());
    std::array<float, 32> bone;
    bone.fill(1e9f);
    for (const auto& pt : parts) bone[pt.bone] = smin(bone[pt.bone], pt.dist(p), 0.025f);
    float d = 1e9f;
    for (int i = 0; i < nb; ++i) {
      float di = parent[i] >= 0 ? smin(bone[i], bone[parent[i]], 0.03f) : bone[i];
      d = std::min(d, di);
    }
    if (per_bone) per_bone->assign(bone.begin(), bone.begin() + nb);
    return d;
  }
  Vec3f grad(const Vec3f& p) const {
    const float h = 1e-3f;
    Vec3f g;
    for (int k = 0; k < 3; ++k) {
      Vec3f e = Vec3f::Zero();
      e[k] = h;
      g[k] = dist(p + e) - dist(p - e);
    }
    return g / (2 * h);
  }
};

Mat3f frame_rows(const Vec3f& x, const Vec3f& y, const Vec3f& z) {
  Mat3f m;
  m.row(0) = x.normalized();
  m.row(1) = y.normalized();
  m.row(2) = z.normalized();
  return m;
}

// Rows (x, y, z) with z along dir and x as close to hint as possible (never degenerate).
Mat3f along(const Vec3f& dir, const Vec3f& hint) {
  const Vec3f z = dir.normalized();
  Vec3f x = hint - hint.dot(z) * z;
  if (x.norm() < 1e-3f) x = Vec3f::UnitX() - z.x() * z;
  if (x.norm() < 1e-3f) x = Vec3f::UnitY() - z.y() * z;
  x.normalize();
  return frame_rows(x, z.cross(x), z);
}

Part ellipsoid(int bone, const Vec3f& c, const Mat3f& axes, const Vec3f& r) {
  Part p;
  p.kind = Part::Ellipsoid;
  p.bone = bone, p.c = c, p.axes = axes, p.r = r;
  return p;
}
Part cone(int bone, const Vec3f& a, const Vec3f& b, float r1, float r2) {
  Part p;
  p.kind = Part::Cone;
  p.bone = bone, p.a = a, p.b = b, p.r1 = r1, p.r2 = r2;
  return p;
}

// Places the body parts on the skeleton's joints (body origins at the bind pose).
Body design_body(const std::vector<Vec3f>& J, const std::vector<int>& parent) {
  enum { PELVIS, TORSO, HEAD, RUA, RLA, RH, LUA, LLA, LH, RT, RS, RF, LT, LS, LF };
  Body body;
  body.parent = parent;
  const Vec3f up = (J[HEAD] - J[PELVIS]).normalized();
  Vec3f left = (J[LT] - J[RT]);
  left = (left - left.dot(up) * up).normalized();
  const Vec3f fwd = left.cross(up).normalized();
  const Mat3f torso_axes = frame_rows(fwd, left, up);
  const float hip_half = 0.5f * (J[LT] - J[RT]).norm();
  const float sh_half = 0.5f * (J[LUA] - J[RUA]).norm();
  const Vec3f hip_mid = 0.5f * (J[LT] + J[RT]);
  const Vec3f sh_mid = 0.5f * (J[LUA] + J[RUA]);
  auto& P = body.parts;

  // Pelvis and hips.
  P.push_back(ellipsoid(PELVIS, hip_mid + up * 0.03f - fwd * 0.01f, torso_axes,
                        Vec3f(0.105f, hip_half + 0.055f, 0.11f)));
  for (float s : {-1.0f, 1.0f})  // buttocks
    P.push_back(ellipsoid(PELVIS, hip_mid - fwd * 0.045f + left * (s * 0.06f) - up * 0.005f, torso_axes,
                          Vec3f(0.075f, 0.07f, 0.085f)));
  // Abdomen, ribcage, chest.
  const float torso_len = (sh_mid - J[TORSO]).dot(up);
  P.push_back(ellipsoid(TORSO, J[TORSO] + up * (0.22f * torso_len), torso_axes,
                        Vec3f(0.095f, 0.135f, 0.13f)));
  P.push_back(ellipsoid(TORSO, J[TORSO] + up * (0.62f * torso_len) + fwd * 0.005f, torso_axes,
                        Vec3f(0.11f, sh_half * 0.72f + 0.02f, 0.16f)));
  for (float s : {-1.0f, 1.0f})  // pectorals
    P.push_back(ellipsoid(TORSO, J[TORSO] + up * (0.70f * torso_len) + fwd * 0.045f + left * (s * 0.07f),
                          torso_axes, Vec3f(0.065f, 0.085f, 0.075f)));
  // Trapezius / shoulder line.
  P.push_back(cone(TORSO, J[RUA] + up * 0.01f - left * 0.0f, J[LUA] + up * 0.01f, 0.055f, 0.055f));
  // Neck and head.
  const Vec3f neck = J[HEAD];
  P.push_back(cone(HEAD, neck - up * 0.05f, neck + up * 0.09f, 0.058f, 0.05f));
  const Vec3f head_c = neck + up * 0.16f + fwd * 0.015f;
  P.push_back(ellipsoid(HEAD, head_c, torso_axes, Vec3f(0.1f, 0.078f, 0.112f)));
  P.push_back(ellipsoid(HEAD, head_c - up * 0.055f + fwd * 0.035f, torso_axes, Vec3f(0.065f, 0.058f, 0.06f)));  // jaw
  P.push_back(ellipsoid(HEAD, head_c + fwd * 0.095f - up * 0.005f, torso_axes, Vec3f(0.018f, 0.011f, 0.022f)));  // nose

  // Arms: shoulder cap, upper arm (with a biceps swell), forearm, hand.
  auto arm = [&](int ua, int la, int hand) {
    const Vec3f s = J[ua], e = J[la], w = J[hand];
    P.push_back(ellipsoid(ua, s + up * 0.005f, torso_axes, Vec3f(0.06f, 0.062f, 0.06f)));  // deltoid
    P.push_back(cone(ua, s, e, 0.05f, 0.038f));
    P.push_back(ellipsoid(ua, s + 0.45f * (e - s), along(e - s, fwd),
                          Vec3f(0.048f, 0.045f, 0.11f)));
    P.push_back(cone(la, e, w, 0.039f, 0.027f));
    P.push_back(cone(la, e + 0.1f * (w - e), e + 0.45f * (w - e), 0.044f, 0.036f));  // forearm muscle
    const Vec3f dir = (w - e).normalized();
    Vec3f side = left - left.dot(dir) * dir;  // thickness axis: the lateral direction
    if (side.norm() < 1e-3f) side = fwd - fwd.dot(dir) * dir;
    side.normalize();
    const Vec3f width = dir.cross(side).normalized();
    const Mat3f hand_axes = frame_rows(width, side, dir);
    P.push_back(ellipsoid(hand, w + dir * 0.055f, hand_axes, Vec3f(0.043f, 0.022f, 0.06f)));     // palm
    P.push_back(ellipsoid(hand, w + dir * 0.125f, hand_axes, Vec3f(0.038f, 0.016f, 0.05f)));     // fingers
    P.push_back(ellipsoid(hand, w + dir * 0.06f + width * 0.035f * ((ua == RUA) ? 1.0f : 1.0f) + side * 0.0f,
                          hand_axes, Vec3f(0.014f, 0.014f, 0.04f)));                            // thumb
  };
  arm(RUA, RLA, RH);
  arm(LUA, LLA, LH);

  // Legs: thigh, knee, shin with calf, foot.
  auto leg = [&](int th, int sh, int ft) {
    const Vec3f h = J[th], k = J[sh], a = J[ft];
    P.push_back(cone(th, h + up * 0.02f, k, 0.072f, 0.052f));
    P.push_back(cone(th, h + 0.15f * (k - h) + fwd * 0.012f, h + 0.6f * (k - h) + fwd * 0.01f, 0.066f, 0.058f));  // quadriceps
    P.push_back(cone(sh, k, a, 0.05f, 0.033f));
    P.push_back(ellipsoid(sh, k + 0.3f * (a - k) - fwd * 0.025f,
                          along(k - a, fwd), Vec3f(0.05f, 0.052f, 0.11f)));  // calf
    const Vec3f heel = a - up * 0.045f - fwd * 0.03f;
    const Vec3f toe = a - up * 0.058f + fwd * 0.15f;
    P.push_back(cone(ft, a + up * 0.01f, heel, 0.035f, 0.036f));
    P.push_back(ellipsoid(ft, 0.5f * (heel + toe) + up * 0.012f, frame_rows(toe - heel, up.cross(toe - heel), up),
                          Vec3f(0.115f, 0.045f, 0.032f)));
  };
  leg(RT, RS, RF);
  leg(LT, LS, LF);
  return body;
}

// Surface nets over a regular grid: one vertex per cell the surface crosses, one quad per
// crossing grid edge; vertices then projected onto the implicit surface.
void surface_nets(const Body& body, const Vec3f& lo, const Vec3f& hi, float cell, MannequinMesh& out) {
  const int nx = int(std::ceil((hi.x() - lo.x()) / cell)) + 1;
  const int ny = int(std::ceil((hi.y() - lo.y()) / cell)) + 1;
  const int nz = int(std::ceil((hi.z() - lo.z()) / cell)) + 1;
  auto at = [&](int i, int j, int k) -> Vec3f { return lo + cell * Vec3f(float(i), float(j), float(k)); };
  std::vector<float> d(size_t(nx) * ny * nz);
  auto idx = [&](int i, int j, int k) { return (size_t(k) * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) d[idx(i, j, k)] = body.dist(at(i, j, k));

  std::vector<int> cell_vertex(size_t(nx) * ny * nz, -1);
  std::vector<Vec3f> verts;
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        float v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = d[idx(i + corner[c][0], j + corner[c][1], k + corner[c][2])];
          inside += v[c] < 0;
        }
        if (inside == 0 || inside == 8) continue;
        Vec3f sum = Vec3f::Zero();
        int cnt = 0;
        for (const auto& e : edges) {
          float a = v[e[0]], b = v[e[1]];
          if ((a < 0) == (b < 0)) continue;
          float t = a / (a - b);
          Vec3f pa(float(corner[e[0]][0]), float(corner[e[0]][1]), float(corner[e[0]][2]));
          Vec3f pb(float(corner[e[1]][0]), float(corner[e[1]][1]), float(corner[e[1]][2]));
          sum += pa + t * (pb - pa);
          ++cnt;
        }
        cell_vertex[idx(i, j, k)] = int(verts.size());
        verts.push_back(at(i, j, k) + cell * (sum / float(cnt)));
      }
  // Quads around every grid edge with a sign change.
  std::vector<unsigned>& tri = out.indices;
  auto quad = [&](int a, int b, int c, int e, bool flip) {
    if (a < 0 || b < 0 || c < 0 || e < 0) return;
    if (flip) std::swap(b, e);
    tri.insert(tri.end(), {unsigned(a), unsigned(b), unsigned(c), unsigned(a), unsigned(c), unsigned(e)});
  };
  for (int k = 1; k + 1 < nz; ++k)
    for (int j = 1; j + 1 < ny; ++j)
      for (int i = 1; i + 1 < nx; ++i) {
        float d0 = d[idx(i, j, k)];
        // x edge (i,j,k)-(i+1,j,k): cells sharing it differ in j-1..j, k-1..k
        if (i + 1 < nx) {
          float d1 = d[idx(i + 1, j, k)];
          if ((d0 < 0) != (d1 < 0))
            quad(cell_vertex[idx(i, j - 1, k - 1)], cell_vertex[idx(i, j, k - 1)], cell_vertex[idx(i, j, k)],
                 cell_vertex[idx(i, j - 1, k)], d0 > 0);
        }
        {
          float d1 = d[idx(i, j + 1, k)];
          if ((d0 < 0) != (d1 < 0))
            quad(cell_vertex[idx(i - 1, j, k - 1)], cell_vertex[idx(i - 1, j, k)], cell_vertex[idx(i, j, k)],
                 cell_vertex[idx(i, j, k - 1)], d0 > 0);
        }
        {
          float d1 = d[idx(i, j, k + 1)];
          if ((d0 < 0) != (d1 < 0))
            quad(cell_vertex[idx(i - 1, j - 1, k)], cell_vertex[idx(i, j - 1, k)], cell_vertex[idx(i, j, k)],
                 cell_vertex[idx(i - 1, j, k)], d0 > 0);
        }
      }
  // Project onto the surface and take normals from the field's gradient.
  out.positions.clear();
  out.normals.clear();
  for (auto& p : verts) {
    for (int it = 0; it < 3; ++it) {
      Vec3f g = body.grad(p);
      float gn = g.squaredNorm();
      if (gn < 1e-8f) break;
      float step = body.dist(p) / gn;
      Vec3f delta = step * g;
      if (delta.norm() > cell) break;  // keep the net's topology
      p -= delta;
    }
    Vec3f n = body.grad(p);
    n = n.norm() > 1e-8f ? Vec3f(n.normalized()) : Vec3f(0, 0, 1);
    out.positions.insert(out.positions.end(), {p.x(), p.y(), p.z()});
    out.normals.insert(out.normals.end(), {n.x(), n.y(), n.z()});
  }
  // Wind every triangle counter-clockwise seen from outside (along the field's gradient).
  for (size_t t = 0; t + 2 < tri.size(); t += 3) {
    Vec3f p0 = verts[tri[t]], p1 = verts[tri[t + 1]], p2 = verts[tri[t + 2]];
    Vec3f n = Vec3f::Zero();
    for (int c = 0; c < 3; ++c) n += Vec3f(out.normals[3 * tri[t + c]], out.normals[3 * tri[t + c] + 1], out.normals[3 * tri[t + c] + 2]);
    if ((p1 - p0).cross(p2 - p0).dot(n) < 0) std::swap(tri[t + 1], tri[t + 2]);
  }
}

// Up to four bones per vertex: its nearest part's bone and that bone's parent and children,
// weighted by how close the vertex is to each bone's own surface.
void skin_weights(const Body& body, MannequinMesh& m) {
  const int nb = int(body.parent.size());
  const size_t nv = m.vertex_count();
  m.joints.assign(nv * 4, 0.0f);
  m.weights.assign(nv * 4, 0.0f);
  std::vector<float> per_bone;
  for (size_t v = 0; v < nv; ++v) {
    Vec3f p(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    body.dist(p, &per_bone);
    int best = int(std::min_element(per_bone.begin(), per_bone.end()) - per_bone.begin());
    std::vector<std::pair<float, int>> cand;
    for (int b = 0; b < nb; ++b) {
      bool related = b == best || body.parent[best] == b || body.parent[b] == best;
      if (!related) continue;
      float w = std::exp(-(per_bone[b] - per_bone[best]) / 0.02f);
      if (w > 1e-3f) cand.push_back({w, b});
    }
    std::sort(cand.rbegin(), cand.rend());
    if (cand.size() > 4) cand.resize(4);
    float total = 0;
    for (auto& c : cand) total += c.first;
    for (size_t k = 0; k < cand.size(); ++k) {
      m.joints[4 * v + k] = float(cand[k].second);
      m.weights[4 * v + k] = cand[k].first / total;
    }
  }
}

}  // namespace

MannequinMesh build_mannequin(const model::ModelSpec& spec, const MannequinBuildOptions& options) {
  const auto& names = humanoid15_bones();
  const std::vector<float> states = defined_pose_states(spec);
  const Scene bind = build_scene(spec, states);
  std::vector<int> body_of(names.size());
  std::vector<Vec3f> joints(names.size());
  std::vector<int> parent(names.size(), -1);
  for (size_t i = 0; i < names.size(); ++i) {
    body_of[i] = spec.body_index(names[i]);
    if (body_of[i] < 0)
      throw std::invalid_argument("model '" + spec.name + "' has no body '" + names[i] +
                                  "': the mannequin needs the humanoid15 skeleton");
    joints[i] = bind.bones[body_of[i]].world.block<3, 1>(0, 3);
  }
  for (size_t i = 0; i < names.size(); ++i) {
    int pb = spec.bodies[body_of[i]].parent;
    for (size_t j = 0; j < names.size(); ++j)
      if (body_of[j] == pb) parent[i] = int(j);
  }
  Body body = design_body(joints, parent);
  Vec3f lo = joints[0], hi = joints[0];
  for (const auto& j : joints) lo = lo.cwiseMin(j), hi = hi.cwiseMax(j);
  lo -= Vec3f::Constant(0.3f);
  hi += Vec3f::Constant(0.35f);

  MannequinMesh m;
  surface_nets(body, lo, hi, options.cell, m);
  for (float v : m.positions)
    if (!std::isfinite(v)) throw std::logic_error("mannequin builder produced a non-finite vertex");
  if (m.indices.empty()) throw std::logic_error("mannequin builder produced no triangles");
  skin_weights(body, m);
  m.bone_names = names;
  for (size_t i = 0; i < names.size(); ++i) m.inverse_bind.push_back(bind.bones[body_of[i]].world.inverse());
  return m;
}

namespace {
void append(std::vector<uint8_t>& buf, const void* data, size_t bytes) {
  while (buf.size() % 4) buf.push_back(0);
  const auto* p = static_cast<const uint8_t*>(data);
  buf.insert(buf.end(), p, p + bytes);
}
}  // namespace

void write_gltf(const MannequinMesh& m, const std::vector<Bone>& bind_bones, const std::string& path) {
  using nlohmann::json;
  namespace fs = std::filesystem;
  const size_t nv = m.vertex_count();
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array();
  auto add = [&](const void* data, size_t bytes, int component, size_t count, const char* type,
                 int target, json extra = json::object()) {
    append(bin, data, bytes);
    json view = {{"buffer", 0}, {"byteOffset", bin.size() - bytes}, {"byteLength", bytes}};
    if (target) view["target"] = target;
    views.push_back(view);
    json acc = {{"bufferView", views.size() - 1}, {"componentType", component}, {"count", count}, {"type", type}};
    acc.update(extra);
    accessors.push_back(acc);
    return int(accessors.size() - 1);
  };
  Vec3f lo = Vec3f::Constant(1e9f), hi = Vec3f::Constant(-1e9f);
  for (size_t v = 0; v < nv; ++v) {
    Vec3f p(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  std::vector<uint16_t> joints16(m.joints.size());
  for (size_t i = 0; i < m.joints.size(); ++i) joints16[i] = uint16_t(m.joints[i]);
  std::vector<float> ibm;
  for (const auto& M : m.inverse_bind)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(M(r, c));  // column-major
  const int pos = add(m.positions.data(), m.positions.size() * 4, 5126, nv, "VEC3", 34962,
                      {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}});
  const int nor = add(m.normals.data(), m.normals.size() * 4, 5126, nv, "VEC3", 34962);
  const int jnt = add(joints16.data(), joints16.size() * 2, 5123, nv, "VEC4", 34962);
  const int wgt = add(m.weights.data(), m.weights.size() * 4, 5126, nv, "VEC4", 34962);
  const int ind = add(m.indices.data(), m.indices.size() * 4, 5125, m.indices.size(), "SCALAR", 34963);
  const int inv = add(ibm.data(), ibm.size() * 4, 5126, m.inverse_bind.size(), "MAT4", 0);

  // Nodes: node 0 holds the mesh; nodes 1.. are the bones, parented like the skeleton.
  const int nb = int(m.bone_names.size());
  json nodes = json::array();
  nodes.push_back({{"name", "mannequin"}, {"mesh", 0}, {"skin", 0}});
  std::vector<int> parent(nb, -1);
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j)
      for (const auto& b : bind_bones)
        if (b.name == m.bone_names[i] && b.parent >= 0 && bind_bones[b.parent].name == m.bone_names[j])
          parent[i] = j;
  json roots = json::array({0});
  for (int i = 0; i < nb; ++i) {
    Mat4f world = m.inverse_bind[i].inverse();
    Mat4f local = parent[i] >= 0 ? Mat4f(m.inverse_bind[parent[i]] * world) : world;
    Eigen::Quaternionf q(Eigen::Matrix3f(local.block<3, 3>(0, 0)));
    json node = {{"name", m.bone_names[i]},
                 {"translation", {local(0, 3), local(1, 3), local(2, 3)}},
                 {"rotation", {q.x(), q.y(), q.z(), q.w()}}};
    json children = json::array();
    for (int j = 0; j < nb; ++j)
      if (parent[j] == i) children.push_back(j + 1);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
    if (parent[i] < 0) roots.push_back(i + 1);
  }
  json joint_nodes = json::array();
  for (int i = 0; i < nb; ++i) joint_nodes.push_back(i + 1);

  const fs::path gltf(path);
  const fs::path binpath = fs::path(gltf).replace_extension(".bin");
  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "grove render --build-mannequin"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", roots}}}},
      {"nodes", nodes},
      {"meshes", {{{"name", "mannequin"},
                   {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nor}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
                                    {"indices", ind}, {"material", 0}}}}}}},
      {"materials", {{{"name", "mannequin"},
                      {"pbrMetallicRoughness", {{"baseColorFactor", {0.78, 0.74, 0.70, 1.0}},
                                                {"metallicFactor", 0.0}, {"roughnessFactor", 0.6}}}}}},
      {"skins", {{{"joints", joint_nodes}, {"inverseBindMatrices", inv}, {"skeleton", 1}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"uri", binpath.filename().string()}, {"byteLength", bin.size()}}}},
  };
  if (!gltf.parent_path().empty()) fs::create_directories(gltf.parent_path());
  std::ofstream(gltf) << doc.dump(1) << "\n";
  std::ofstream bout(binpath, std::ios::binary);
  bout.write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
  if (!bout) throw AssetError("could not write " + binpath.string());
}

}  // namespace grove::render
