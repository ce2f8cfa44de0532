// Where a figure's parts go, in pixels: each panel's plot area, its data ranges and ticks,
// its legend box. render() draws by this layout, and tests use it to find where the data
// must appear (data -> pixel).
#pragma once

#include <optional>
#include <vector>

#include "plot/chart.hpp"
#include "plot/clip.hpp"
#include "plot/ticks.hpp"

namespace mpo::plot {

struct PanelGeometry {
  Rect plot;                  // the plot area (inside the axes box)
  Range x, y;                 // the data shown across it
  Ticks x_ticks, y_ticks;
  std::optional<Rect> legend; // when some series has a label
  bool empty = false;         // no finite point: drawn with "no data"
  float x_px(double value) const;
  float y_px(double value) const;
};

struct LineLayout {
  int width = 0, height = 0;
  std::vector<PanelGeometry> panels;
};

struct BarLayout {
  int width = 0, height = 0;
  Rect plot;                  // the bars' area; row i is plot.top + i * row height
  Range x;
  Ticks x_ticks;
  float row_height = 0;
  float x_px(double value) const;
  float row_center(std::size_t row) const { return plot.top + row_height * (static_cast<float>(row) + 0.5f); }
};

// Throw std::invalid_argument naming the panel or series when the figure is inconsistent
// (x and y of different lengths, y_max <= y_min, labels and values of different lengths).
LineLayout layout(const LineFigure& figure);
BarLayout layout(const BarFigure& figure);

// The style both chart kinds share.
namespace style {
inline constexpr int tick_px = 14, label_px = 16, panel_title_px = 17, title_px = 20;
inline constexpr Color background{255, 255, 255}, text{30, 30, 30}, axes{70, 70, 70}, grid{228, 228, 228};
inline constexpr float legend_row = 21, legend_swatch = 30, legend_pad = 7;
}  // namespace style

}  // namespace mpo::plot
