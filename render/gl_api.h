// The OpenGL 3.3 core functions the renderer uses, loaded through the context's own
// get-proc-address (OSMesa or EGL), so no GL loader library and no link-time libGL are needed.
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace flotilla::render {

// X(name, PFN type suffix): every GL entry point used by render/, loaded at context creation.
#define FLOTILLA_GL_FUNCTIONS(X)                                               \
  X(glGetString, PFNGLGETSTRINGPROC)                                           \
  X(glGetError, PFNGLGETERRORPROC)                                             \
  X(glGetIntegerv, PFNGLGETINTEGERVPROC)                                       \
  X(glViewport, PFNGLVIEWPORTPROC)                                             \
  X(glClearColor, PFNGLCLEARCOLORPROC)                                         \
  X(glClear, PFNGLCLEARPROC)                                                   \
  X(glEnable, PFNGLENABLEPROC)                                                 \
  X(glDisable, PFNGLDISABLEPROC)                                               \
  X(glBlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)                           \
  X(glDepthFunc, PFNGLDEPTHFUNCPROC)                                           \
  X(glDepthMask, PFNGLDEPTHMASKPROC)                                           \
  X(glFinish, PFNGLFINISHPROC)                                                 \
  X(glPixelStorei, PFNGLPIXELSTOREIPROC)                                       \
  X(glReadPixels, PFNGLREADPIXELSPROC)                                         \
  X(glGenBuffers, PFNGLGENBUFFERSPROC)                                         \
  X(glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                                   \
  X(glBindBuffer, PFNGLBINDBUFFERPROC)                                         \
  X(glBufferData, PFNGLBUFFERDATAPROC)                                         \
  X(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                               \
  X(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                         \
  X(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                               \
  X(glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)               \
  X(glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                       \
  X(glVertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC)                       \
  X(glCreateShader, PFNGLCREATESHADERPROC)                                     \
  X(glDeleteShader, PFNGLDELETESHADERPROC)                                     \
  X(glShaderSource, PFNGLSHADERSOURCEPROC)                                     \
  X(glCompileShader, PFNGLCOMPILESHADERPROC)                                   \
  X(glGetShaderiv, PFNGLGETSHADERIVPROC)                                       \
  X(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                             \
  X(glCreateProgram, PFNGLCREATEPROGRAMPROC)                                   \
  X(glDeleteProgram, PFNGLDELETEPROGRAMPROC)                                   \
  X(glAttachShader, PFNGLATTACHSHADERPROC)                                     \
  X(glBindAttribLocation, PFNGLBINDATTRIBLOCATIONPROC)                         \
  X(glLinkProgram, PFNGLLINKPROGRAMPROC)                                       \
  X(glGetProgramiv, PFNGLGETPROGRAMIVPROC)                                     \
  X(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                           \
  X(glUseProgram, PFNGLUSEPROGRAMPROC)                                         \
  X(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                         \
  X(glUniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                             \
  X(glUniform4f, PFNGLUNIFORM4FPROC)                                           \
  X(glUniform3f, PFNGLUNIFORM3FPROC)                                           \
  X(glUniform1i, PFNGLUNIFORM1IPROC)                                           \
  X(glDrawArrays, PFNGLDRAWARRAYSPROC)                                         \
  X(glDrawElementsInstanced, PFNGLDRAWELEMENTSINSTANCEDPROC)                   \
  X(glGenTextures, PFNGLGENTEXTURESPROC)                                       \
  X(glDeleteTextures, PFNGLDELETETEXTURESPROC)                                 \
  X(glBindTexture, PFNGLBINDTEXTUREPROC)                                       \
  X(glActiveTexture, PFNGLACTIVETEXTUREPROC)                                   \
  X(glTexImage2D, PFNGLTEXIMAGE2DPROC)                                         \
  X(glTexParameteri, PFNGLTEXPARAMETERIPROC)                                   \
  X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                               \
  X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                         \
  X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                               \
  X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                 \
  X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                             \
  X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                       \
  X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                             \
  X(glRenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC) \
  X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)               \
  X(glBlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)

// The loaded entry points; call as gl.glClear(...).
struct GlApi {
#define FLOTILLA_GL_MEMBER(name, type) type name = nullptr;
  FLOTILLA_GL_FUNCTIONS(FLOTILLA_GL_MEMBER)
#undef FLOTILLA_GL_MEMBER
};

// A context's get-proc-address: the entry point called `name`, or nullptr.
using GlProc = void (*)();
using GlProcLoader = std::function<GlProc(const char* name)>;

// Loads every function with `loader`. Throws RenderError naming the first one missing.
GlApi load_gl_api(const GlProcLoader& loader);

// Throws RenderError("<what>: GL error 0x...") when glGetError reports one.
void check_gl(const GlApi& gl, const std::string& what);

}  // namespace flotilla::render
