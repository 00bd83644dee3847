// Line plots as images (OpenCV drawing, no GL): training curves and reward
// components for run reports. Non-finite points are skipped, not drawn as zero.
#pragma once

#include <string>
#include <vector>

#include "engine/reward/frame_source.h"

namespace grove::render {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 800, height = 450;
  std::vector<PlotSeries> series;
};

// Throws std::invalid_argument when there is nothing finite to draw.
reward::Image line_plot(const PlotSpec& spec);

}  // namespace grove::render
