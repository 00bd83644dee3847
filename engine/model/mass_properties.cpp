#include "engine/model/mass_properties.h"

#include <cmath>

namespace grove::model {

namespace {
constexpr double kPi = 3.14159265358979323846;

Mat3 diag(double a, double b, double c) { return {a, 0, 0, 0, b, 0, 0, 0, c}; }

Mat3 matmul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
  return r;
}
Mat3 transpose(const Mat3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }

// Solid mesh: volume, com and inertia about the com (vertices in geom frame).
void mesh_props(const MeshData& m, double* volume, Vec3* com, Mat3* inertia) {
  double vol = 0;
  Vec3 c{0, 0, 0};
  double C[9] = {0};  // second moment about the origin (covariance, unnormalised)
  const auto& V = m.vertices;
  size_t nv = V.size() / 3;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    unsigned ia = m.indices[t], ib = m.indices[t + 1], ic = m.indices[t + 2];
    if (ia >= nv || ib >= nv || ic >= nv) continue;
    Vec3 a{V[3 * ia], V[3 * ia + 1], V[3 * ia + 2]};
    Vec3 b{V[3 * ib], V[3 * ib + 1], V[3 * ib + 2]};
    Vec3 d{V[3 * ic], V[3 * ic + 1], V[3 * ic + 2]};
    double v = dot(a, cross(b, d)) / 6.0;
    vol += v;
    Vec3 s = add(add(a, b), d);
    c = add(c, scale(s, v / 4.0));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        C[i * 3 + j] += v / 20.0 * (a[i] * a[j] + b[i] * b[j] + d[i] * d[j] + s[i] * s[j]);
  }
  if (vol < 0) {  // inward-facing triangles: treat as the same solid
    vol = -vol;
    c = scale(c, -1);
    for (double& x : C) x = -x;
  }
  *volume = vol;
  if (vol <= 0) {
    *com = {0, 0, 0};
    *inertia = Mat3{};
    return;
  }
  c = scale(c, 1.0 / vol);
  // Shift the second moment to the com: C_c = C - vol * c c^T.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i * 3 + j] -= vol * c[i] * c[j];
  double tr = C[0] + C[4] + C[8];
  Mat3 I{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I[i * 3 + j] = (i == j ? tr : 0.0) - C[i * 3 + j];
  // per unit density
  *com = c;
  *inertia = I;
}
}  // namespace

double geom_volume(const GeomSpec& g, const MeshData* mesh) {
  const Vec3& s = g.size;
  switch (g.type) {
    case GeomType::Sphere: return 4.0 / 3.0 * kPi * s[0] * s[0] * s[0];
    case GeomType::Capsule:
      return 4.0 / 3.0 * kPi * s[0] * s[0] * s[0] + kPi * s[0] * s[0] * 2 * s[1];
    case GeomType::Cylinder: return kPi * s[0] * s[0] * 2 * s[1];
    case GeomType::Box: return 8.0 * s[0] * s[1] * s[2];
    case GeomType::Plane: return 0.0;
    case GeomType::Mesh: {
      if (!mesh) return 0.0;
      double v;
      Vec3 c;
      Mat3 I;
      mesh_props(*mesh, &v, &c, &I);
      return v;
    }
  }
  return 0.0;
}

MassProps geom_mass_props(const GeomSpec& g, const MeshData* mesh) {
  // Compute with unit density, then scale to the mass.
  const Vec3& s = g.size;
  double vol = 0;
  Mat3 I{};   // per unit density, about the geom's own centre, geom axes
  Vec3 c{0, 0, 0};  // centre in the geom frame
  switch (g.type) {
    case GeomType::Sphere: {
      double r = s[0];
      vol = 4.0 / 3.0 * kPi * r * r * r;
      I = diag(0.4 * vol * r * r, 0.4 * vol * r * r, 0.4 * vol * r * r);
      break;
    }
    case GeomType::Capsule: {
      double r = s[0], h = 2 * s[1];
      double ms = 4.0 / 3.0 * kPi * r * r * r;
      double mc = kPi * r * r * h;
      vol = ms + mc;
      double ixy = mc * (3 * r * r + h * h) / 12.0 + ms * (0.4 * r * r + h * h / 4.0 + 3.0 * h * r / 8.0);
      double iz = (ms * 0.4 + mc * 0.5) * r * r;
      I = diag(ixy, ixy, iz);
      break;
    }
    case GeomType::Cylinder: {
      double r = s[0], h = 2 * s[1];
      vol = kPi * r * r * h;
      double ixy = vol * (3 * r * r + h * h) / 12.0;
      I = diag(ixy, ixy, vol * r * r / 2.0);
      break;
    }
    case GeomType::Box: {
      double a = s[0], b = s[1], d = s[2];
      vol = 8 * a * b * d;
      I = diag(vol * (b * b + d * d) / 3.0, vol * (a * a + d * d) / 3.0, vol * (a * a + b * b) / 3.0);
      break;
    }
    case GeomType::Plane: return MassProps{};
    case GeomType::Mesh:
      if (mesh) mesh_props(*mesh, &vol, &c, &I);
      break;
  }
  MassProps mp;
  double mass = g.mass >= 0 ? g.mass : g.density * vol;
  double k = vol > 0 ? mass / vol : 0.0;
  mp.mass = mass;
  for (double& x : I) x *= k;
  mp.com = add(g.pos, qrotate(g.quat, c));
  mp.inertia = rotate_inertia(I, g.quat);
  return mp;
}

Mat3 rotate_inertia(const Mat3& inertia, const Quat& q) {
  Mat3 R = qtomat(q);
  return matmul(matmul(R, inertia), transpose(R));
}

MassProps combine(const std::vector<MassProps>& parts) {
  MassProps t;
  for (const auto& p : parts) {
    t.mass += p.mass;
    t.com = add(t.com, scale(p.com, p.mass));
  }
  if (t.mass <= 0) return MassProps{};
  t.com = scale(t.com, 1.0 / t.mass);
  for (const auto& p : parts) {
    Vec3 d = sub(p.com, t.com);
    double dd = dot(d, d);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        t.inertia[i * 3 + j] += p.inertia[i * 3 + j] + p.mass * ((i == j ? dd : 0.0) - d[i] * d[j]);
  }
  return t;
}

void store(const MassProps& mp, BodySpec* body) {
  body->mass = mp.mass;
  body->com = mp.com;
  const Mat3& I = mp.inertia;
  body->inertia = {I[0], I[4], I[8], I[1], I[2], I[5]};
}

Mat3 inertia_matrix(const std::array<double, 6>& i) {
  return {i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]};
}

}  // namespace grove::model
