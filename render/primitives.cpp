#include "render/primitives.h"

#include <Eigen/Geometry>

#include <cmath>

namespace grove::render {

namespace {
constexpr float kPi = 3.14159265358979f;
void push(CpuMesh& m, float x, float y, float z, float nx, float ny, float nz) {
  // push_back rather than insert(end, {...}): GCC 12 warns falsely (-Wstringop-overflow) on the
  // latter into an empty vector.
  for (float v : {x, y, z, nx, ny, nz}) m.vertices.push_back(v);
}
// Rings of a sphere between polar angles; returns index of the first vertex.
unsigned rings(CpuMesh& m, int slices, int stacks, float th0, float th1, float zshift) {
  unsigned base = unsigned(m.vertices.size() / 6);
  for (int i = 0; i <= stacks; ++i) {
    float th = th0 + (th1 - th0) * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      float ph = 2 * kPi * float(j) / float(slices);
      float x = std::sin(th) * std::cos(ph), y = std::sin(th) * std::sin(ph), z = std::cos(th);
      push(m, x, y, z + zshift, x, y, z);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      unsigned a = base + unsigned(i * (slices + 1) + j), b = a + unsigned(slices + 1);
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return base;
}
}  // namespace

CpuMesh unit_sphere(int slices, int stacks) {
  CpuMesh m;
  rings(m, slices, stacks, 0, kPi, 0);
  return m;
}

CpuMesh unit_capsule(int slices, int stacks) {
  CpuMesh m;
  const int half = stacks / 2;
  unsigned top = rings(m, slices, half, 0, kPi / 2, 1e-4f);
  unsigned bot = rings(m, slices, half, kPi / 2, kPi, -1e-4f);
  // Wall between the top equator (last ring of top) and the bottom equator (first ring of bot).
  unsigned t0 = top + unsigned(half * (slices + 1));
  for (int j = 0; j < slices; ++j) {
    unsigned a = t0 + unsigned(j), b = bot + unsigned(j);
    m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
  }
  return m;
}

CpuMesh unit_cylinder(int slices) {
  CpuMesh m;
  for (int j = 0; j <= slices; ++j) {
    float ph = 2 * kPi * float(j) / float(slices), x = std::cos(ph), y = std::sin(ph);
    push(m, x, y, 1, x, y, 0);
    push(m, x, y, -1, x, y, 0);
  }
  for (int j = 0; j < slices; ++j) {
    unsigned a = unsigned(2 * j);
    m.indices.insert(m.indices.end(), {a, a + 1, a + 2, a + 2, a + 1, a + 3});
  }
  for (float s : {1.0f, -1.0f}) {
    unsigned c = unsigned(m.vertices.size() / 6);
    push(m, 0, 0, s, 0, 0, s);
    for (int j = 0; j <= slices; ++j) {
      float ph = 2 * kPi * float(j) / float(slices);
      push(m, std::cos(ph), std::sin(ph), s, 0, 0, s);
    }
    for (int j = 0; j < slices; ++j) {
      unsigned a = c + 1 + unsigned(j);
      if (s > 0) m.indices.insert(m.indices.end(), {c, a, a + 1});
      else m.indices.insert(m.indices.end(), {c, a + 1, a});
    }
  }
  return m;
}

CpuMesh unit_box() {
  CpuMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float s : {1.0f, -1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = s;
      Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (s < 0) std::swap(u, v);
      unsigned base = unsigned(m.vertices.size() / 6);
      for (int k = 0; k < 4; ++k) {
        float a = (k & 1) ? 1.f : -1.f, b = (k & 2) ? 1.f : -1.f;
        Eigen::Vector3f p = n + a * u + b * v;
        push(m, p.x(), p.y(), p.z(), n.x(), n.y(), n.z());
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
    }
  return m;
}

CpuMesh unit_cone(int slices) {
  CpuMesh m;
  const float k = 1.0f / std::sqrt(2.0f);  // side normals of a 45-degree cone
  for (int j = 0; j <= slices; ++j) {
    float ph = 2 * kPi * float(j) / float(slices);
    float x = std::cos(ph), y = std::sin(ph);
    push(m, x, y, 0, k * x, k * y, k);
    push(m, 0, 0, 1, k * x, k * y, k);
  }
  for (int j = 0; j < slices; ++j) {
    unsigned a = unsigned(2 * j);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1});
  }
  unsigned c = unsigned(m.vertices.size() / 6);
  push(m, 0, 0, 0, 0, 0, -1);
  for (int j = 0; j <= slices; ++j) {
    float ph = 2 * kPi * float(j) / float(slices);
    push(m, std::cos(ph), std::sin(ph), 0, 0, 0, -1);
  }
  for (int j = 0; j < slices; ++j) {
    unsigned a = c + 1 + unsigned(j);
    m.indices.insert(m.indices.end(), {c, a + 1, a});
  }
  return m;
}

CpuMesh unit_quad() {
  CpuMesh m;
  push(m, 0, 0, 0, 0, 0, 1);
  push(m, 1, 0, 0, 0, 0, 1);
  push(m, 0, 1, 0, 0, 0, 1);
  push(m, 1, 1, 0, 0, 0, 1);
  m.indices = {0, 1, 3, 0, 3, 2};
  return m;
}

CpuMesh mesh_with_normals(const std::vector<float>& xyz, const std::vector<unsigned>& idx) {
  const size_t nv = xyz.size() / 3;
  std::vector<Eigen::Vector3f> n(nv, Eigen::Vector3f::Zero());
  auto P = [&](unsigned i) { return Eigen::Vector3f(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]); };
  CpuMesh m;
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    if (idx[t] >= nv || idx[t + 1] >= nv || idx[t + 2] >= nv) continue;
    Eigen::Vector3f f = (P(idx[t + 1]) - P(idx[t])).cross(P(idx[t + 2]) - P(idx[t]));
    for (int k = 0; k < 3; ++k) n[idx[t + k]] += f;
    m.indices.insert(m.indices.end(), {idx[t], idx[t + 1], idx[t + 2]});
  }
  for (size_t i = 0; i < nv; ++i) {
    Eigen::Vector3f nn = n[i].norm() > 0 ? Eigen::Vector3f(n[i].normalized()) : Eigen::Vector3f(0, 0, 1);
    push(m, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], nn.x(), nn.y(), nn.z());
  }
  return m;
}

}  // namespace grove::render
