// Polylines cut to a rectangle (a panel's plot area; a fixed y range may exclude data) and
// cut into dashes. Pure pixel-space geometry, no GL.
#pragma once

#include <vector>

namespace mpo::plot {

struct Rect {
  float left = 0, top = 0, right = 0, bottom = 0;
  bool contains(float x, float y) const { return x >= left && x <= right && y >= top && y <= bottom; }
};

// The parts of the polyline xy (x0, y0, x1, y1, ...) inside `area`, each a polyline.
std::vector<std::vector<float>> clip_polyline(const std::vector<float>& xy, const Rect& area);

// The polyline cut into dashes of `on` pixels separated by `off` pixels along its length.
std::vector<std::vector<float>> dash_polyline(const std::vector<float>& xy, float on, float off);

}  // namespace mpo::plot
