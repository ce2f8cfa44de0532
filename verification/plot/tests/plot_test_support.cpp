#include "plot_test_support.hpp"

#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace mpo::plot::test {
namespace {

const std::uint8_t* pixel(const Image& image, int x, int y) {
  return image.rgba.data() + (static_cast<std::size_t>(y) * image.width + x) * 4;
}

bool matches(const std::uint8_t* p, Color c, int tolerance) {
  return std::abs(p[0] - c.r) <= tolerance && std::abs(p[1] - c.g) <= tolerance && std::abs(p[2] - c.b) <= tolerance;
}

}  // namespace

int count_color(const Image& image, int x0, int y0, int x1, int y1, Color color, int tolerance) {
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x)
      if (matches(pixel(image, x, y), color, tolerance)) ++count;
  return count;
}

bool color_near(const Image& image, float x, float y, Color color, int radius) {
  const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
  return count_color(image, cx - radius, cy - radius, cx + radius + 1, cy + radius + 1, color) > 0;
}

int count_dark(const Image& image, int x0, int y0, int x1, int y1) {
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const std::uint8_t* p = pixel(image, x, y);
      if (p[0] + p[1] + p[2] < 3 * 128) ++count;
    }
  return count;
}

int count_non_background(const Image& image) {
  return image.width * image.height - count_color(image, 0, 0, image.width, image.height, {255, 255, 255}, 0);
}

Image read_png(const std::filesystem::path& png) {
  png_image info;
  std::memset(&info, 0, sizeof info);
  info.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&info, png.c_str())) throw std::runtime_error("read " + png.string() + ": " + info.message);
  info.format = PNG_FORMAT_RGBA;
  Image image{static_cast<int>(info.width), static_cast<int>(info.height), {}};
  image.rgba.resize(PNG_IMAGE_SIZE(info));
  if (!png_image_finish_read(&info, nullptr, image.rgba.data(), 0, nullptr)) {
    throw std::runtime_error("read " + png.string() + ": " + info.message);
  }
  return image;
}

std::unique_ptr<Renderer> renderer_or_skip(const std::string& back_end, std::string& why) {
  try {
    return make_renderer(back_end);
  } catch (const std::exception& e) {
    const char* ci = std::getenv("CI");
    if (ci != nullptr && std::string(ci) == "true") throw;  // CI: both back ends must work
    why = e.what();
    return nullptr;
  }
}

}  // namespace mpo::plot::test
