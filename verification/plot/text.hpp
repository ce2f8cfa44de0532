// Text drawn onto an Image with FreeType (antialiased coverage blended over the pixels),
// horizontal or rotated 90 degrees to read bottom to top (y-axis labels), and measured
// for layout. UTF-8 ("deg", "°", "σ" all work with DejaVu Sans).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "plot/chart.hpp"
#include "plot/image.hpp"

namespace mpo::plot {

enum class Align { start, center, end };

struct TextExtent {
  int width = 0;    // advance of the whole string
  int ascent = 0;   // above the baseline (the font's, not the string's)
  int descent = 0;  // below it
  int height() const { return ascent + descent; }
};

struct TextStyle {
  int px = 14;
  Color color{30, 30, 30};
  Align h = Align::start;  // along the text
  Align v = Align::start;  // across it: start = top of the text box
  bool rotated = false;    // reads bottom to top
};

class Font {
 public:
  // Throws std::runtime_error naming the file when it is missing or not a font.
  explicit Font(const std::filesystem::path& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  TextExtent measure(const std::string& utf8, int px);
  // The text box placed at (x, y) by the style's alignment (for rotated text, h runs up
  // the image and v across it, left to right).
  void draw(Image& image, const std::string& utf8, float x, float y, const TextStyle& style);

 private:
  struct Face;
  std::unique_ptr<Face> face_;
};

// DejaVu Sans (fonts-dejavu-core), loaded on first use.
Font& default_font();

}  // namespace mpo::plot
