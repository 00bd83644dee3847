// Peaks per part, limb candidates scored by the PAF line integral, greedy matching, then
// people assembled limb by limb (the procedure of Cao et al., OpenPose).
#include "engine/pose/openpose_decode.h"

#include <algorithm>
#include <cmath>

namespace grove::pose {

const std::vector<std::pair<int, int>>& openpose_body25_limbs() {
  static const std::vector<std::pair<int, int>> limbs = {
      {1, 8},  {1, 2},  {1, 5},   {2, 3},   {3, 4},   {5, 6},   {6, 7},   {8, 9},   {9, 10},
      {10, 11}, {8, 12}, {12, 13}, {13, 14}, {1, 0},   {0, 15},  {15, 17}, {0, 16},  {16, 18},  // lint: not a body state (keypoint index)
      {2, 17}, {5, 18}, {14, 19}, {19, 20}, {14, 21}, {11, 22}, {22, 23}, {11, 24}};
  return limbs;
}

const std::vector<std::pair<int, int>>& openpose_body25_paf_channels() {
  static const std::vector<std::pair<int, int>> paf = {
      {0, 1},   {14, 15}, {22, 23}, {16, 17}, {18, 19}, {24, 25}, {26, 27}, {6, 7},   {2, 3},
      {4, 5},   {8, 9},   {10, 11}, {12, 13}, {30, 31}, {32, 33}, {36, 37}, {34, 35}, {38, 39},  // lint: not a body state (keypoint index)
      {20, 21}, {28, 29}, {40, 41}, {42, 43}, {44, 45}, {46, 47}, {48, 49}, {50, 51}};
  return paf;
}

namespace {

struct Peak {
  float x, y, score;
  int id;  // global peak index
};

std::vector<Peak> find_peaks(const cv::Mat& m, float thr, int* next_id) {
  std::vector<Peak> out;
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const float v = m.at<float>(y, x);
      if (v < thr) continue;
      bool is_max = true;
      for (int dy = -1; dy <= 1 && is_max; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          const int yy = y + dy, xx = x + dx;
          if (yy < 0 || xx < 0 || yy >= m.rows || xx >= m.cols) continue;
          const float w = m.at<float>(yy, xx);
          // Strictly greater than earlier neighbours, not smaller than later ones: plateaus give one peak.
          if (w > v || (w == v && (dy < 0 || (dy == 0 && dx < 0)))) {
            is_max = false;
            break;
          }
        }
      if (is_max) out.push_back({float(x), float(y), v, (*next_id)++});
    }
  return out;
}

float sample(const cv::Mat& m, float x, float y) {
  const int xi = std::clamp(int(std::lround(x)), 0, m.cols - 1), yi = std::clamp(int(std::lround(y)), 0, m.rows - 1);
  return m.at<float>(yi, xi);
}

}  // namespace

std::vector<Person> decode_openpose_body25(const std::vector<cv::Mat>& maps, double sx, double sy,
                                           const OpenPoseDecodeOptions& o) {
  if (maps.size() < 78) throw std::invalid_argument("OpenPose BODY_25 output needs 78 channels, got " + std::to_string(maps.size()));
  const int parts = kBody25Count;
  std::vector<std::vector<Peak>> peaks(parts);
  std::vector<Peak> all;
  int next = 0;
  for (int p = 0; p < parts; ++p) {
    peaks[p] = find_peaks(maps[p], o.peak_threshold, &next);
    all.insert(all.end(), peaks[p].begin(), peaks[p].end());
  }
  const int H = maps[0].rows;
  // Each connection: (peak a, peak b, score).
  struct Conn {
    int a, b;
    float score;
  };
  const auto& limbs = openpose_body25_limbs();
  const auto& pafs = openpose_body25_paf_channels();
  std::vector<std::vector<Conn>> conns(limbs.size());
  for (size_t k = 0; k < limbs.size(); ++k) {
    const auto [A, B] = limbs[k];
    const cv::Mat& px = maps[26 + pafs[k].first];
    const cv::Mat& py = maps[26 + pafs[k].second];
    std::vector<Conn> cand;
    for (const Peak& a : peaks[A])
      for (const Peak& b : peaks[B]) {
        const float dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
        if (len < 1e-6f) continue;
        const float ux = dx / len, uy = dy / len;
        constexpr int kSamples = 10;
        int good = 0;
        float sum = 0;
        for (int s = 0; s < kSamples; ++s) {
          const float t = float(s) / (kSamples - 1);
          const float v = sample(px, a.x + t * dx, a.y + t * dy) * ux + sample(py, a.x + t * dx, a.y + t * dy) * uy;
          sum += v;
          good += v > o.paf_threshold;
        }
        // The line integral, with a penalty for limbs longer than half the map height.
        const float score = sum / kSamples + std::min(0.0f, 0.5f * H / len - 1.0f);
        if (good >= o.min_sample_fraction * kSamples && score > 0) cand.push_back({a.id, b.id, score + a.score + b.score});
      }
    std::sort(cand.begin(), cand.end(), [](const Conn& l, const Conn& r) { return l.score > r.score; });
    std::vector<char> used_a(all.size(), 0), used_b(all.size(), 0);
    for (const Conn& c : cand) {
      if (used_a[c.a] || used_b[c.b]) continue;
      used_a[c.a] = used_b[c.b] = 1;
      conns[k].push_back(c);
    }
  }
  // Assemble: each person holds one peak id per part (-1 = none).
  struct Subset {
    std::array<int, kBody25Count> part;
    float score = 0;
    int count = 0;
  };
  std::vector<Subset> people;
  auto peak_score = [&](int id) { return all[id].score; };
  for (size_t k = 0; k < limbs.size(); ++k) {
    const auto [A, B] = limbs[k];
    for (const Conn& c : conns[k]) {
      std::vector<int> found;
      for (size_t s = 0; s < people.size(); ++s)
        if (people[s].part[A] == c.a || people[s].part[B] == c.b) found.push_back(int(s));
      if (found.size() == 1) {
        Subset& s = people[found[0]];
        if (s.part[B] != c.b && s.part[B] < 0) {
          s.part[B] = c.b, s.count++, s.score += peak_score(c.b) + c.score;
        } else if (s.part[A] < 0) {
          s.part[A] = c.a, s.count++, s.score += peak_score(c.a) + c.score;
        }
      } else if (found.size() == 2) {
        Subset& s1 = people[found[0]];
        Subset& s2 = people[found[1]];
        bool disjoint = true;
        for (int p = 0; p < parts; ++p) disjoint = disjoint && !(s1.part[p] >= 0 && s2.part[p] >= 0);
        if (disjoint) {
          for (int p = 0; p < parts; ++p)
            if (s2.part[p] >= 0) s1.part[p] = s2.part[p];
          s1.count += s2.count, s1.score += s2.score + c.score;
          people.erase(people.begin() + found[1]);
        } else if (s1.part[B] < 0) {
          s1.part[B] = c.b, s1.count++, s1.score += peak_score(c.b) + c.score;
        }
      } else if (found.empty()) {
        Subset s;
        s.part.fill(-1);
        s.part[A] = c.a, s.part[B] = c.b, s.count = 2;
        s.score = peak_score(c.a) + peak_score(c.b) + c.score;
        people.push_back(s);
      }
    }
  }
  std::vector<Person> out;
  for (const Subset& s : people) {
    if (s.count < o.min_parts) continue;
    float mean = 0;
    Person p;
    for (int q = 0; q < parts; ++q) {
      if (s.part[q] < 0) continue;
      const Peak& pk = all[s.part[q]];
      // Map pixel centres to image pixels.
      p.kp[q] = {float((pk.x + 0.5) * sx - 0.5), float((pk.y + 0.5) * sy - 0.5), std::min(1.0f, pk.score)};
      mean += pk.score;
    }
    mean /= s.count;
    if (mean < o.min_mean_score) continue;
    p.score = mean;
    out.push_back(p);
  }
  return out;
}

}  // namespace grove::pose
