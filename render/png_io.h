// PNG files through libpng: 8-bit RGB out (the frame's alpha is dropped), RGB/RGBA/grey in.
#pragma once

#include <string>

#include "render/image.h"

namespace flotilla::render {

// Throws RenderError("cannot write PNG 'path': reason") on failure.
void write_png(const std::string& path, const Image& image);
// Throws RenderError when the file is missing or not a PNG.
Image read_png(const std::string& path);

}  // namespace flotilla::render
