#include "plot/gl_draw.hpp"

#include <cstring>
#include <stdexcept>

namespace mpo::plot {
namespace {

template <typename F>
void load_one(F& slot, const std::function<void*(const char*)>& loader, const char* name,
              const std::string& who) {
  void* address = loader(name);
  if (address == nullptr) throw std::runtime_error(who + ": no GL function " + name);
  slot = reinterpret_cast<F>(address);
}

void flip_rows(Image& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> scratch(row);
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = image.rgba.data() + row * static_cast<std::size_t>(top);
    std::uint8_t* b = image.rgba.data() + row * static_cast<std::size_t>(bottom);
    std::memcpy(scratch.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, scratch.data(), row);
  }
}

}  // namespace

GlFunctions GlFunctions::load(const std::function<void*(const char*)>& loader, const std::string& who) {
  GlFunctions gl;
#define MPO_GL_LOAD(name) load_one(gl.name, loader, "gl" #name, who)
  MPO_GL_LOAD(Viewport); MPO_GL_LOAD(ClearColor); MPO_GL_LOAD(Clear); MPO_GL_LOAD(MatrixMode);
  MPO_GL_LOAD(LoadIdentity); MPO_GL_LOAD(Ortho); MPO_GL_LOAD(Enable); MPO_GL_LOAD(Disable);
  MPO_GL_LOAD(BlendFunc); MPO_GL_LOAD(EnableClientState); MPO_GL_LOAD(VertexPointer);
  MPO_GL_LOAD(ColorPointer); MPO_GL_LOAD(DrawArrays); MPO_GL_LOAD(PixelStorei);
  MPO_GL_LOAD(ReadPixels); MPO_GL_LOAD(Finish); MPO_GL_LOAD(GetError); MPO_GL_LOAD(GetString);
#undef MPO_GL_LOAD
  return gl;
}

Image draw_batch(const GlFunctions& gl, const TriangleBatch& batch, int width, int height,
                 Color background, const std::string& who) {
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, width, height, 0, -1, 1);  // pixels, y down
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Disable(GL_DEPTH_TEST);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const auto& v = batch.vertices();
  if (!v.empty()) {
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.VertexPointer(2, GL_FLOAT, sizeof(Vertex), &v[0].x);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v[0].r);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  }
  gl.Finish();
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    throw std::runtime_error(who + ": GL error " + std::to_string(error) + " drawing a " +
                             std::to_string(width) + "x" + std::to_string(height) + " frame");
  }
  flip_rows(image);
  // The frame is opaque; blending left coverage in the alpha channel.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace mpo::plot
