// One training iteration as a metrics row (metrics.jsonl, TensorBoard: the statistics, the
// smoothed return and throughput, time/ phase durations, reward/ components, train/ diagnostics)
// and back: a resume rebuilds the plot history from the logged rows.
#pragma once

#include "engine/learn/algorithm.h"
#include "engine/learn/metrics_log.h"
#include "engine/learn/trainer.h"

namespace grove::learn {

// The row of iteration `s`, stamped with the wall clock now.
MetricsRow make_row(const IterationStats& s, const TrainerStats& t);
// The statistics a logged row holds (timings and throughput are not restored).
IterationStats from_row(const MetricsRow& r);

}  // namespace grove::learn
