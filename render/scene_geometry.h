// CPU-side vertex building for the flat program: filled polygons, thick lines, discs, rings,
// arrows (world space, metres) and rectangles and text (HUD, pixels). One vertex format, so a
// whole layer is one draw call.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "engine/core/geometry.h"
#include "render/font.h"
#include "render/scene_state.h"

namespace flotilla::render {

struct FlatVertex {
  float x, y, z;
  float u, v;
  float r, g, b, a;
};

class FlatBuilder {
 public:
  // (white_u, white_v): an atlas texel of full coverage, used by every untextured shape.
  FlatBuilder(float white_u, float white_v) : wu_(white_u), wv_(white_v) {}

  void clear() { vertices_.clear(); }
  const std::vector<FlatVertex>& vertices() const { return vertices_; }
  void append(const FlatBuilder& other);

  void triangle(const Vec2& a, const Vec2& b, const Vec2& c, float z, const Rgba& colour);
  void triangles(const std::vector<std::array<Vec2, 3>>& tris, float z, const Rgba& colour);
  // A thick polyline (butt ends, small joins covered by a disc at each corner when round_joins).
  void polyline(const std::vector<Vec2>& points, bool closed, double width, float z,
                const Rgba& colour, bool round_joins = false);
  // A polyline whose alpha rises from alpha_start (first point) to colour's alpha (last point).
  void fading_polyline(const std::vector<Vec2>& points, double width, float z, const Rgba& colour,
                       float alpha_start);
  void disc(const Vec2& centre, double radius, float z, const Rgba& colour, int segments = 20);
  void ring(const Vec2& centre, double inner, double outer, float z, const Rgba& colour,
            int segments = 28);
  // An arrow from `tail` along `vector` (its length is the arrow's), shaft `width` wide.
  void arrow(const Vec2& tail, const Vec2& vector, double width, float z, const Rgba& colour);

  // HUD (pixel coordinates, y down).
  void rect(double x0, double y0, double x1, double y1, const Rgba& colour);
  // Text with its baseline at y; returns the pen position after the last glyph.
  double text(const Font& font, std::string_view s, double x, double baseline_y,
              const Rgba& colour);

 private:
  void vertex(double x, double y, float z, float u, float v, const Rgba& c);
  void quad(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, float z, const Rgba& ca,
            const Rgba& cb);
  float wu_, wv_;
  std::vector<FlatVertex> vertices_;
};

}  // namespace flotilla::render
