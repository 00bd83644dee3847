// Batch atlases: many small frames drawn side by side in one framebuffer and read back at
// once (llvmpipe pays a full pipeline flush per read-back). The layout rule and the split of
// the read-back pixels into frames; no GL here, so both are tested directly.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/reward/frame_source.h"

namespace grove::render {

struct AtlasLayout {
  int cols = 1, rows = 1;  // tiles per atlas (1 x 1: frames go one at a time)
  int per_atlas() const { return cols * rows; }
};

// Tiles for n frames of w x h in an atlas of at most side x side pixels. Frames larger than a
// quarter of the side are not tiled: measured (grove bench render), 224x224 sim frames gain
// ~17% from a 2048 atlas while 640x480 ones lost ~20% (bigger bins, more clearing).
AtlasLayout atlas_layout(int n, int w, int h, int side);

// Splits the RGBA read-back of an atlas (GL order: bottom row first, atlas_w pixels per row)
// into `count` RGB frames of w x h, top row first, tile k at column k % cols, row k / cols
// counted from the bottom.
void split_atlas(const std::vector<uint8_t>& rgba, int atlas_w, int cols, int count, int w, int h,
                 std::vector<reward::Image>& out);

}  // namespace grove::render
