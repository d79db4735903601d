// Flat geometry building.
#include "render/scene_geometry.h"

#include <cmath>
#include <numbers>

namespace flotilla::render {

void FlatBuilder::append(const FlatBuilder& other) {
  vertices_.insert(vertices_.end(), other.vertices_.begin(), other.vertices_.end());
}

void FlatBuilder::vertex(double x, double y, float z, float u, float v, const Rgba& c) {
  vertices_.push_back(
      {static_cast<float>(x), static_cast<float>(y), z, u, v, c[0], c[1], c[2], c[3]});
}

void FlatBuilder::triangle(const Vec2& a, const Vec2& b, const Vec2& c, float z,
                           const Rgba& colour) {
  vertex(a.x(), a.y(), z, wu_, wv_, colour);
  vertex(b.x(), b.y(), z, wu_, wv_, colour);
  vertex(c.x(), c.y(), z, wu_, wv_, colour);
}

void FlatBuilder::triangles(const std::vector<std::array<Vec2, 3>>& tris, float z,
                            const Rgba& colour) {
  for (const auto& t : tris) triangle(t[0], t[1], t[2], z, colour);
}

// a-b on the side of colour ca, c-d (c opposite b, d opposite a) of colour cb.
void FlatBuilder::quad(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, float z,
                       const Rgba& ca, const Rgba& cb) {
  vertex(a.x(), a.y(), z, wu_, wv_, ca);
  vertex(b.x(), b.y(), z, wu_, wv_, ca);
  vertex(c.x(), c.y(), z, wu_, wv_, cb);
  vertex(a.x(), a.y(), z, wu_, wv_, ca);
  vertex(c.x(), c.y(), z, wu_, wv_, cb);
  vertex(d.x(), d.y(), z, wu_, wv_, cb);
}

void FlatBuilder::polyline(const std::vector<Vec2>& pts, bool closed, double width, float z,
                           const Rgba& colour, bool round_joins) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const std::size_t segments = closed ? n : n - 1;
  const double h = 0.5 * width;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2& p = pts[i];
    const Vec2& q = pts[(i + 1) % n];
    const Vec2 d = q - p;
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec2 nrm = Vec2(-d.y(), d.x()) * (h / len);
    // Extend each segment by half the width so corners close without gaps.
    const Vec2 ext = d * (h / len);
    quad(p - ext + nrm, p - ext - nrm, q + ext - nrm, q + ext + nrm, z, colour, colour);
  }
  if (round_joins) {
    for (const Vec2& p : pts) disc(p, h, z, colour, 10);
  }
}

void FlatBuilder::fading_polyline(const std::vector<Vec2>& pts, double width, float z,
                                  const Rgba& colour, float alpha_start) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  const double h = 0.5 * width;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2& p = pts[i];
    const Vec2& q = pts[i + 1];
    const Vec2 d = q - p;
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec2 nrm = Vec2(-d.y(), d.x()) * (h / len);
    const float fa = static_cast<float>(i) / static_cast<float>(n - 1);
    const float fb = static_cast<float>(i + 1) / static_cast<float>(n - 1);
    Rgba ca = colour, cb = colour;
    ca[3] = alpha_start + (colour[3] - alpha_start) * fa;
    cb[3] = alpha_start + (colour[3] - alpha_start) * fb;
    quad(p + nrm, p - nrm, q - nrm, q + nrm, z, ca, cb);
  }
}

void FlatBuilder::disc(const Vec2& c, double r, float z, const Rgba& colour, int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    triangle(c, c + r * Vec2(std::cos(a0), std::sin(a0)), c + r * Vec2(std::cos(a1), std::sin(a1)),
             z, colour);
  }
}

void FlatBuilder::ring(const Vec2& c, double inner, double outer, float z, const Rgba& colour,
                       int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const Vec2 u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
    quad(c + outer * u0, c + inner * u0, c + inner * u1, c + outer * u1, z, colour, colour);
  }
}

void FlatBuilder::arrow(const Vec2& tail, const Vec2& v, double width, float z,
                        const Rgba& colour) {
  const double len = v.norm();
  if (len <= 0.0) return;
  const Vec2 d = v / len;
  const Vec2 n(-d.y(), d.x());
  const double head = std::min(len * 0.45, width * 3.5);
  const Vec2 neck = tail + d * (len - head);
  quad(tail + n * (0.5 * width), tail - n * (0.5 * width), neck - n * (0.5 * width),
       neck + n * (0.5 * width), z, colour, colour);
  triangle(neck + n * (1.6 * width), neck - n * (1.6 * width), tail + v, z, colour);
}

void FlatBuilder::rect(double x0, double y0, double x1, double y1, const Rgba& colour) {
  quad(Vec2(x0, y0), Vec2(x0, y1), Vec2(x1, y1), Vec2(x1, y0), 0.0f, colour, colour);
}

double FlatBuilder::text(const Font& font, std::string_view s, double x, double baseline_y,
                         const Rgba& colour) {
  double pen = std::round(x);
  const double base = std::round(baseline_y);
  for (char ch : s) {
    const Glyph& g = font.glyph(ch);
    if (g.width > 0 && g.height > 0) {
      const double x0 = pen + g.bearing_x, y0 = base - g.bearing_y;
      const double x1 = x0 + g.width, y1 = y0 + g.height;
      vertex(x0, y0, 0.0f, g.u0, g.v0, colour);
      vertex(x0, y1, 0.0f, g.u0, g.v1, colour);
      vertex(x1, y1, 0.0f, g.u1, g.v1, colour);
      vertex(x0, y0, 0.0f, g.u0, g.v0, colour);
      vertex(x1, y1, 0.0f, g.u1, g.v1, colour);
      vertex(x1, y0, 0.0f, g.u1, g.v0, colour);
    }
    pen += g.advance;
  }
  return pen;
}

}  // namespace flotilla::render
