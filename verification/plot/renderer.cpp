#include <cstdlib>
#include <stdexcept>

#include "plot/backends.hpp"

namespace mpo::plot {

void BatchRenderer::begin(int width, int height, Color background) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error(name() + ": frame size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1..16384");
  }
  width_ = width;
  height_ = height;
  background_ = background;
  batch_.clear();
  open_ = true;
}

void BatchRenderer::polyline(const std::vector<float>& xy, Color color, float width_px) {
  batch_.add_polyline(xy, color, width_px);
}

void BatchRenderer::rectangle(float x0, float y0, float x1, float y1, Color color) {
  batch_.add_rectangle(x0, y0, x1, y1, color);
}

Image BatchRenderer::finish() {
  if (!open_) throw std::runtime_error(name() + ": finish() without begin()");
  open_ = false;
  const GlFunctions& gl = make_current(width_, height_);
  Image image = draw_batch(gl, batch_, width_, height_, background_, name());
  batch_.clear();
  return image;
}

std::vector<std::string> compiled_back_ends() {
  std::vector<std::string> names;
#ifdef MPO_PLOT_HAVE_OSMESA
  names.push_back("osmesa");
#endif
#ifdef MPO_PLOT_HAVE_EGL
  names.push_back("egl");
#endif
  return names;
}

std::unique_ptr<Renderer> make_renderer(const std::string& back_end) {
#ifdef MPO_PLOT_HAVE_OSMESA
  if (back_end == "osmesa") return make_osmesa_renderer();
#endif
#ifdef MPO_PLOT_HAVE_EGL
  if (back_end == "egl") return make_egl_renderer();
#endif
  if (back_end == "osmesa" || back_end == "egl") {
    throw std::runtime_error("plot renderer '" + back_end + "' is not in this build (its library "
                             "was missing when CMake configured verification/plot)");
  }
  throw std::runtime_error("unknown plot renderer '" + back_end + "' (MPO_RENDERER): use osmesa or egl");
}

std::unique_ptr<Renderer> make_renderer() {
  if (const char* forced = std::getenv("MPO_RENDERER"); forced != nullptr && *forced != '\0') {
    return make_renderer(forced);
  }
  std::string tried;
  for (const std::string& back_end : compiled_back_ends()) {
    try {
      return make_renderer(back_end);
    } catch (const std::exception& e) {
      tried += std::string(tried.empty() ? "" : "; ") + e.what();
    }
  }
  throw std::runtime_error("no off-screen renderer works: " + tried);
}

}  // namespace mpo::plot
