// The atlas layout rule and the split of an atlas read-back into frames (no GL).
#include <gtest/gtest.h>

#include "render/atlas.h"

using namespace grove::render;

TEST(Atlas, SmallFramesAreTiledLargeOnesAreNot) {
  AtlasLayout a = atlas_layout(160, 224, 224, 2048);
  EXPECT_EQ(a.cols, 9);
  EXPECT_EQ(a.rows, 9);
  a = atlas_layout(5, 224, 224, 2048);  // fewer frames than a row: one row of five
  EXPECT_EQ(a.cols, 5);
  EXPECT_EQ(a.rows, 1);
  a = atlas_layout(20, 224, 224, 2048);
  EXPECT_EQ(a.cols, 9);
  EXPECT_EQ(a.rows, 3);
  a = atlas_layout(160, 640, 480, 2048);  // 2048 / 640 < 4: one frame at a time
  EXPECT_EQ(a.per_atlas(), 1);
  a = atlas_layout(1, 64, 64, 2048);
  EXPECT_EQ(a.per_atlas(), 1);
}

TEST(Atlas, SplitPutsEachTileInItsFrameTopRowFirst) {
  // 3 columns x 2 rows of 2x2 tiles; pixel value = 10 * tile + 2 * gl_row + column in the tile.
  const int w = 2, h = 2, cols = 3, count = 5, aw = cols * w, ah = 2 * h;
  std::vector<uint8_t> rgba(size_t(aw) * ah * 4, 0);
  for (int k = 0; k < count; ++k)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int ax = (k % cols) * w + x, ay = (k / cols) * h + y;
        uint8_t* p = &rgba[(size_t(ay) * aw + ax) * 4];
        p[0] = uint8_t(10 * k + 2 * y + x);
        p[1] = uint8_t(100 + k);
        p[2] = 7;
        p[3] = 255;
      }
  std::vector<grove::reward::Image> out;
  split_atlas(rgba, aw, cols, count, w, h, out);
  ASSERT_EQ(out.size(), 5u);
  for (int k = 0; k < count; ++k) {
    ASSERT_EQ(out[k].width, 2);
    ASSERT_EQ(out[k].rgb.size(), 12u);
    // Image row 0 is the tile's top row: GL row h - 1.
    EXPECT_EQ(out[k].rgb[0], 10 * k + 2 * (h - 1)) << k;
    EXPECT_EQ(out[k].rgb[3], 10 * k + 2 * (h - 1) + 1) << k;
    EXPECT_EQ(out[k].rgb[6], 10 * k) << k;
    EXPECT_EQ(out[k].rgb[1], 100 + k) << k;
    EXPECT_EQ(out[k].rgb[2], 7) << k;
  }
}
