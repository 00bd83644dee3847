// Contact sheets: frames laid out in a grid with a caption under each, and side-by-side
// style comparisons (one row per pose, one column per style).
#pragma once

#include <string>
#include <vector>

#include "engine/reward/frame_source.h"

namespace grove::render {

struct SheetCell {
  reward::Image image;
  std::string caption;
};

// columns <= 0 picks a near-square grid. Cells may differ in size: each is fitted into the
// largest cell size. Empty input -> std::invalid_argument.
reward::Image contact_sheet(const std::vector<SheetCell>& cells, int columns = 0, const std::string& title = "");

// Frames of the same pose in different styles next to each other, captioned by style.
reward::Image side_by_side(const std::vector<reward::Image>& frames, const std::vector<std::string>& captions);

}  // namespace grove::render
