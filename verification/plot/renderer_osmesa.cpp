// The OSMesa back end: Mesa's software rasterizer into a buffer we own (Mesa < 25.1).
#include <GL/osmesa.h>

#include <stdexcept>

#include "plot/backends.hpp"

namespace mpo::plot {
namespace {

class OsmesaRenderer final : public BatchRenderer {
 public:
  OsmesaRenderer() {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
    try {
      gl_ = GlFunctions::load([](const char* f) { return reinterpret_cast<void*>(OSMesaGetProcAddress(f)); },
                              "OSMesa");
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
    make_current(1, 1);  // so that name() carries the GL version from the start
  }
  ~OsmesaRenderer() override { OSMesaDestroyContext(context_); }
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  std::string name() const override { return name_; }

 protected:
  const GlFunctions& make_current(int width, int height) override {
    buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for " + std::to_string(width) +
                               "x" + std::to_string(height));
    }
    if (name_ == "OSMesa") {
      const auto* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
      name_ += std::string(" (OpenGL ") + (version != nullptr ? version : "?") + ")";
    }
    return gl_;
  }

 private:
  OSMesaContext context_ = nullptr;
  GlFunctions gl_;
  std::vector<std::uint8_t> buffer_;
  std::string name_ = "OSMesa";
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer() { return std::make_unique<OsmesaRenderer>(); }

}  // namespace mpo::plot
