#include "render/atlas.h"

#include <algorithm>

namespace grove::render {

AtlasLayout atlas_layout(int n, int w, int h, int side) {
  AtlasLayout a;
  if (n <= 1 || w <= 0 || h <= 0 || side / w < 4 || side / h < 4) return a;
  a.cols = std::clamp(side / w, 1, n);
  a.rows = std::clamp(side / h, 1, (n + a.cols - 1) / a.cols);
  return a;
}

void split_atlas(const std::vector<uint8_t>& rgba, int atlas_w, int cols, int count, int w, int h,
                 std::vector<reward::Image>& out) {
  for (int k = 0; k < count; ++k) {
    const int x0 = (k % cols) * w, y0 = (k / cols) * h;
    reward::Image img;
    img.width = w;
    img.height = h;
    img.rgb.resize(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y) {
      const uint8_t* src = &rgba[(size_t(y0 + h - 1 - y) * atlas_w + x0) * 4];
      uint8_t* dst = &img.rgb[size_t(y) * w * 3];
      for (int x = 0; x < w; ++x) dst[3 * x] = src[4 * x], dst[3 * x + 1] = src[4 * x + 1], dst[3 * x + 2] = src[4 * x + 2];
    }
    out.push_back(std::move(img));
  }
}

}  // namespace grove::render
