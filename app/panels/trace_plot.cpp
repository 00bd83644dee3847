#include "app/panels/trace_plot.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/panels/panels.h"
#include "app/studio/core/plot_axis.h"

namespace grove::panels {
namespace {

// Distinct on a dark background; the total (drawn first by callers) gets white.
ImU32 trace_color(size_t i) {
  static const ImU32 palette[] = {
      IM_COL32(240, 240, 240, 255), IM_COL32(86, 180, 233, 255), IM_COL32(230, 159, 0, 255),
      IM_COL32(0, 158, 115, 255),   IM_COL32(240, 228, 66, 255), IM_COL32(213, 94, 0, 255),
      IM_COL32(204, 121, 167, 255), IM_COL32(120, 200, 120, 255), IM_COL32(170, 140, 255, 255),
      IM_COL32(255, 130, 130, 255), IM_COL32(140, 210, 210, 255), IM_COL32(200, 200, 120, 255)};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

bool is_hidden(const TracePlotUi& ui, const std::string& name) {
  return std::find(ui.hidden.begin(), ui.hidden.end(), name) != ui.hidden.end();
}

// The legend: one chip per trace, wrapped to the width; a click toggles the trace.
void Legend(const std::vector<Trace>& traces, TracePlotUi& ui) {
  const float sq = ImGui::GetTextLineHeight() * 0.7f;
  if (ImGui::SmallButton(ui.paused ? "resume" : "pause")) ui.paused = !ui.paused;
  for (size_t i = 0; i < traces.size(); ++i) {
    const Trace& t = traces[i];
    const ImVec2 ts = ImGui::CalcTextSize(t.name.c_str());
    const float w = sq + 4 + ts.x;
    SameLineIfFits(w);
    ImGui::PushID(static_cast<int>(i));
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const bool hidden = is_hidden(ui, t.name);
    if (ImGui::InvisibleButton("##legend", ImVec2(w, ImGui::GetTextLineHeight()))) {
      if (hidden) ui.hidden.erase(std::find(ui.hidden.begin(), ui.hidden.end(), t.name));
      else ui.hidden.push_back(t.name);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n(click to %s)", t.tooltip.empty() ? t.name.c_str() : t.tooltip.c_str(),
                        hidden ? "show" : "hide");
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float y = p.y + (ImGui::GetTextLineHeight() - sq) * 0.5f;
    const ImU32 c = trace_color(i);
    if (hidden) dl->AddRect(ImVec2(p.x, y), ImVec2(p.x + sq, y + sq), c);
    else dl->AddRectFilled(ImVec2(p.x, y), ImVec2(p.x + sq, y + sq), c);
    dl->AddText(ImVec2(p.x + sq + 4, p.y), hidden ? IM_COL32(130, 130, 130, 255) : IM_COL32(220, 220, 220, 255),
                t.name.c_str());
    ImGui::PopID();
  }
}

}  // namespace

void TracePlot(const char* id, const char* x_label, const studio::Ring* x, const std::vector<Trace>& traces,
               TracePlotUi& ui, float default_height) {
  ImGui::PushID(id);
  // ---- data: live, or frozen while paused ----
  if (ui.paused && ui.frozen_y.size() != traces.size()) {
    ui.frozen_x = x ? x->values() : std::vector<float>{};
    ui.frozen_y.clear();
    for (const auto& t : traces) ui.frozen_y.push_back(t.values ? t.values->values() : std::vector<float>{});
  }
  if (!ui.paused) {
    ui.frozen_y.clear();
    ui.frozen_x.clear();
  }
  std::vector<float> xs = ui.paused ? ui.frozen_x : (x ? x->values() : std::vector<float>{});
  std::vector<std::vector<float>> ys;
  for (size_t i = 0; i < traces.size(); ++i)
    ys.push_back(ui.paused ? ui.frozen_y[i] : (traces[i].values ? traces[i].values->values() : std::vector<float>{}));
  size_t n = xs.size();
  for (const auto& y : ys) n = std::max(n, y.size());
  if (!x || xs.size() < n) {  // sample numbers where no x was given (or it is shorter)
    std::vector<float> idx(n);
    for (size_t i = 0; i < n; ++i) idx[i] = static_cast<float>(i);
    if (!x) xs = idx;
    else xs.insert(xs.begin(), idx.begin(), idx.begin() + static_cast<long>(n - xs.size()));
  }
  const size_t shown = ui.shown > 1 ? std::min(n, static_cast<size_t>(ui.shown)) : n;
  const size_t first = n - shown;  // index into xs of the oldest sample shown

  Legend(traces, ui);

  // ---- ranges over what is shown ----
  double ylo = 1e300, yhi = -1e300;
  for (size_t i = 0; i < ys.size(); ++i) {
    if (is_hidden(ui, traces[i].name)) continue;
    const auto& y = ys[i];
    const size_t off = n - y.size();  // y[k] sits at xs[off + k]
    for (size_t k = (first > off ? first - off : 0); k < y.size(); ++k)
      if (std::isfinite(y[k])) {
        ylo = std::min(ylo, double(y[k]));
        yhi = std::max(yhi, double(y[k]));
      }
  }
  const bool empty = ylo > yhi;
  if (empty) ylo = 0, yhi = 1;
  const float h = std::max(40.0f, ui.height > 0 ? ui.height : default_height);
  const float w = std::max(80.0f, ImGui::GetContentRegionAvail().x);
  const float lh = ImGui::GetTextLineHeight();
  const studio::AxisTicks yt = studio::nice_ticks(ylo, yhi, std::max(2, static_cast<int>(h / (2.2f * lh))));
  float label_w = 0;
  for (double v : yt.values) label_w = std::max(label_w, ImGui::CalcTextSize(studio::tick_label(v, yt.step).c_str()).x);
  const double xlo = n ? xs[first] : 0.0, xhi = n ? xs[n - 1] : 1.0;

  // ---- frame ----
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##plot", ImVec2(w, h));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 a(p0.x + label_w + 6, p0.y + 2), b(p0.x + w - 2, p0.y + h - lh - 4);  // plot area
  dl->AddRectFilled(a, b, IM_COL32(24, 26, 30, 255));
  dl->AddRect(a, b, IM_COL32(90, 90, 100, 255));
  auto sx = [&](double v) { return a.x + float((v - xlo) / std::max(1e-12, xhi - xlo)) * (b.x - a.x); };
  auto sy = [&](double v) { return b.y - float((v - yt.lo) / std::max(1e-12, yt.hi - yt.lo)) * (b.y - a.y); };
  // y grid and labels
  for (double v : yt.values) {
    const float y = sy(v);
    dl->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), IM_COL32(60, 62, 70, 255));
    const std::string s = studio::tick_label(v, yt.step);
    const float tw = ImGui::CalcTextSize(s.c_str()).x;
    dl->AddText(ImVec2(a.x - 4 - tw, y - lh * 0.5f), IM_COL32(170, 170, 170, 255), s.c_str());
  }
  // x ticks and labels (the unit at the right end)
  const float unit_w = ImGui::CalcTextSize(x_label).x;
  if (n > 1 && xhi > xlo) {
    const studio::AxisTicks xt = studio::nice_ticks(xlo, xhi, std::max(2, static_cast<int>((b.x - a.x - unit_w) / 70)));
    for (double v : xt.values) {
      if (v < xlo - 1e-9 || v > xhi + 1e-9) continue;
      const float xx = sx(v);
      dl->AddLine(ImVec2(xx, b.y), ImVec2(xx, b.y + 3), IM_COL32(150, 150, 150, 255));
      dl->AddLine(ImVec2(xx, a.y), ImVec2(xx, b.y), IM_COL32(45, 47, 54, 255));
      const std::string s = studio::tick_label(v, xt.step);
      const float tw = ImGui::CalcTextSize(s.c_str()).x;
      const float lx = std::clamp(xx - tw * 0.5f, a.x, b.x - unit_w - tw - 8);
      dl->AddText(ImVec2(lx, b.y + 3), IM_COL32(170, 170, 170, 255), s.c_str());
    }
  }
  dl->AddText(ImVec2(b.x - unit_w, b.y + 3), IM_COL32(130, 130, 130, 255), x_label);
  if (empty) {
    const char* msg = "no data yet";
    const ImVec2 ts = ImGui::CalcTextSize(msg);
    dl->AddText(ImVec2((a.x + b.x - ts.x) * 0.5f, (a.y + b.y - ts.y) * 0.5f), IM_COL32(130, 130, 130, 255), msg);
  }
  // ---- traces (one point per pixel column at most) ----
  dl->PushClipRect(a, b, true);
  const size_t stride = std::max<size_t>(1, shown / std::max<size_t>(1, static_cast<size_t>(b.x - a.x)));
  for (size_t i = 0; i < ys.size(); ++i) {
    if (is_hidden(ui, traces[i].name)) continue;
    const auto& y = ys[i];
    const size_t off = n - y.size();
    std::vector<ImVec2> pts;
    for (size_t k = (first > off ? first - off : 0); k < y.size(); k += stride)
      if (std::isfinite(y[k])) pts.emplace_back(sx(xs[off + k]), sy(y[k]));
    if (!y.empty() && std::isfinite(y.back())) pts.emplace_back(sx(xs[n - 1]), sy(y.back()));
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), trace_color(i), 0, 1.5f);
  }
  dl->PopClipRect();
  // ---- hover read-out, wheel zoom ----
  if (hovered && n > 0) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.MouseWheel != 0.0f) {
      const int cur = static_cast<int>(shown);
      ui.shown = std::clamp(static_cast<int>(cur * (io.MouseWheel > 0 ? 0.75f : 1.34f)), 10, static_cast<int>(n));
      if (ui.shown >= static_cast<int>(n)) ui.shown = 0;
    }
    const float mx = std::clamp(io.MousePos.x, a.x, b.x);
    const double xv = xlo + (mx - a.x) / std::max(1.0f, b.x - a.x) * (xhi - xlo);
    size_t k = first;
    for (size_t j = first; j < n; ++j)
      if (std::abs(xs[j] - xv) < std::abs(xs[k] - xv)) k = j;
    dl->AddLine(ImVec2(sx(xs[k]), a.y), ImVec2(sx(xs[k]), b.y), IM_COL32(200, 200, 200, 120));
    ImGui::BeginTooltip();
    ImGui::Text("%s %.3f", x_label, xs[k]);
    for (size_t i = 0; i < ys.size(); ++i) {
      const size_t off = n - ys[i].size();
      if (k < off || is_hidden(ui, traces[i].name)) continue;
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(trace_color(i)), "%s  %.4f", traces[i].name.c_str(),
                         ys[i][k - off]);
    }
    ImGui::TextDisabled("wheel: zoom   drag the bottom edge: resize");
    ImGui::EndTooltip();
  }
  // ---- bottom edge: drag to resize ----
  ImGui::InvisibleButton("##resize", ImVec2(w, 5));
  if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
    dl->AddLine(ImVec2(p0.x, p0.y + h + 2), ImVec2(p0.x + w, p0.y + h + 2), IM_COL32(150, 150, 160, 255), 2.0f);
  }
  if (ImGui::IsItemActive()) ui.height = std::clamp(h + ImGui::GetIO().MouseDelta.y, 40.0f, 600.0f);
  ImGui::PopID();
}

}  // namespace grove::panels
