#include "render/contact_sheet.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/image_io.h"

namespace grove::render {

reward::Image contact_sheet(const std::vector<SheetCell>& cells, int columns, const std::string& title) {
  if (cells.empty()) throw std::invalid_argument("contact sheet needs at least one frame");
  int cw = 0, ch = 0;
  for (const auto& c : cells) cw = std::max(cw, c.image.width), ch = std::max(ch, c.image.height);
  if (cw <= 0 || ch <= 0) throw std::invalid_argument("contact sheet frames are empty");
  const int n = int(cells.size());
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(n))));
  columns = std::min(columns, n);
  const int rows = (n + columns - 1) / columns;
  const double font = std::clamp(cw / 400.0, 0.35, 1.0);
  int base = 0;
  const int text_h = cv::getTextSize("Ag", cv::FONT_HERSHEY_SIMPLEX, font, 1, &base).height + base + 8;
  const int pad = 6;
  const int title_h = title.empty() ? 0 : text_h + pad;
  int W = columns * (cw + pad) + pad, H = title_h + rows * (ch + text_h + pad) + pad;
  W += W % 2, H += H % 2;  // even sizes stay video-friendly
  cv::Mat sheet(H, W, CV_8UC3, cv::Scalar(32, 32, 32));
  if (!title.empty())
    cv::putText(sheet, title, {pad, pad + text_h - base - 4}, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(235, 235, 235),
                1, cv::LINE_AA);
  for (int i = 0; i < n; ++i) {
    const int x = pad + (i % columns) * (cw + pad), y = title_h + pad + (i / columns) * (ch + text_h + pad);
    const auto& img = cells[size_t(i)].image;
    if (img.width > 0 && img.height > 0) {
      cv::Mat bgr = to_bgr(img);
      bgr.copyTo(sheet(cv::Rect(x + (cw - img.width) / 2, y + (ch - img.height) / 2, img.width, img.height)));
    }
    std::string cap = cells[size_t(i)].caption;
    // Shorten captions that do not fit the cell.
    while (cap.size() > 3 && cv::getTextSize(cap, cv::FONT_HERSHEY_SIMPLEX, font, 1, &base).width > cw)
      cap = cap.substr(0, cap.size() - 4) + "..";
    cv::putText(sheet, cap, {x + 2, y + ch + text_h - base - 3}, cv::FONT_HERSHEY_SIMPLEX, font,
                cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
  }
  return from_bgr(sheet);
}

reward::Image side_by_side(const std::vector<reward::Image>& frames, const std::vector<std::string>& captions) {
  std::vector<SheetCell> cells;
  for (size_t i = 0; i < frames.size(); ++i) cells.push_back({frames[i], i < captions.size() ? captions[i] : ""});
  return contact_sheet(cells, int(cells.size()));
}

}  // namespace grove::render
