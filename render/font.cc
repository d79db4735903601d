// FreeType rasterisation into a glyph atlas.
#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstring>
#include <optional>

#include "engine/core/file_io.h"
#include "render/render_error.h"

namespace flotilla::render {
namespace {

struct Bitmap {
  int width = 0, rows = 0, left = 0, top = 0, advance = 0;
  std::vector<std::uint8_t> pixels;
};

}  // namespace

Font::Font(const std::string& path, int pixel_size) {
  const std::optional<std::string> bytes = read_file(path);
  if (!bytes) {
    throw RenderError("cannot read font '" + path +
                      "' (install the Debian package fonts-dejavu-core or pass --font)");
  }
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw RenderError("cannot initialise FreeType");
  FT_Face face = nullptr;
  if (FT_New_Memory_Face(library, reinterpret_cast<const FT_Byte*>(bytes->data()),
                         static_cast<FT_Long>(bytes->size()), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw RenderError("'" + path + "' is not a font FreeType can read");
  }
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::max(4, pixel_size)));
  ascender_ = static_cast<int>(face->size->metrics.ascender >> 6);
  line_height_ = static_cast<int>(face->size->metrics.height >> 6);

  std::vector<Bitmap> bitmaps;
  for (int c = kFirst; c <= kLast; ++c) {
    Bitmap b;
    if (FT_Load_Char(face, static_cast<FT_ULong>(c), FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot g = face->glyph;
      b.width = static_cast<int>(g->bitmap.width);
      b.rows = static_cast<int>(g->bitmap.rows);
      b.left = g->bitmap_left;
      b.top = g->bitmap_top;
      b.advance = static_cast<int>(g->advance.x >> 6);
      b.pixels.resize(static_cast<std::size_t>(b.width) * b.rows);
      for (int y = 0; y < b.rows; ++y) {
        std::memcpy(b.pixels.data() + static_cast<std::size_t>(y) * b.width,
                    g->bitmap.buffer + static_cast<std::ptrdiff_t>(y) * g->bitmap.pitch,
                    static_cast<std::size_t>(b.width));
      }
    }
    bitmaps.push_back(std::move(b));
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);

  // Shelf packing into a fixed-width atlas; a 4x4 white block first.
  atlas_width_ = 512;
  const int pad = 1;
  int x = 4 + pad, y = 0, shelf = 4;
  std::vector<std::pair<int, int>> at;
  for (const Bitmap& b : bitmaps) {
    if (x + b.width + pad > atlas_width_) {
      x = 0;
      y += shelf + pad;
      shelf = 0;
    }
    at.emplace_back(x, y);
    x += b.width + pad;
    shelf = std::max(shelf, b.rows);
  }
  atlas_height_ = 1;
  while (atlas_height_ < y + shelf + pad) atlas_height_ *= 2;
  atlas_.assign(static_cast<std::size_t>(atlas_width_) * atlas_height_, 0);
  for (int yy = 0; yy < 4; ++yy) {
    std::memset(atlas_.data() + static_cast<std::size_t>(yy) * atlas_width_, 255, 4);
  }
  const float aw = static_cast<float>(atlas_width_), ah = static_cast<float>(atlas_height_);
  white_u_ = 2.0f / aw;
  white_v_ = 2.0f / ah;
  for (std::size_t i = 0; i < bitmaps.size(); ++i) {
    const Bitmap& b = bitmaps[i];
    const auto [gx, gy] = at[i];
    for (int r = 0; r < b.rows; ++r) {
      std::memcpy(atlas_.data() + static_cast<std::size_t>(gy + r) * atlas_width_ + gx,
                  b.pixels.data() + static_cast<std::size_t>(r) * b.width,
                  static_cast<std::size_t>(b.width));
    }
    Glyph g;
    g.width = b.width;
    g.height = b.rows;
    g.bearing_x = b.left;
    g.bearing_y = b.top;
    g.advance = b.advance;
    g.u0 = static_cast<float>(gx) / aw;
    g.v0 = static_cast<float>(gy) / ah;
    g.u1 = static_cast<float>(gx + b.width) / aw;
    g.v1 = static_cast<float>(gy + b.rows) / ah;
    glyphs_.push_back(g);
  }
}

const Glyph& Font::glyph(char c) const {
  const int code = static_cast<unsigned char>(c);
  if (code < kFirst || code > kLast) return glyphs_['?' - kFirst];
  return glyphs_[static_cast<std::size_t>(code - kFirst)];
}

int Font::text_width(std::string_view text) const {
  int w = 0;
  for (char c : text) w += glyph(c).advance;
  return w;
}

std::string default_font_path() {
  for (const char* p :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
        "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
    if (file_exists(p)) return p;
  }
  return "";
}

}  // namespace flotilla::render
