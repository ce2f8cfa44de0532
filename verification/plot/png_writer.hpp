// An Image written as an 8-bit RGBA PNG with libpng: to <file>.tmp, then renamed, so a
// failure never leaves a half-written file or destroys an older one.
#pragma once

#include <filesystem>

#include "plot/image.hpp"

namespace mpo::plot {

// Throws std::runtime_error naming the file on failure (and removes the .tmp).
void write_png(const Image& image, const std::filesystem::path& png);

}  // namespace mpo::plot
