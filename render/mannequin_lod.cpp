#include "render/mannequin_lod.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace grove::render {

MannequinMesh simplified_mannequin(const MannequinMesh& m, float cell) {
  if (!(cell > 0)) throw std::invalid_argument("simplified_mannequin: cell must be > 0");
  const size_t nv = m.vertex_count();
  const size_t nb = std::max<size_t>(m.bone_names.size(), 1);
  auto dominant = [&](size_t v) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
      if (m.weights[4 * v + k] > m.weights[4 * v + best]) best = k;
    return static_cast<int64_t>(m.joints[4 * v + best]);
  };
  // Cluster key: the grid cell and the dominant bone (an arm never merges into the torso).
  std::unordered_map<int64_t, uint32_t> cluster_of_key;
  std::vector<uint32_t> cluster(nv);
  std::vector<std::array<double, 7>> sum;  // position xyz, normal xyz, count
  std::vector<float> bone_w;               // nb per cluster
  for (size_t v = 0; v < nv; ++v) {
    int64_t key = dominant(v);
    for (int a = 0; a < 3; ++a) {
      const int64_t c = static_cast<int64_t>(std::floor(m.positions[3 * v + a] / cell)) & 0xFFFFF;
      key = (key << 20) ^ c;
    }
    auto [it, fresh] = cluster_of_key.emplace(key, static_cast<uint32_t>(sum.size()));
    if (fresh) {
      sum.push_back({0, 0, 0, 0, 0, 0, 0});
      bone_w.resize(bone_w.size() + nb, 0.0f);
    }
    const uint32_t c = it->second;
    cluster[v] = c;
    for (int a = 0; a < 3; ++a) sum[c][a] += m.positions[3 * v + a], sum[c][3 + a] += m.normals[3 * v + a];
    sum[c][6] += 1;
    for (int k = 0; k < 4; ++k) {
      const size_t b = static_cast<size_t>(m.joints[4 * v + k]);
      if (b < nb) bone_w[c * nb + b] += m.weights[4 * v + k];
    }
  }
  MannequinMesh out;
  out.path = m.path + " (simplified)";
  out.bone_names = m.bone_names;
  out.inverse_bind = m.inverse_bind;
  for (size_t c = 0; c < sum.size(); ++c) {
    const double n = sum[c][6];
    for (int a = 0; a < 3; ++a) out.positions.push_back(static_cast<float>(sum[c][a] / n));
    double len = std::sqrt(sum[c][3] * sum[c][3] + sum[c][4] * sum[c][4] + sum[c][5] * sum[c][5]);
    if (len <= 0) len = 1;
    for (int a = 0; a < 3; ++a) out.normals.push_back(static_cast<float>(sum[c][3 + a] / len));
    // The four strongest bones of the cluster.
    std::vector<std::pair<float, int>> w;
    for (size_t b = 0; b < nb; ++b)
      if (bone_w[c * nb + b] > 0) w.emplace_back(bone_w[c * nb + b], static_cast<int>(b));
    std::sort(w.begin(), w.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    float total = 0;
    for (size_t k = 0; k < 4 && k < w.size(); ++k) total += w[k].first;
    for (size_t k = 0; k < 4; ++k) {
      out.joints.push_back(k < w.size() ? static_cast<float>(w[k].second) : 0.0f);
      out.weights.push_back(k < w.size() && total > 0 ? w[k].first / total : (k == 0 ? 1.0f : 0.0f));
    }
  }
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    if (m.indices[t] >= nv || m.indices[t + 1] >= nv || m.indices[t + 2] >= nv) continue;
    const uint32_t a = cluster[m.indices[t]], b = cluster[m.indices[t + 1]], c = cluster[m.indices[t + 2]];
    if (a == b || b == c || a == c) continue;  // collapsed
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

}  // namespace grove::render
