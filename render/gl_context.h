// An offscreen OpenGL 3.3+ core context behind a small interface: OSMesa (the default, llvmpipe) or
// EGL surfaceless (Mesa's replacement for OSMesa, removed in Mesa 25.1). The renderer draws into
// its own framebuffer object, so a context needs nothing but to be current and to load functions.
#pragma once

#include <memory>
#include <string>

#include "render/gl_api.h"

namespace flotilla::render {

enum class GlBackend { kOsMesa, kEglSurfaceless };

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread (a context is used by one thread at a time).
  virtual void make_current() = 0;
  // The GL entry point `name` (nullptr when missing).
  virtual GlProc proc_address(const char* name) const = 0;
  // "osmesa" or "egl".
  virtual std::string backend_name() const = 0;
};

// Creates and makes current a core-profile 3.3+ context. Throws RenderError with the reason.
std::unique_ptr<GlContext> create_gl_context(GlBackend backend = GlBackend::kOsMesa);
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_surfaceless_context();

// "osmesa" or "egl"; throws RenderError for anything else.
GlBackend parse_gl_backend(const std::string& name);

}  // namespace flotilla::render
