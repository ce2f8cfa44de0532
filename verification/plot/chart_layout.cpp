#include "plot/chart_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot/text.hpp"

namespace mpo::plot {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Bounds {
  double lo = inf, hi = -inf;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool any() const { return lo <= hi; }
};

void check_series(const Panel& panel) {
  for (const Series& s : panel.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("plot: panel '" + panel.title + "', series '" + s.label + "': x has " +
                                  std::to_string(s.x.size()) + " values, y " + std::to_string(s.y.size()));
    }
  }
}

Range shared_x_range(const LineFigure& figure) {
  Bounds b;
  for (const Panel& p : figure.panels)
    for (const Series& s : p.series)
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.y[i])) b.add(s.x[i]);
  if (!b.any()) return {0, 1};
  return b.hi > b.lo ? Range{b.lo, b.hi} : padded_range(b.lo, b.hi, 0);
}

// The y range from the data (and reference lines), padded; fixed ends override.
Range panel_y_range(const Panel& panel, bool& empty) {
  Bounds b;
  for (const Series& s : panel.series)
    for (std::size_t i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.x[i])) b.add(s.y[i]);
  empty = !b.any();
  for (const ReferenceLine& r : panel.reference_lines) b.add(r.y);
  Range range{0, 1};
  if (b.any()) {
    if (panel.symmetric_y) b.hi = std::max(std::abs(b.lo), std::abs(b.hi)), b.lo = -b.hi;
    range = padded_range(b.lo, b.hi, 0.06);
  }
  if (panel.y_min) range.lo = *panel.y_min;
  if (panel.y_max) range.hi = *panel.y_max;
  if (!(range.hi > range.lo)) {
    throw std::invalid_argument("plot: panel '" + panel.title + "': y range [" + std::to_string(range.lo) +
                                ", " + std::to_string(range.hi) + "] is empty (check y_min and y_max)");
  }
  return range;
}

int widest_label(const Ticks& ticks) {
  int widest = 0;
  for (double v : ticks.values) widest = std::max(widest, default_font().measure(format_tick(v, ticks.step), style::tick_px).width);
  return widest;
}

// How many samples of the panel's curves fall inside `box` (legend placement cost).
std::size_t points_inside(const Panel& panel, const PanelGeometry& g, const Rect& box) {
  std::size_t count = 0;
  for (const Series& s : panel.series) {
    const std::size_t stride = std::max<std::size_t>(1, s.x.size() / 20000);
    for (std::size_t i = 0; i < s.x.size(); i += stride) {
      const float px = g.x_px(s.x[i]), py = g.y_px(s.y[i]);
      if (std::isfinite(s.y[i]) && box.contains(px, py)) count += stride;
      if (i + stride >= s.x.size() || !std::isfinite(s.y[i + stride])) continue;
      const float qx = g.x_px(s.x[i + stride]), qy = g.y_px(s.y[i + stride]);
      const int steps = std::min(200, static_cast<int>(std::hypot(qx - px, qy - py) / 4));
      for (int k = 1; k < steps; ++k) {
        const float f = static_cast<float>(k) / static_cast<float>(steps);
        if (box.contains(px + f * (qx - px), py + f * (qy - py))) ++count;
      }
    }
  }
  return count;
}

// The corner of the plot area where the legend hides the fewest data points.
std::optional<Rect> place_legend(const Panel& panel, const PanelGeometry& g) {
  int widest = 0, rows = 0;
  for (const Series& s : panel.series) {
    if (s.label.empty()) continue;
    widest = std::max(widest, default_font().measure(s.label, style::tick_px).width);
    ++rows;
  }
  if (rows == 0) return std::nullopt;
  const float w = style::legend_pad * 2 + style::legend_swatch + 8 + static_cast<float>(widest);
  const float h = style::legend_pad * 2 + style::legend_row * static_cast<float>(rows) - 4;
  const float inset = 8;
  const float l = g.plot.left + inset, r = g.plot.right - inset - w;
  const float t = g.plot.top + inset, b = g.plot.bottom - inset - h;
  const Rect corners[4] = {{r, t, r + w, t + h}, {l, t, l + w, t + h}, {r, b, r + w, b + h}, {l, b, l + w, b + h}};
  std::size_t best = 0, best_cost = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t cost = points_inside(panel, g, corners[i]);
    if (cost < best_cost) best = i, best_cost = cost;
  }
  return corners[best];
}

}  // namespace

float PanelGeometry::x_px(double value) const {
  return plot.left + static_cast<float>((value - x.lo) / (x.hi - x.lo)) * (plot.right - plot.left);
}

float PanelGeometry::y_px(double value) const {
  return plot.bottom - static_cast<float>((value - y.lo) / (y.hi - y.lo)) * (plot.bottom - plot.top);
}

float BarLayout::x_px(double value) const {
  return plot.left + static_cast<float>((value - x.lo) / (x.hi - x.lo)) * (plot.right - plot.left);
}

LineLayout layout(const LineFigure& figure) {
  LineLayout out;
  out.width = std::max(200, figure.width_px);
  const Range x = shared_x_range(figure);
  int widest = 0;
  for (const Panel& panel : figure.panels) {
    check_series(panel);
    PanelGeometry g;
    g.x = x;
    g.y = panel_y_range(panel, g.empty);
    out.panels.push_back(g);
  }
  const int block = std::max(120, figure.panel_height_px);
  const float plot_height = static_cast<float>(block - 26 - 34);
  for (PanelGeometry& g : out.panels) {
    g.y_ticks = nice_ticks(g.y, std::max(3, static_cast<int>(plot_height / 45)));
    widest = std::max(widest, widest_label(g.y_ticks));
  }
  const float left = static_cast<float>(12 + style::label_px + 14 + widest + 10);
  const float right = static_cast<float>(out.width - 24);
  float top = figure.title.empty() ? 8.0f : 44.0f;
  for (std::size_t i = 0; i < out.panels.size(); ++i) {
    PanelGeometry& g = out.panels[i];
    g.plot = {left, top + 26, right, top + 26 + plot_height};
    g.x_ticks = nice_ticks(g.x, std::max(3, static_cast<int>((right - left) / 110)));
    g.legend = place_legend(figure.panels[i], g);
    top += static_cast<float>(block);
  }
  out.height = static_cast<int>(top) + (figure.x_label.empty() ? 4 : 28);
  return out;
}

BarLayout layout(const BarFigure& figure) {
  if (figure.labels.size() != figure.values.size() ||
      (!figure.colors.empty() && figure.colors.size() != figure.values.size())) {
    throw std::invalid_argument("plot: bar figure '" + figure.title + "': " + std::to_string(figure.labels.size()) +
                                " labels, " + std::to_string(figure.values.size()) + " values, " +
                                std::to_string(figure.colors.size()) + " colors (colors: none or one per bar)");
  }
  BarLayout out;
  out.width = std::max(200, figure.width_px);
  out.row_height = static_cast<float>(std::max(8, figure.row_height_px));
  Bounds b;
  b.add(0);
  for (double v : figure.values) b.add(v);
  for (const ReferenceLine& r : figure.reference_lines) b.add(r.y);
  out.x = padded_range(b.lo, b.hi, 0.04);
  if (b.lo == 0 && b.hi > 0) out.x.lo = 0;  // bars start at the axis
  int widest = 0;
  for (const std::string& label : figure.labels) widest = std::max(widest, default_font().measure(label, style::tick_px).width);
  const float top = (figure.title.empty() ? 8.0f : 44.0f) + (figure.reference_lines.empty() ? 0.0f : 22.0f);
  const float rows = static_cast<float>(std::max<std::size_t>(1, figure.values.size()));
  out.plot = {static_cast<float>(16 + widest + 10), top, static_cast<float>(out.width - 24), top + rows * out.row_height};
  out.x_ticks = nice_ticks(out.x, std::max(3, static_cast<int>((out.plot.right - out.plot.left) / 110)));
  out.height = static_cast<int>(out.plot.bottom) + 30 + (figure.x_label.empty() ? 4 : 26);
  return out;
}

}  // namespace mpo::plot
