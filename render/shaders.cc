// Shader sources and program building.
#include "render/shaders.h"

#include <string>
#include <vector>

#include "render/render_error.h"

namespace flotilla::render {
namespace {

constexpr const char* kFlatVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_mvp;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_uv = a_uv;
  v_colour = a_colour;
}
)";
constexpr const char* kFlatFs = R"(#version 330 core
uniform sampler2D u_atlas;
in vec2 v_uv;
in vec4 v_colour;
out vec4 o_colour;
void main() {
  o_colour = vec4(v_colour.rgb, v_colour.a * texture(u_atlas, v_uv).r);
}
)";
constexpr const char* kWaterVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;
uniform vec4 u_rect;  // texture origin (xy, m) and 1 / size (zw, 1/m)
out vec2 v_tc;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_tc = (a_pos.xy - u_rect.xy) * u_rect.zw;
}
)";
constexpr const char* kWaterFs = R"(#version 330 core
uniform sampler2D u_tint;
in vec2 v_tc;
out vec4 o_colour;
void main() {
  o_colour = vec4(texture(u_tint, v_tc).rgb, 1.0);
}
)";
constexpr const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_m0;
layout(location = 3) in vec4 a_m1;
layout(location = 4) in vec4 a_m2;
layout(location = 5) in vec4 a_m3;
layout(location = 6) in vec4 a_colour;
uniform mat4 u_vp;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  mat4 m = mat4(a_m0, a_m1, a_m2, a_m3);
  gl_Position = u_vp * m * vec4(a_pos, 1.0);
  v_normal = mat3(m) * a_normal;
  v_colour = a_colour;
}
)";
constexpr const char* kMeshFs = R"(#version 330 core
in vec3 v_normal;
in vec4 v_colour;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  float light = 0.45 + 0.55 * abs(dot(n, normalize(vec3(0.35, -0.45, 0.82))));
  o_colour = vec4(v_colour.rgb * light, 1.0);
}
)";

GLuint compile(const GlApi& gl, GLenum type, const char* source, const char* name) {
  const GLuint s = gl.glCreateShader(type);
  gl.glShaderSource(s, 1, &source, nullptr);
  gl.glCompileShader(s);
  GLint ok = 0;
  gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096, '\0');
    gl.glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.glDeleteShader(s);
    throw RenderError(std::string("shader ") + name + " does not compile: " + log.data());
  }
  return s;
}

GLuint link(const GlApi& gl, const char* vs, const char* fs, const char* name) {
  const GLuint v = compile(gl, GL_VERTEX_SHADER, vs, name);
  const GLuint f = compile(gl, GL_FRAGMENT_SHADER, fs, name);
  const GLuint p = gl.glCreateProgram();
  gl.glAttachShader(p, v);
  gl.glAttachShader(p, f);
  gl.glLinkProgram(p);
  gl.glDeleteShader(v);
  gl.glDeleteShader(f);
  GLint ok = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096, '\0');
    gl.glGetProgramInfoLog(p, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.glDeleteProgram(p);
    throw RenderError(std::string("shader program ") + name + " does not link: " + log.data());
  }
  return p;
}

}  // namespace

FlatProgram build_flat_program(const GlApi& gl) {
  FlatProgram p;
  p.id = link(gl, kFlatVs, kFlatFs, "flat");
  p.mvp = gl.glGetUniformLocation(p.id, "u_mvp");
  p.atlas = gl.glGetUniformLocation(p.id, "u_atlas");
  return p;
}

WaterProgram build_water_program(const GlApi& gl) {
  WaterProgram p;
  p.id = link(gl, kWaterVs, kWaterFs, "water");
  p.mvp = gl.glGetUniformLocation(p.id, "u_mvp");
  p.rect = gl.glGetUniformLocation(p.id, "u_rect");
  p.tint = gl.glGetUniformLocation(p.id, "u_tint");
  return p;
}

MeshProgram build_mesh_program(const GlApi& gl) {
  MeshProgram p;
  p.id = link(gl, kMeshVs, kMeshFs, "mesh");
  p.view_projection = gl.glGetUniformLocation(p.id, "u_vp");
  return p;
}

}  // namespace flotilla::render
