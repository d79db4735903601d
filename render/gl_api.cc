// Loading the GL function table from a context's get-proc-address.
#include "render/gl_api.h"

#include <cstdio>

#include "render/render_error.h"

namespace flotilla::render {

GlApi load_gl_api(const GlProcLoader& loader) {
  GlApi gl;
#define FLOTILLA_GL_LOAD(name, type)                                            \
  gl.name = reinterpret_cast<type>(loader(#name));                              \
  if (gl.name == nullptr) {                                                     \
    throw RenderError(std::string("OpenGL function ") + #name + " is missing"); \
  }
  FLOTILLA_GL_FUNCTIONS(FLOTILLA_GL_LOAD)
#undef FLOTILLA_GL_LOAD
  return gl;
}

void check_gl(const GlApi& gl, const std::string& what) {
  const GLenum e = gl.glGetError();
  if (e == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", e);
  throw RenderError(what + ": OpenGL error " + code);
}

}  // namespace flotilla::render
