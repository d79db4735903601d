// The GLSL 3.30 core programs of the renderer: flat (coloured, optionally textured by the glyph
// atlas: world overlays and the HUD), water (tinted by a current-speed texture) and mesh
// (instanced boat parts, lit).
#pragma once

#include "render/gl_api.h"

namespace flotilla::render {

// Vertex attribute locations, fixed in the sources.
struct FlatProgram {
  GLuint id = 0;
  GLint mvp = -1, atlas = -1;
};
struct WaterProgram {
  GLuint id = 0;
  GLint mvp = -1, rect = -1, tint = -1;
};
struct MeshProgram {
  GLuint id = 0;
  GLint view_projection = -1;
};

// Compile and link; throw RenderError with the driver's log on failure.
FlatProgram build_flat_program(const GlApi& gl);
WaterProgram build_water_program(const GlApi& gl);
MeshProgram build_mesh_program(const GlApi& gl);

}  // namespace flotilla::render
