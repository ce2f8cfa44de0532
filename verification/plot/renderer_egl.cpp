// The EGL back end: Mesa's surfaceless platform (no display, no GPU needed: it falls back
// to the software rasterizer), a desktop OpenGL context and a pbuffer of the frame's size.
// It is what remains when OSMesa is gone (Mesa 25.1).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>

#include "plot/backends.hpp"

namespace mpo::plot {
namespace {

std::string egl_error(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return "EGL surfaceless: " + what + " failed (EGL error " + code + ")";
}

EGLDisplay surfaceless_display() {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) throw std::runtime_error("EGL surfaceless: no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) throw std::runtime_error(egl_error("eglGetPlatformDisplayEXT"));
  if (!eglInitialize(display, nullptr, nullptr)) throw std::runtime_error(egl_error("eglInitialize"));
  return display;
}

class EglRenderer final : public BatchRenderer {
 public:
  EglRenderer() : display_(surfaceless_display()) {
    try {
      create_context();
      make_current(1, 1);  // so that name() carries the GL version from the start
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglRenderer() override { release(); }
  EglRenderer(const EglRenderer&) = delete;
  EglRenderer& operator=(const EglRenderer&) = delete;

  std::string name() const override { return name_; }

 protected:
  const GlFunctions& make_current(int width, int height) override {
    if (surface_ == EGL_NO_SURFACE || width != width_ || height != height_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
      const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config_, size);
      if (surface_ == EGL_NO_SURFACE) throw std::runtime_error(egl_error("eglCreatePbufferSurface"));
      width_ = width;
      height_ = height;
    }
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) {
      throw std::runtime_error(egl_error("eglMakeCurrent"));
    }
    if (name_ == "EGL surfaceless") {
      gl_ = GlFunctions::load([](const char* f) { return reinterpret_cast<void*>(eglGetProcAddress(f)); },
                              "EGL surfaceless");
      const auto* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
      name_ += std::string(" (OpenGL ") + (version != nullptr ? version : "?") + ")";
    }
    return gl_;
  }

 private:
  void create_context() {
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(OpenGL)"));
    const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                             EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display_, wanted, &config_, 1, &count) || count < 1) {
      throw std::runtime_error(egl_error("eglChooseConfig (RGBA8 pbuffer, desktop OpenGL)"));
    }
    context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext"));
  }

  void release() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // No eglTerminate: the display is shared by every EglRenderer in the process.
  }

  EGLDisplay display_;
  EGLConfig config_ = nullptr;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  int width_ = 0, height_ = 0;
  GlFunctions gl_;
  std::string name_ = "EGL surfaceless";
};

}  // namespace

std::unique_ptr<Renderer> make_egl_renderer() { return std::make_unique<EglRenderer>(); }

}  // namespace mpo::plot
