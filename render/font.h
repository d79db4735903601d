// HUD text: a TrueType font (Debian's DejaVu Sans by default) rasterised once with FreeType into
// a grey glyph atlas for printable ASCII; the renderer draws text as textured quads from it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace flotilla::render {

struct Glyph {
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
  int width = 0, height = 0;             // bitmap size, pixels
  int bearing_x = 0, bearing_y = 0;      // pen to bitmap left / top (up positive), pixels
  int advance = 0;                       // pen advance, pixels
};

class Font {
 public:
  // Rasterises `path` (read with flotilla::read_file) at `pixel_size`. Throws RenderError.
  Font(const std::string& path, int pixel_size);

  // The glyph of c; characters outside printable ASCII map to '?'.
  const Glyph& glyph(char c) const;
  int text_width(std::string_view text) const;
  int ascender() const { return ascender_; }
  int line_height() const { return line_height_; }

  int atlas_width() const { return atlas_width_; }
  int atlas_height() const { return atlas_height_; }
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }  // one byte per texel
  // Texture coordinates of a fully covered texel, for untextured quads in the same draw call.
  float white_u() const { return white_u_; }
  float white_v() const { return white_v_; }

 private:
  static constexpr int kFirst = 32, kLast = 126;
  std::vector<Glyph> glyphs_;
  int ascender_ = 0, line_height_ = 0;
  int atlas_width_ = 0, atlas_height_ = 0;
  std::vector<std::uint8_t> atlas_;
  float white_u_ = 0, white_v_ = 0;
};

// The first of Debian's DejaVu Sans paths (fonts-dejavu-core) that exists, or "" when none does.
std::string default_font_path();

}  // namespace flotilla::render
