// The one exception type of render/: a user-facing, one-line reason (no file:line, since renderer
// failures are about the machine, the options or an output path, not about a source file).
#pragma once

#include <stdexcept>
#include <string>

namespace flotilla::render {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace flotilla::render
