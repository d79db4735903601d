// OSMesa context (core profile 3.3, llvmpipe): the default backend on Debian 12's Mesa 22.3.
// glcorearb.h (through gl_context.h) must come before osmesa.h's GL/gl.h: gl.h defines the
// GL_VERSION_1_x guards, which would make glcorearb.h skip the 1.0/1.1 function-pointer types.
#include "render/gl_context.h"
// (keep this order)
#include <GL/osmesa.h>

#include <vector>

#include "render/render_error.h"

namespace flotilla::render {
namespace {

class OsMesaContext : public GlContext {
 public:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw RenderError("cannot create an OSMesa OpenGL 3.3 core context");
    }
    // The renderer draws into its own framebuffer object; this buffer only makes it current.
    buffer_.assign(kSide * kSide * 4, 0);
    make_current();
  }
  ~OsMesaContext() override {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      throw RenderError("cannot make the OSMesa context current");
    }
  }
  GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }
  std::string backend_name() const override { return "osmesa"; }

 private:
  static constexpr int kSide = 4;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  return std::make_unique<OsMesaContext>();
}

}  // namespace flotilla::render
