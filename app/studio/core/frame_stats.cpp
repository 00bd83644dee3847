#include "app/studio/core/frame_stats.h"

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <numeric>

namespace grove::studio {

void FrameStats::add(double seconds, double cpu_seconds) {
  if (seen_++ < warmup_) return;
  times_.push_back(seconds);
  if (cpu_seconds >= 0) cpu_.push_back(cpu_seconds);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  double pos = std::clamp(p, 0.0, 100.0) / 100.0 * (v.size() - 1);
  size_t lo = static_cast<size_t>(pos);
  size_t hi = std::min(lo + 1, v.size() - 1);
  double f = pos - lo;
  return v[lo] * (1 - f) + v[hi] * f;
}

FrameSummary FrameStats::summary() const {
  FrameSummary s;
  s.frames = count();
  s.warmup = std::min(seen_, warmup_);
  if (times_.empty()) return s;
  double total = std::accumulate(times_.begin(), times_.end(), 0.0);
  s.mean_ms = 1e3 * total / times_.size();
  s.p50_ms = 1e3 * percentile(times_, 50);
  s.p95_ms = 1e3 * percentile(times_, 95);
  s.p99_ms = 1e3 * percentile(times_, 99);
  s.max_ms = 1e3 * *std::max_element(times_.begin(), times_.end());
  s.min_ms = 1e3 * *std::min_element(times_.begin(), times_.end());
  s.fps = total > 0 ? times_.size() / total : 0.0;
  if (!cpu_.empty()) {
    s.cpu_mean_ms = 1e3 * std::accumulate(cpu_.begin(), cpu_.end(), 0.0) / cpu_.size();
    s.cpu_p95_ms = 1e3 * percentile(cpu_, 95);
    s.cpu_bound_fps = s.cpu_mean_ms > 0 ? 1e3 / s.cpu_mean_ms : 0.0;
  }
  return s;
}

std::string report_json(const FrameSummary& s, int width, int height, const std::string& gl_renderer,
                        bool training_running, long long training_iterations) {
  nlohmann::json j;
  j["frames"] = s.frames;
  j["warmup_frames"] = s.warmup;
  j["frame_ms"] = {{"mean", s.mean_ms}, {"p50", s.p50_ms}, {"p95", s.p95_ms},
                   {"p99", s.p99_ms},   {"max", s.max_ms}, {"min", s.min_ms}};
  j["fps"] = s.fps;
  j["ui_thread_cpu_ms"] = {{"mean", s.cpu_mean_ms}, {"p95", s.cpu_p95_ms}};
  j["cpu_bound_fps"] = s.cpu_bound_fps;
  j["width"] = width;
  j["height"] = height;
  j["gl_renderer"] = gl_renderer;
  j["training_running"] = training_running;
  j["training_iterations"] = training_iterations;
  return j.dump(2) + "\n";
}

}  // namespace grove::studio
