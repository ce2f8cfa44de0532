#include "plot/triangles.hpp"

#include <algorithm>
#include <cmath>

namespace mpo::plot {

void TriangleBatch::add_quad(const float (&c)[8], Color color, const std::uint8_t (&alpha)[4]) {
  // Corners 0-1-2-3 around the quad: triangles 0-1-2 and 0-2-3.
  const int order[6] = {0, 1, 2, 0, 2, 3};
  for (int i : order) {
    vertices_.push_back({c[2 * i], c[2 * i + 1], color.r, color.g, color.b, alpha[i]});
  }
}

void TriangleBatch::add_rectangle(float x0, float y0, float x1, float y1, Color color) {
  const float c[8] = {x0, y0, x1, y0, x1, y1, x0, y1};
  add_quad(c, color, {255, 255, 255, 255});
}

void TriangleBatch::add_segment(float x0, float y0, float x1, float y1, Color color, float width_px) {
  const float dx = x1 - x0, dy = y1 - y0;
  const float length = std::hypot(dx, dy);
  if (!(length > 1e-6f)) return;
  const float ux = dx / length, uy = dy / length;  // along the segment
  const float nx = -uy, ny = ux;                   // across it
  const float half = 0.5f * width_px;
  // Square caps (extended by half the width) close the gaps at the joins of a polyline.
  const float ax = x0 - ux * half, ay = y0 - uy * half;
  const float bx = x1 + ux * half, by = y1 + uy * half;
  const float core = std::max(0.0f, half - 0.5f);
  const float edge = half + 0.5f;
  // A line thinner than a pixel keeps its ink: the feather's peak alpha scales with width.
  const auto peak = static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, width_px)));
  auto strip = [&](float from, float to, std::uint8_t a_from, std::uint8_t a_to) {
    const float c[8] = {ax + nx * from, ay + ny * from, bx + nx * from, by + ny * from,
                        bx + nx * to,   by + ny * to,   ax + nx * to,   ay + ny * to};
    add_quad(c, color, {a_from, a_from, a_to, a_to});
  };
  if (core > 0) strip(-core, core, 255, 255);
  strip(core, edge, peak, 0);
  strip(-core, -edge, peak, 0);
}

void TriangleBatch::add_polyline(const std::vector<float>& xy, Color color, float width_px) {
  for (std::size_t i = 2; i + 1 < xy.size(); i += 2) {
    add_segment(xy[i - 2], xy[i - 1], xy[i], xy[i + 1], color, width_px);
  }
}

}  // namespace mpo::plot
