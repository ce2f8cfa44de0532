// LineFigure: stacked panels sharing the x axis. Geometry goes through the Renderer, then
// the text is drawn on the image it returns.
#include "plot/render_chart.hpp"

#include <cmath>

#include "plot/chart_drawing.hpp"
#include "plot/png_writer.hpp"

namespace mpo::plot {
namespace {

std::vector<float> x_positions(const PanelGeometry& g) {
  std::vector<float> px;
  for (double v : g.x_ticks.values) px.push_back(g.x_px(v));
  return px;
}

std::vector<float> y_positions(const PanelGeometry& g) {
  std::vector<float> px;
  for (double v : g.y_ticks.values) px.push_back(g.y_px(v));
  return px;
}

void draw_points(Renderer& renderer, const Series& s, const PanelGeometry& g) {
  const float half = std::max(1.5f, s.line_width_px);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    const float x = g.x_px(s.x[i]), y = g.y_px(s.y[i]);
    if (g.plot.contains(x, y)) renderer.rectangle(x - half, y - half, x + half, y + half, s.color);
  }
}

// The series as polylines broken at every NaN (a gap in the data is a gap in the curve).
void draw_series(Renderer& renderer, const Series& s, const PanelGeometry& g) {
  if (s.points) return draw_points(renderer, s, g);
  std::vector<float> run;
  auto flush = [&] {
    if (run.size() == 2) run.insert(run.end(), {run[0] + 0.5f, run[1]});  // a lone point: a dot
    if (run.size() >= 4) draw_curve(renderer, run, g.plot, s.color, s.line_width_px, s.dashed);
    run.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    run.push_back(g.x_px(s.x[i]));
    run.push_back(g.y_px(s.y[i]));
  }
  flush();
}

void draw_legend_box(Renderer& renderer, const Panel& panel, const Rect& box) {
  renderer.rectangle(box.left, box.top, box.right, box.bottom, style::axes);
  renderer.rectangle(box.left + 1, box.top + 1, box.right - 1, box.bottom - 1, style::background);
  float y = box.top + style::legend_pad + style::legend_row / 2 - 2;
  for (const Series& s : panel.series) {
    if (s.label.empty()) continue;
    const float x0 = box.left + style::legend_pad, x1 = x0 + style::legend_swatch;
    if (s.points) {
      const float half = std::max(2.5f, s.line_width_px + 1);
      renderer.rectangle((x0 + x1) / 2 - half, y - half, (x0 + x1) / 2 + half, y + half, s.color);
    } else {
      draw_curve(renderer, {x0, y, x1, y}, box, s.color, std::max(2.0f, s.line_width_px), s.dashed);
    }
    y += style::legend_row;
  }
}

void draw_panel_geometry(Renderer& renderer, const Panel& panel, const PanelGeometry& g) {
  draw_axes(renderer, g.plot, x_positions(g), y_positions(g));
  for (const ReferenceLine& r : panel.reference_lines) {
    const float y = g.y_px(r.y);
    draw_curve(renderer, {g.plot.left, y, g.plot.right, y}, g.plot, r.color, 1.5f, true);
  }
  for (const Series& s : panel.series) draw_series(renderer, s, g);
  if (g.legend) draw_legend_box(renderer, panel, *g.legend);
}

// Above the line at the right end; left instead when the legend sits there, below when the
// line runs along the top of the panel.
void draw_reference_label(Image& image, const ReferenceLine& r, const PanelGeometry& g) {
  const Rect& p = g.plot;
  const float y = g.y_px(r.y);
  if (y < p.top || y > p.bottom) return;
  const bool legend_there = g.legend && g.legend->right > p.right - 20 && y > g.legend->top - 20 &&
                            y < g.legend->bottom + 20;
  const bool below = y - p.top < 20;
  draw_text(image, r.label, legend_there ? p.left + 6 : p.right - 6, below ? y + 4 : y - 3,
            {style::tick_px, r.color, legend_there ? Align::start : Align::end, below ? Align::start : Align::end, false});
}

void draw_panel_text(Image& image, const Panel& panel, const PanelGeometry& g) {
  const Rect& p = g.plot;
  draw_text(image, panel.title, (p.left + p.right) / 2, p.top - 6,
            {style::panel_title_px, style::text, Align::center, Align::end, false});
  TextStyle tick{style::tick_px, style::text, Align::end, Align::center, false};
  const std::vector<float> ys = y_positions(g);
  for (std::size_t i = 0; i < ys.size(); ++i) {
    draw_text(image, format_tick(g.y_ticks.values[i], g.y_ticks.step), p.left - 9, ys[i], tick);
  }
  draw_x_tick_labels(image, g.x_ticks, x_positions(g), p.bottom + 7);
  draw_text(image, panel.y_label, 10, (p.top + p.bottom) / 2,
            {style::label_px, style::text, Align::center, Align::start, true});
  for (const ReferenceLine& r : panel.reference_lines) draw_reference_label(image, r, g);
  if (g.legend) {
    float y = g.legend->top + style::legend_pad + style::legend_row / 2 - 2;
    const float x = g.legend->left + style::legend_pad + style::legend_swatch + 8;
    for (const Series& s : panel.series) {
      if (s.label.empty()) continue;
      draw_text(image, s.label, x, y, {style::tick_px, style::text, Align::start, Align::center, false});
      y += style::legend_row;
    }
  }
  if (g.empty) {
    draw_text(image, "no data", (p.left + p.right) / 2, (p.top + p.bottom) / 2,
              {style::label_px, {120, 120, 120}, Align::center, Align::center, false});
  }
}

}  // namespace

Image render(const LineFigure& figure, Renderer& renderer) {
  const LineLayout layout_ = layout(figure);
  renderer.begin(layout_.width, layout_.height, style::background);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    draw_panel_geometry(renderer, figure.panels[i], layout_.panels[i]);
  }
  Image image = renderer.finish();
  draw_text(image, figure.title, layout_.width / 2.0f, 12,
            {style::title_px, style::text, Align::center, Align::start, false});
  for (std::size_t i = 0; i < figure.panels.size(); ++i) draw_panel_text(image, figure.panels[i], layout_.panels[i]);
  if (!layout_.panels.empty()) {
    const Rect& last = layout_.panels.back().plot;
    draw_text(image, figure.x_label, (last.left + last.right) / 2, last.bottom + 30,
              {style::label_px, style::text, Align::center, Align::start, false});
  }
  return image;
}

void write_png(const LineFigure& figure, Renderer& renderer, const std::filesystem::path& png) {
  write_png(render(figure, renderer), png);
}

}  // namespace mpo::plot
