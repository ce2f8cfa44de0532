// Rendering a chart off-screen (issue 4): the geometry is drawn by a Renderer back end
// (OSMesa, or EGL surfaceless where OSMesa is absent), the text with FreeType, and the
// image written with libpng. Nothing here needs a display.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "plot/chart.hpp"
#include "plot/chart_layout.hpp"
#include "plot/image.hpp"
#include "plot/renderer.hpp"

namespace mpo::plot {

Image render(const LineFigure& figure, Renderer& renderer);
Image render(const BarFigure& figure, Renderer& renderer);
// Added: layout(figure) (plot/chart_layout.hpp) gives the pixel geometry render() draws by,
// so that callers and tests can map data to pixels.

// Renders and writes `png` (to png.tmp, then renamed). Throws std::runtime_error naming
// the file on failure.
void write_png(const LineFigure& figure, Renderer& renderer, const std::filesystem::path& png);
void write_png(const BarFigure& figure, Renderer& renderer, const std::filesystem::path& png);

}  // namespace mpo::plot
