// BarFigure: one horizontal bar per row, labels on the left, the value axis at the bottom,
// reference lines vertical and labelled above the bars.
#include <cmath>

#include "plot/chart_drawing.hpp"
#include "plot/png_writer.hpp"
#include "plot/render_chart.hpp"

namespace mpo::plot {
namespace {

constexpr Color default_bar{70, 130, 180};

std::vector<float> tick_positions(const BarLayout& g) {
  std::vector<float> px;
  for (double v : g.x_ticks.values) px.push_back(g.x_px(v));
  return px;
}

void draw_bars_geometry(Renderer& renderer, const BarFigure& figure, const BarLayout& g) {
  draw_axes(renderer, g.plot, tick_positions(g), {});
  const float zero = g.x_px(0), half = 0.36f * g.row_height;
  for (std::size_t i = 0; i < figure.values.size(); ++i) {
    if (!std::isfinite(figure.values[i])) continue;
    const float end = g.x_px(figure.values[i]), y = g.row_center(i);
    const Color color = figure.colors.empty() ? default_bar : figure.colors[i];
    renderer.rectangle(std::min(zero, end), y - half, std::max(zero, end), y + half, color);
  }
  if (g.x.lo < 0) draw_vertical(renderer, zero, g.plot.top, g.plot.bottom, style::axes);
  for (const ReferenceLine& r : figure.reference_lines) {
    const float x = g.x_px(r.y);
    draw_curve(renderer, {x, g.plot.top, x, g.plot.bottom}, g.plot, r.color, 1.5f, true);
  }
}

void draw_bars_text(Image& image, const BarFigure& figure, const BarLayout& g) {
  TextStyle label{style::tick_px, style::text, Align::end, Align::center, false};
  for (std::size_t i = 0; i < figure.labels.size(); ++i) {
    draw_text(image, figure.labels[i], g.plot.left - 8, g.row_center(i), label);
    if (!std::isfinite(figure.values[i])) {
      draw_text(image, "n/a", g.x_px(0) + 4, g.row_center(i), {style::tick_px, {120, 120, 120}, Align::start, Align::center, false});
    }
  }
  draw_x_tick_labels(image, g.x_ticks, tick_positions(g), g.plot.bottom + 7);
  draw_text(image, figure.x_label, (g.plot.left + g.plot.right) / 2, g.plot.bottom + 28,
            {style::label_px, style::text, Align::center, Align::start, false});
  for (const ReferenceLine& r : figure.reference_lines) {
    draw_text(image, r.label, g.x_px(r.y), g.plot.top - 4, {style::tick_px, r.color, Align::center, Align::end, false});
  }
  if (figure.values.empty()) {
    draw_text(image, "no data", (g.plot.left + g.plot.right) / 2, g.row_center(0),
              {style::label_px, {120, 120, 120}, Align::center, Align::center, false});
  }
}

}  // namespace

Image render(const BarFigure& figure, Renderer& renderer) {
  const BarLayout g = layout(figure);
  renderer.begin(g.width, g.height, style::background);
  draw_bars_geometry(renderer, figure, g);
  Image image = renderer.finish();
  draw_text(image, figure.title, g.width / 2.0f, 12, {style::title_px, style::text, Align::center, Align::start, false});
  draw_bars_text(image, figure, g);
  return image;
}

void write_png(const BarFigure& figure, Renderer& renderer, const std::filesystem::path& png) {
  write_png(render(figure, renderer), png);
}

}  // namespace mpo::plot
