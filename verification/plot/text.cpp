#include "plot/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mpo::plot {

struct Font::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

namespace {

std::u32string decode_utf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
    char32_t code = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra && i + static_cast<std::size_t>(k) < text.size(); ++k) {
      code = (code << 6) | (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0x3F);
    }
    out.push_back(code);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// Coverage of a rendered string: width x height bytes, top row first.
struct Coverage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> alpha;
};

float aligned(float anchor, int size, Align align) {
  return align == Align::start ? anchor : align == Align::center ? anchor - size / 2.0f : anchor - size;
}

void blend(Image& image, int x, int y, Color color, std::uint8_t coverage) {
  if (coverage == 0 || x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * image.width + x) * 4;
  const int a = coverage;
  p[0] = static_cast<std::uint8_t>((color.r * a + p[0] * (255 - a)) / 255);
  p[1] = static_cast<std::uint8_t>((color.g * a + p[1] * (255 - a)) / 255);
  p[2] = static_cast<std::uint8_t>((color.b * a + p[2] * (255 - a)) / 255);
}

}  // namespace

Font::Font(const std::filesystem::path& file) : face_(std::make_unique<Face>()) {
  if (!std::filesystem::is_regular_file(file)) {
    throw std::runtime_error("font file " + file.string() + " not found (Debian: fonts-dejavu-core)");
  }
  if (FT_Init_FreeType(&face_->library) != 0) throw std::runtime_error("FreeType: FT_Init_FreeType failed");
  if (FT_New_Face(face_->library, file.c_str(), 0, &face_->face) != 0) {
    throw std::runtime_error("font file " + file.string() + " could not be read by FreeType");
  }
}

Font::~Font() = default;

TextExtent Font::measure(const std::string& utf8, int px) {
  FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(px));
  TextExtent extent;
  extent.ascent = static_cast<int>(std::lround(face_->face->size->metrics.ascender / 64.0));
  extent.descent = static_cast<int>(std::lround(-face_->face->size->metrics.descender / 64.0));
  long advance = 0;
  for (char32_t code : decode_utf8(utf8)) {
    if (FT_Load_Char(face_->face, code, FT_LOAD_DEFAULT) == 0) advance += face_->face->glyph->advance.x;
  }
  extent.width = static_cast<int>(std::lround(advance / 64.0));
  return extent;
}

void Font::draw(Image& image, const std::string& utf8, float x, float y, const TextStyle& style) {
  const TextExtent extent = measure(utf8, style.px);  // also sets the pixel size
  Coverage cover{extent.width + 2, extent.height(), {}};
  cover.alpha.assign(static_cast<std::size_t>(cover.width) * cover.height, 0);
  long pen = 0;  // 26.6
  for (char32_t code : decode_utf8(utf8)) {
    if (FT_Load_Char(face_->face, code, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face_->face->glyph;
    const int left = static_cast<int>(pen / 64) + g->bitmap_left;
    const int top = extent.ascent - g->bitmap_top;
    for (unsigned row = 0; row < g->bitmap.rows; ++row) {
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int cx = left + static_cast<int>(col), cy = top + static_cast<int>(row);
        if (cx < 0 || cy < 0 || cx >= cover.width || cy >= cover.height) continue;
        std::uint8_t& a = cover.alpha[static_cast<std::size_t>(cy) * cover.width + cx];
        a = std::max(a, g->bitmap.buffer[row * static_cast<unsigned>(g->bitmap.pitch) + col]);
      }
    }
    pen += g->advance.x;
  }
  if (!style.rotated) {
    const int x0 = static_cast<int>(std::lround(aligned(x, extent.width, style.h)));
    const int y0 = static_cast<int>(std::lround(aligned(y, extent.height(), style.v)));
    for (int r = 0; r < cover.height; ++r)
      for (int c = 0; c < cover.width; ++c)
        blend(image, x0 + c, y0 + r, style.color, cover.alpha[static_cast<std::size_t>(r) * cover.width + c]);
    return;
  }
  // Rotated a quarter turn counter-clockwise: the string's start is at the bottom, and the
  // top of the glyphs faces left. h aligns along y (start = bottom), v along x (start = left).
  const int bottom = static_cast<int>(std::lround(y - (aligned(0, extent.width, style.h))));
  const int x0 = static_cast<int>(std::lround(aligned(x, extent.height(), style.v)));
  for (int r = 0; r < cover.height; ++r)
    for (int c = 0; c < cover.width; ++c)
      blend(image, x0 + r, bottom - c, style.color, cover.alpha[static_cast<std::size_t>(r) * cover.width + c]);
}

Font& default_font() {
  static Font font(MPO_PLOT_FONT);
  return font;
}

}  // namespace mpo::plot
