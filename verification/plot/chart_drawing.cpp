#include "plot/chart_drawing.hpp"

#include <cmath>

#include "plot/clip.hpp"

namespace mpo::plot {

void draw_vertical(Renderer& renderer, float x, float top, float bottom, Color color) {
  const float column = std::floor(x);
  renderer.rectangle(column, top, column + 1, bottom, color);
}

void draw_horizontal(Renderer& renderer, float y, float left, float right, Color color) {
  const float row = std::floor(y);
  renderer.rectangle(left, row, right, row + 1, color);
}

void draw_axes(Renderer& renderer, const Rect& plot, const std::vector<float>& x_ticks,
               const std::vector<float>& y_ticks) {
  for (float x : x_ticks) draw_vertical(renderer, x, plot.top, plot.bottom, style::grid);
  for (float y : y_ticks) draw_horizontal(renderer, y, plot.left, plot.right, style::grid);
  const float l = plot.left - 1, r = plot.right + 1, t = plot.top - 1, b = plot.bottom + 1;
  renderer.rectangle(l, t, r, t + 1, style::axes);
  renderer.rectangle(l, b - 1, r, b, style::axes);
  renderer.rectangle(l, t, l + 1, b, style::axes);
  renderer.rectangle(r - 1, t, r, b, style::axes);
  for (float x : x_ticks) draw_vertical(renderer, x, b, b + 5, style::axes);
  for (float y : y_ticks) draw_horizontal(renderer, y, l - 5, l, style::axes);
}

void draw_curve(Renderer& renderer, const std::vector<float>& xy, const Rect& clip, Color color,
                float width_px, bool dashed) {
  for (const std::vector<float>& part : clip_polyline(xy, clip)) {
    if (!dashed) {
      renderer.polyline(part, color, width_px);
      continue;
    }
    for (const std::vector<float>& dash : dash_polyline(part, 7 + 2 * width_px, 5 + width_px)) {
      renderer.polyline(dash, color, width_px);
    }
  }
}

void draw_text(Image& image, const std::string& text, float x, float y, const TextStyle& style) {
  if (!text.empty()) default_font().draw(image, text, x, y, style);
}

void draw_x_tick_labels(Image& image, const Ticks& ticks, const std::vector<float>& px, float top) {
  TextStyle tick{style::tick_px, style::text, Align::center, Align::start, false};
  for (std::size_t i = 0; i < ticks.values.size(); ++i) {
    draw_text(image, format_tick(ticks.values[i], ticks.step), px[i], top, tick);
  }
}

}  // namespace mpo::plot
