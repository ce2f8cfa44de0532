// What a figure shows, independent of how it is drawn: stacked panels of line or point
// series against a shared x axis, or a horizontal bar chart. The report builds these from
// the verification results; plot/render_chart turns them into pixels off-screen.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mpo::plot {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
};

// One curve. Points with a NaN y are gaps (the line is broken there).
struct Series {
  std::string label;                  // shown in the legend; empty: not in the legend
  std::vector<double> x, y;           // same length
  Color color;
  float line_width_px = 1.5f;
  bool dashed = false;
  bool points = false;                // markers instead of a line
};

// A horizontal reference line (a threshold, a bound), drawn dashed with its label.
struct ReferenceLine {
  std::string label;
  double y = 0;
  Color color;
};

struct Panel {
  std::string title;                  // above the panel
  std::string y_label;                // with its unit: "roll (deg)"
  std::vector<Series> series;
  std::vector<ReferenceLine> reference_lines;
  std::optional<double> y_min, y_max; // fixed range; otherwise from the data, padded
  bool symmetric_y = false;           // from the data but symmetric about 0
};

// Panels stacked top to bottom, sharing the x axis (labelled under the last panel).
struct LineFigure {
  std::string title;
  std::string x_label;                // "time (s)"
  std::vector<Panel> panels;
  int width_px = 1200;
  int panel_height_px = 280;
};

// Horizontal bars, one per row (label on the left), for example headroom bits per signal.
struct BarFigure {
  std::string title;
  std::string x_label;                // "headroom (bits)"
  std::vector<std::string> labels;
  std::vector<double> values;         // same length as labels
  std::vector<Color> colors;          // empty, or one per bar
  std::vector<ReferenceLine> reference_lines;  // vertical lines at x = y
  int width_px = 1200;
  int row_height_px = 18;
};

}  // namespace mpo::plot
