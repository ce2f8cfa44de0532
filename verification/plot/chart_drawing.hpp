// Drawing steps both chart kinds share: axes with grid and ticks, clipped (and dashed)
// curves, and text placed on the finished image.
#pragma once

#include <string>
#include <vector>

#include "plot/chart_layout.hpp"
#include "plot/renderer.hpp"
#include "plot/text.hpp"

namespace mpo::plot {

// Light grid lines at the tick positions, the axes box around `plot` and outward tick marks
// (x ticks below, y ticks left).
void draw_axes(Renderer& renderer, const Rect& plot, const std::vector<float>& x_ticks,
               const std::vector<float>& y_ticks);

// The polyline clipped to `clip`, dashed when asked.
void draw_curve(Renderer& renderer, const std::vector<float>& xy, const Rect& clip, Color color,
                float width_px, bool dashed);

// A 1-pixel-wide vertical or horizontal line (grid, axis), snapped to the pixel grid.
void draw_vertical(Renderer& renderer, float x, float top, float bottom, Color color);
void draw_horizontal(Renderer& renderer, float y, float left, float right, Color color);

// Text on the finished frame.
void draw_text(Image& image, const std::string& text, float x, float y, const TextStyle& style);

// The tick labels under an x axis whose ticks map to `px`.
void draw_x_tick_labels(Image& image, const Ticks& ticks, const std::vector<float>& px, float top);

}  // namespace mpo::plot
