// Per-pixel image comparison.
#include "render/image.h"

#include <algorithm>
#include <cstdlib>

namespace flotilla::render {

ImageDifference compare_images(const Image& actual, const Image& expected, int tolerance) {
  ImageDifference d;
  if (actual.width != expected.width || actual.height != expected.height) {
    d.same_size = false;
    return d;
  }
  d.pixel_count = static_cast<long>(actual.width) * actual.height;
  d.diff = Image(actual.width, actual.height);
  double sum = 0.0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      std::uint8_t* o = d.diff.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int delta = std::abs(int{a[c]} - int{e[c]});
        worst = std::max(worst, delta);
        sum += delta;
        o[c] = static_cast<std::uint8_t>(std::min(255, delta * 4));
      }
      o[3] = 255;
      d.max_channel_difference = std::max(d.max_channel_difference, worst);
      if (worst > tolerance) {
        ++d.pixels_over_tolerance;
        o[0] = 255;
        o[1] = 0;
        o[2] = 0;
      }
    }
  }
  d.mean_abs_difference = sum / (3.0 * static_cast<double>(std::max(1L, d.pixel_count)));
  return d;
}

}  // namespace flotilla::render
