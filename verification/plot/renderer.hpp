// The off-screen renderer behind a small interface (issue 4): OSMesa now, EGL surfaceless
// when OSMesa is absent (Mesa removed OSMesa in 25.1). Geometry is given in pixels with
// the origin at the top left.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plot/chart.hpp"
#include "plot/image.hpp"

namespace mpo::plot {

class Renderer {
 public:
  virtual ~Renderer() = default;
  // "OSMesa (Mesa 22.3.6)", "EGL surfaceless (Mesa ...)": for the report's provenance.
  virtual std::string name() const = 0;
  // Starts a width x height frame cleared to `background`.
  virtual void begin(int width, int height, Color background) = 0;
  // A polyline through xy (x0, y0, x1, y1, ...) in pixels.
  virtual void polyline(const std::vector<float>& xy, Color color, float width_px) = 0;
  // Filled axis-aligned rectangle.
  virtual void rectangle(float x0, float y0, float x1, float y1, Color color) = 0;
  // The frame's pixels, top row first.
  virtual Image finish() = 0;
};

// The first back end that works: OSMesa, then EGL surfaceless. MPO_RENDERER=osmesa|egl
// forces one. Throws std::runtime_error saying what was tried when none works.
std::unique_ptr<Renderer> make_renderer();

// Added for the tests and the report's provenance: one named back end ("osmesa" or "egl"),
// throwing std::runtime_error when it is not compiled in or does not start.
std::unique_ptr<Renderer> make_renderer(const std::string& back_end);
// The back ends this build has, in the order make_renderer() tries them.
std::vector<std::string> compiled_back_ends();

}  // namespace mpo::plot
