// An 8-bit RGBA image, rows top to bottom (what the renderer produces and the writers consume), and
// the per-pixel comparison the golden-image tests use.
#pragma once

#include <cstdint>
#include <vector>

namespace flotilla::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  bool operator==(const Image& o) const = default;
};

struct ImageDifference {
  bool same_size = true;
  int max_channel_difference = 0;  // largest |a - b| over all pixels and R, G, B
  long pixels_over_tolerance = 0;  // pixels where some channel differs by more than the tolerance
  long pixel_count = 0;
  double mean_abs_difference = 0.0;  // over all R, G, B channels
  Image diff;                        // |a - b| per channel, amplified x4; red where over tolerance
};

// Compares R, G, B (alpha is ignored). `tolerance` is per channel.
ImageDifference compare_images(const Image& actual, const Image& expected, int tolerance);

}  // namespace flotilla::render
