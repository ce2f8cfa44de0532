// Pixel queries for the figure tests: they look for colours where the layout says data is,
// never compare exact pixels.
#pragma once

#include "testing/temp_dir.hpp"

#include <filesystem>
#include <memory>
#include <string>

#include "plot/chart_layout.hpp"
#include "plot/image.hpp"
#include "plot/renderer.hpp"

namespace mpo::plot::test {

// Pixels in the rectangle [x0, x1) x [y0, y1) within `tolerance` of `color` per channel.
int count_color(const Image& image, int x0, int y0, int x1, int y1, Color color, int tolerance = 40);
// Whether `color` occurs within `radius` pixels of (x, y).
bool color_near(const Image& image, float x, float y, Color color, int radius = 3);
// Pixels darker than mid-grey (text, axes) in the rectangle.
int count_dark(const Image& image, int x0, int y0, int x1, int y1);
// Pixels that are not the white background.
int count_non_background(const Image& image);

Image read_png(const std::filesystem::path& png);

// A back end by name, or nullptr (the test skips) when it is missing here; under CI=true a
// missing back end fails the test instead.
std::unique_ptr<Renderer> renderer_or_skip(const std::string& back_end, std::string& why);

using ::mpo::testing::TempDir;

}  // namespace mpo::plot::test
