// FrameStats: frame times of the UI loop for `--frames N --report ui.json`.
#pragma once

#include <string>
#include <vector>

namespace grove::studio {

struct FrameSummary {
  int frames = 0;        // measured frames (after warm-up)
  int warmup = 0;        // frames ignored at the start (window mapping, font atlas, first upload)
  double mean_ms = 0, p50_ms = 0, p95_ms = 0, p99_ms = 0, max_ms = 0, min_ms = 0;
  double fps = 0;        // frames / wall time over the measured frames
  // CPU time of the UI thread per frame (CLOCK_THREAD_CPUTIME_ID): what a frame costs when
  // the thread has a core to itself; wall times also include waiting for the CPU.
  double cpu_mean_ms = 0, cpu_p95_ms = 0;
  double cpu_bound_fps = 0;  // 1000 / cpu_mean_ms
};

class FrameStats {
 public:
  explicit FrameStats(int warmup = 10) : warmup_(warmup) {}
  // Records one frame's wall duration in seconds (and its UI-thread CPU seconds, if >= 0).
  void add(double seconds, double cpu_seconds = -1.0);
  int count() const { return static_cast<int>(times_.size()); }
  FrameSummary summary() const;

 private:
  int warmup_;
  int seen_ = 0;
  std::vector<double> times_;
  std::vector<double> cpu_;
};

// CPU seconds the calling thread has used so far.
double thread_cpu_seconds();

// The percentile (0..100) of `values` by linear interpolation; 0 for an empty list.
double percentile(std::vector<double> values, double p);

// JSON text of the summary plus free-form context (window size, whether training ran, ...).
std::string report_json(const FrameSummary& s, int width, int height, const std::string& gl_renderer,
                        bool training_running, long long training_iterations);

}  // namespace grove::studio
