// libpng reading and writing with the simplified API (no setjmp in our code).
#include "render/png_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "render/render_error.h"

namespace flotilla::render {

void write_png(const std::string& path, const Image& image) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    throw RenderError("cannot write PNG '" + path + "': " + std::strerror(errno));
  }
  png_image out;
  std::memset(&out, 0, sizeof out);
  out.version = PNG_IMAGE_VERSION;
  out.width = static_cast<png_uint_32>(image.width);
  out.height = static_cast<png_uint_32>(image.height);
  // Written as RGB: convert by dropping alpha (every frame is opaque).
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
    std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
  }
  out.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_stdio(&out, f, 0, rgb.data(), 0, nullptr);
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    const std::string why = ok ? std::string("write failed") : std::string(out.message);
    png_image_free(&out);
    throw RenderError("cannot write PNG '" + path + "': " + why);
  }
}

Image read_png(const std::string& path) {
  png_image in;
  std::memset(&in, 0, sizeof in);
  in.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&in, path.c_str())) {
    const std::string why = in.message;
    png_image_free(&in);
    throw RenderError("cannot read PNG '" + path + "': " + why);
  }
  in.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(in.width), static_cast<int>(in.height));
  if (!png_image_finish_read(&in, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string why = in.message;
    png_image_free(&in);
    throw RenderError("cannot read PNG '" + path + "': " + why);
  }
  return image;
}

}  // namespace flotilla::render
