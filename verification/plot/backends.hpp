// What the two GL back ends share: geometry collected into one TriangleBatch, drawn and
// read back at finish(). A back end only provides a current context of the frame's size.
#pragma once

#include <memory>
#include <string>

#include "plot/gl_draw.hpp"
#include "plot/renderer.hpp"
#include "plot/triangles.hpp"

namespace mpo::plot {

class BatchRenderer : public Renderer {
 public:
  void begin(int width, int height, Color background) override;
  void polyline(const std::vector<float>& xy, Color color, float width_px) override;
  void rectangle(float x0, float y0, float x1, float y1, Color color) override;
  Image finish() override;

 protected:
  // Makes a context with a width x height colour buffer current and returns its functions.
  virtual const GlFunctions& make_current(int width, int height) = 0;

 private:
  TriangleBatch batch_;
  int width_ = 0, height_ = 0;
  Color background_{255, 255, 255};
  bool open_ = false;
};

// Each throws std::runtime_error saying what failed.
std::unique_ptr<Renderer> make_osmesa_renderer();
std::unique_ptr<Renderer> make_egl_renderer();

}  // namespace mpo::plot
