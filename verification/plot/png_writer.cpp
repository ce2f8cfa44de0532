#include "plot/png_writer.hpp"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <system_error>

namespace mpo::plot {

void write_png(const Image& image, const std::filesystem::path& png) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("cannot write " + png.string() + ": the image is empty or inconsistent");
  }
  std::filesystem::path tmp = png;
  tmp += ".tmp";
  png_image info;
  std::memset(&info, 0, sizeof info);
  info.version = PNG_IMAGE_VERSION;
  info.width = static_cast<png_uint_32>(image.width);
  info.height = static_cast<png_uint_32>(image.height);
  info.format = PNG_FORMAT_RGBA;
  const int ok = png_image_write_to_file(&info, tmp.c_str(), 0, image.rgba.data(), 0, nullptr);
  const std::string message = info.message;
  png_image_free(&info);
  std::error_code ignored;
  if (!ok) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + png.string() + ": " + message);
  }
  std::error_code error;
  std::filesystem::rename(tmp, png, error);
  if (error) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + png.string() + ": rename failed: " + error.message());
  }
}

}  // namespace mpo::plot
