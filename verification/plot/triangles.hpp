// Geometry tessellated on the CPU into one triangle list, so that both GL back ends draw
// exactly the same thing with one call at the end of a frame (and 1e5-point curves stay
// cheap). Lines become quads with a one-pixel feathered edge: antialiasing that does not
// depend on a driver's GL_LINE_SMOOTH.
#pragma once

#include <cstdint>
#include <vector>

#include "plot/chart.hpp"

namespace mpo::plot {

struct Vertex {
  float x, y;
  std::uint8_t r, g, b, a;
};

class TriangleBatch {
 public:
  void clear() { vertices_.clear(); }
  void add_rectangle(float x0, float y0, float x1, float y1, Color color);
  void add_polyline(const std::vector<float>& xy, Color color, float width_px);
  const std::vector<Vertex>& vertices() const { return vertices_; }

 private:
  void add_quad(const float (&corner)[8], Color color, const std::uint8_t (&alpha)[4]);
  void add_segment(float x0, float y0, float x1, float y1, Color color, float width_px);
  std::vector<Vertex> vertices_;
};

}  // namespace mpo::plot
