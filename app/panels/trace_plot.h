// TracePlot: a plot worth reading (issue 18) — several traces over one x axis (sim seconds,
// training iterations), tick labels on both axes, a legend whose entries toggle their trace,
// a hover read-out of every trace at the pointer, wheel zoom onto the newest samples, pause
// (the traces freeze while the data keeps coming) and a draggable bottom edge. Dear ImGui
// 1.86 in Debian has no ImPlot, so it draws with ImDrawList.
#pragma once

#include <string>
#include <vector>

#include "app/studio/core/studio_state.h"

namespace grove::panels {

struct Trace {
  std::string name;                       // legend text
  const studio::Ring* values = nullptr;   // newest last; aligned with x from the newest end
  std::string tooltip;                    // full name, shown on hover of the legend entry
};

// UI-local state of one plot (keep one per plot between frames).
struct TracePlotUi {
  float height = 0.0f;   // 0: the default height; the bottom edge drags it
  bool paused = false;
  int shown = 0;         // newest samples shown; 0: all
  std::vector<std::string> hidden;        // legend names switched off
  std::vector<float> frozen_x;            // the data as it was when paused
  std::vector<std::vector<float>> frozen_y;
};

// x: the samples' x values (null: sample numbers). Traces may be shorter than x (started later).
void TracePlot(const char* id, const char* x_label, const studio::Ring* x, const std::vector<Trace>& traces,
               TracePlotUi& ui, float default_height);

}  // namespace grove::panels
