#include "render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace grove::render {

namespace {

// A distinct colour per series (BGR), cycling.
cv::Scalar colour(size_t i) {
  static const cv::Scalar k[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148},
                                 {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  return k[i % (sizeof k / sizeof k[0])];
}

std::string tick(double v) {
  char buf[32];
  double a = std::abs(v);
  if (a != 0 && (a >= 1e4 || a < 1e-2)) std::snprintf(buf, sizeof buf, "%.1e", v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

reward::Image line_plot(const PlotSpec& spec) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : spec.series)
    for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      }
  if (!(x0 <= x1)) throw std::invalid_argument("plot '" + spec.title + "': no finite points");
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;

  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 20, top = 40, bottom = 50;
  const int pw = spec.width - left - right, ph = spec.height - top - bottom;
  auto px = [&](double x) { return left + static_cast<int>((x - x0) / (x1 - x0) * pw); };
  auto py = [&](double y) { return top + ph - static_cast<int>((y - y0) / (y1 - y0) * ph); };
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Grid and ticks.
  for (int k = 0; k <= 4; ++k) {
    double yv = y0 + (y1 - y0) * k / 4.0, xv = x0 + (x1 - x0) * k / 4.0;
    cv::line(img, {left, py(yv)}, {left + pw, py(yv)}, cv::Scalar(230, 230, 230), 1);
    cv::line(img, {px(xv), top}, {px(xv), top + ph}, cv::Scalar(230, 230, 230), 1);
    cv::putText(img, tick(yv), {5, py(yv) + 4}, font, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
    cv::putText(img, tick(xv), {px(xv) - 15, top + ph + 18}, font, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {left + pw, top + ph}, cv::Scalar(90, 90, 90), 1);
  cv::putText(img, spec.title, {left, 25}, font, 0.6, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  cv::putText(img, spec.x_label, {left + pw / 2 - 30, spec.height - 10}, font, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  cv::putText(img, spec.y_label, {5, top - 8}, font, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  // Series, then a legend in the top-right corner.
  for (size_t s = 0; s < spec.series.size(); ++s) {
    const auto& sr = spec.series[s];
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() >= 2) cv::polylines(img, run, false, colour(s), 2, cv::LINE_AA);
      else if (run.size() == 1) cv::circle(img, run[0], 2, colour(s), cv::FILLED);
      run.clear();
    };
    for (size_t i = 0; i < std::min(sr.x.size(), sr.y.size()); ++i) {
      if (std::isfinite(sr.x[i]) && std::isfinite(sr.y[i])) run.push_back({px(sr.x[i]), py(sr.y[i])});
      else flush();
    }
    flush();
    int ly = top + 15 + static_cast<int>(s) * 16;
    cv::line(img, {left + pw - 170, ly - 4}, {left + pw - 150, ly - 4}, colour(s), 2);
    cv::putText(img, sr.name.substr(0, 24), {left + pw - 145, ly}, font, 0.4, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  }
  reward::Image out;
  out.width = spec.width;
  out.height = spec.height;
  out.rgb.resize(static_cast<size_t>(spec.width) * spec.height * 3);
  cv::Mat rgb(spec.height, spec.width, CV_8UC3, out.rgb.data());
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  return out;
}

}  // namespace grove::render
