// The GL 1.x calls both back ends share, through pointers each back end loads with its own
// GetProcAddress: libOSMesa and libOpenGL both export every gl* symbol, and calling them by
// name would bind to whichever the linker met first.
#pragma once

#include <GL/gl.h>

#include <functional>
#include <string>

#include "plot/image.hpp"
#include "plot/triangles.hpp"

namespace mpo::plot {

struct GlFunctions {
  decltype(&::glViewport) Viewport = nullptr;
  decltype(&::glClearColor) ClearColor = nullptr;
  decltype(&::glClear) Clear = nullptr;
  decltype(&::glMatrixMode) MatrixMode = nullptr;
  decltype(&::glLoadIdentity) LoadIdentity = nullptr;
  decltype(&::glOrtho) Ortho = nullptr;
  decltype(&::glEnable) Enable = nullptr;
  decltype(&::glDisable) Disable = nullptr;
  decltype(&::glBlendFunc) BlendFunc = nullptr;
  decltype(&::glEnableClientState) EnableClientState = nullptr;
  decltype(&::glVertexPointer) VertexPointer = nullptr;
  decltype(&::glColorPointer) ColorPointer = nullptr;
  decltype(&::glDrawArrays) DrawArrays = nullptr;
  decltype(&::glPixelStorei) PixelStorei = nullptr;
  decltype(&::glReadPixels) ReadPixels = nullptr;
  decltype(&::glFinish) Finish = nullptr;
  decltype(&::glGetError) GetError = nullptr;
  decltype(&::glGetString) GetString = nullptr;

  // Throws std::runtime_error naming `who` and the first function the loader lacks.
  static GlFunctions load(const std::function<void*(const char*)>& loader, const std::string& who);
};

// Clears to `background`, draws `batch` in pixel coordinates (origin top left) into the
// current context's width x height framebuffer and reads it back, top row first.
Image draw_batch(const GlFunctions& gl, const TriangleBatch& batch, int width, int height,
                 Color background, const std::string& who);

}  // namespace mpo::plot
