// Choosing a GL context backend.
#include "render/gl_context.h"

#include "render/render_error.h"

namespace flotilla::render {

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
  switch (backend) {
    case GlBackend::kOsMesa:
      return create_osmesa_context();
    case GlBackend::kEglSurfaceless:
      return create_egl_surfaceless_context();
  }
  throw RenderError("unknown GL backend");
}

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsMesa;
  if (name == "egl") return GlBackend::kEglSurfaceless;
  throw RenderError("unknown GL backend '" + name + "' (expected osmesa or egl)");
}

}  // namespace flotilla::render
