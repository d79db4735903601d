// The renderer: GL resources, per-frame geometry and the HUD.
#include "render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/fields/current_field.h"
#include "engine/model/boat_model.h"
#include "render/font.h"
#include "render/render_error.h"
#include "render/scene_geometry.h"
#include "render/scene_state.h"
#include "render/shaders.h"
#include "render/tessellate.h"

namespace flotilla::render {
namespace {

constexpr Rgba kLand{0.36f, 0.42f, 0.30f, 1.0f};
constexpr Rgba kShore{0.83f, 0.77f, 0.58f, 1.0f};
constexpr Rgba kObstacle{0.45f, 0.43f, 0.42f, 1.0f};
constexpr Rgba kObstacleEdge{0.20f, 0.20f, 0.20f, 1.0f};
constexpr Rgba kDanger{0.92f, 0.16f, 0.12f, 0.30f};
constexpr Rgba kDangerEdge{0.92f, 0.16f, 0.12f, 0.85f};
constexpr Rgba kOtherArea{0.95f, 0.85f, 0.30f, 0.18f};
constexpr Rgba kRangeEdge{1.0f, 1.0f, 1.0f, 0.45f};
constexpr Rgba kArrow{1.0f, 1.0f, 1.0f, 0.45f};
constexpr Rgba kPending{1.0f, 1.0f, 1.0f, 0.85f};
constexpr Rgba kRecharge{1.0f, 0.85f, 0.10f, 1.0f};
constexpr Rgba kAssembly{0.30f, 0.95f, 0.45f, 1.0f};
constexpr Rgba kBase{0.95f, 0.95f, 0.95f, 1.0f};
constexpr Rgba kDark{0.05f, 0.05f, 0.07f, 1.0f};
constexpr Rgba kPanel{0.0f, 0.0f, 0.0f, 0.55f};
constexpr Rgba kText{0.95f, 0.95f, 0.95f, 1.0f};
constexpr Rgba kDim{0.70f, 0.72f, 0.75f, 1.0f};
constexpr Rgba kAlert{1.0f, 0.45f, 0.30f, 1.0f};

Eigen::Matrix4f to_gl(const Eigen::Matrix4d& m) {
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1.0;  // frames come out of glReadPixels top row first
  return (flip * m).cast<float>();
}

struct MeshPart {
  GLuint vao = 0, vertex_buffer = 0, index_buffer = 0, instance_buffer = 0;
  GLsizei index_count = 0;
  Eigen::Matrix4d part_transform = Eigen::Matrix4d::Identity();  // origin * diag(scale)
  Rgba rgba{};
};

struct ModelMeshes {
  std::vector<MeshPart> parts;
  double length_m = 1.0;
};

model::TriangleMesh box_mesh(const Eigen::Vector3d& size) {
  model::TriangleMesh m;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[a] = (k == 0 || k == 3 ? -1.0f : 1.0f) * h[a];
        p[b] = (k < 2 ? -1.0f : 1.0f) * h[b];
        m.vertices.push_back(p);
        m.normals.push_back(n);
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
  }
  return m;
}

std::vector<Eigen::Vector3f> vertex_normals(const model::TriangleMesh& m) {
  if (m.normals.size() == m.vertices.size()) return m.normals;
  std::vector<Eigen::Vector3f> n(m.vertices.size(), Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const auto a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
    const Eigen::Vector3f f = (m.vertices[b] - m.vertices[a]).cross(m.vertices[c] - m.vertices[a]);
    n[a] += f;
    n[b] += f;
    n[c] += f;
  }
  for (auto& v : n) v = v.norm() > 0.0f ? v.normalized() : Eigen::Vector3f::UnitZ();
  return n;
}

std::string format_time(double t_s) {
  char buf[48];
  const double t = std::max(0.0, t_s);
  const int minutes = static_cast<int>(t / 60.0);
  std::snprintf(buf, sizeof buf, "t = %.1f s (%d:%04.1f)", t_s, minutes, t - 60.0 * minutes);
  return buf;
}

}  // namespace

void check_render_options(const RenderOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
    throw RenderError("impossible frame size " + std::to_string(o.width) + "x" +
                      std::to_string(o.height) + ": width and height must be 16..8192 pixels");
  }
  if (o.msaa_samples != 0 && o.msaa_samples != 2 && o.msaa_samples != 4 && o.msaa_samples != 8) {
    throw RenderError("multisampling must be 0, 2, 4 or 8 samples");
  }
  if (!(o.trail_s >= 0.0) || !(o.boat_scale >= 0.0)) {
    throw RenderError("trail length and boat scale must not be negative");
  }
}

struct Renderer::Impl {
  sim::TraceHeader header;
  RenderOptions options;
  std::unique_ptr<GlContext> context;
  GlApi gl;
  FlatProgram flat;
  WaterProgram water;
  MeshProgram mesh;
  std::unique_ptr<Font> font;
  WorldBounds bounds;
  fields::CurrentField current;
  int chase_boat = -1;
  CameraView view;

  GLuint fbo = 0, colour_rb = 0, depth_rb = 0, resolve_fbo = 0, resolve_rb = 0;
  GLuint atlas_tex = 0, tint_tex = 0;
  GLuint water_vao = 0, water_vbo = 0;
  GLsizei water_count = 0;
  GLuint flat_vao = 0, flat_vbo = 0;
  int tint_nx = 0, tint_ny = 0;
  double tint_time_s = -1.0;
  bool tint_varies = false;

  std::vector<ModelMeshes> models;
  std::vector<int> boat_model;  // per boat: index into models
  std::vector<Vec2> arrow_points;
  double arrow_spacing_m = 10.0;
  double speed_scale_mps = 1.0;

  SceneStateCursor scene;  // frames usually come in time order: records are applied once

  // Per-frame scratch.
  FlatBuilder statics{0, 0}, world_layer{0, 0}, hud{0, 0};
  std::vector<float> instance_data;
  std::vector<Vec2> scratch_points;

  void init_gl();
  void load_models();
  void build_water();
  void build_statics(double px_m);
  void update_tint(double time_s);
  double boat_scale_for(double px_m) const;
  void build_world_layer(const sim::Trace& trace, const SceneState& s, double px_m, double t);
  void build_hud(const SceneState& s);
  void draw_flat(const FlatBuilder& b, const Eigen::Matrix4f& mvp);
  void draw_boats(const SceneState& s, double scale);
  void make_view(const SceneState& s);
};

void Renderer::Impl::init_gl() {
  context = create_gl_context(options.backend);
  gl = load_gl_api([this](const char* name) { return context->proc_address(name); });
  const int w = options.width, h = options.height;
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glGenRenderbuffers(1, &colour_rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_RGBA8, w, h);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
  gl.glGenRenderbuffers(1, &depth_rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_DEPTH_COMPONENT24,
                                      w, h);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
  if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("cannot create a " + std::to_string(w) + "x" + std::to_string(h) +
                      " framebuffer");
  }
  if (options.msaa_samples > 0) {
    gl.glGenFramebuffers(1, &resolve_fbo);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.glGenRenderbuffers(1, &resolve_rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, resolve_rb);
    gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, w, h);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb);
    if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("cannot create the multisample resolve framebuffer");
    }
  }
  check_gl(gl, "creating the framebuffer");
  flat = build_flat_program(gl);
  water = build_water_program(gl);
  mesh = build_mesh_program(gl);

  gl.glGenTextures(1, &atlas_tex);
  gl.glBindTexture(GL_TEXTURE_2D, atlas_tex);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font->atlas_width(), font->atlas_height(), 0, GL_RED,
                  GL_UNSIGNED_BYTE, font->atlas().data());
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glGenTextures(1, &tint_tex);
  gl.glBindTexture(GL_TEXTURE_2D, tint_tex);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  gl.glGenVertexArrays(1, &flat_vao);
  gl.glBindVertexArray(flat_vao);
  gl.glGenBuffers(1, &flat_vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, flat_vbo);
  const auto stride = static_cast<GLsizei>(sizeof(FlatVertex));
  gl.glEnableVertexAttribArray(0);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl.glEnableVertexAttribArray(1);
  gl.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(offsetof(FlatVertex, u)));
  gl.glEnableVertexAttribArray(2);
  gl.glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(offsetof(FlatVertex, r)));
  check_gl(gl, "setting up the renderer");
}

void Renderer::Impl::load_models() {
  std::map<std::string, int> by_path;
  for (const sim::TraceBoat& b : header.boats) {
    auto it = by_path.find(b.model_path);
    if (it == by_path.end()) {
      const model::BoatModel m =
          b.model_path.empty() ? model::default_boat_model() : model::load_boat_model(b.model_path);
      ModelMeshes mm;
      mm.length_m = std::max(0.1, m.collision_box_m.x());
      std::vector<model::VisualPart> parts = m.visuals;
      if (parts.empty()) {
        model::VisualPart box;
        box.mesh = box_mesh(m.collision_box_m);
        box.origin.translation() = m.collision_center_m;
        parts.push_back(box);
      }
      for (const model::VisualPart& part : parts) {
        MeshPart p;
        Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
        scale.diagonal().head<3>() = part.scale;
        p.part_transform = part.origin.matrix() * scale;
        p.rgba = {part.rgba[0], part.rgba[1], part.rgba[2], part.rgba[3]};
        const std::vector<Eigen::Vector3f> normals = vertex_normals(part.mesh);
        std::vector<float> interleaved;
        interleaved.reserve(part.mesh.vertices.size() * 6);
        for (std::size_t i = 0; i < part.mesh.vertices.size(); ++i) {
          for (int k = 0; k < 3; ++k) interleaved.push_back(part.mesh.vertices[i][k]);
          for (int k = 0; k < 3; ++k) interleaved.push_back(normals[i][k]);
        }
        gl.glGenVertexArrays(1, &p.vao);
        gl.glBindVertexArray(p.vao);
        gl.glGenBuffers(1, &p.vertex_buffer);
        gl.glBindBuffer(GL_ARRAY_BUFFER, p.vertex_buffer);
        gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * 4),
                        interleaved.data(), GL_STATIC_DRAW);
        gl.glEnableVertexAttribArray(0);
        gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
        gl.glEnableVertexAttribArray(1);
        gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<const void*>(12));
        gl.glGenBuffers(1, &p.index_buffer);
        gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.index_buffer);
        gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(part.mesh.indices.size() * 4),
                        part.mesh.indices.data(), GL_STATIC_DRAW);
        p.index_count = static_cast<GLsizei>(part.mesh.indices.size());
        gl.glGenBuffers(1, &p.instance_buffer);
        gl.glBindBuffer(GL_ARRAY_BUFFER, p.instance_buffer);
        for (GLuint k = 0; k < 5; ++k) {
          gl.glEnableVertexAttribArray(2 + k);
          gl.glVertexAttribPointer(2 + k, 4, GL_FLOAT, GL_FALSE, 80,
                                   reinterpret_cast<const void*>(std::uintptr_t{16u * k}));
          gl.glVertexAttribDivisor(2 + k, 1);
        }
        mm.parts.push_back(p);
      }
      it = by_path.emplace(b.model_path, static_cast<int>(models.size())).first;
      models.push_back(std::move(mm));
    }
    boat_model.push_back(it->second);
  }
  check_gl(gl, "uploading the boat meshes");
}

void Renderer::Impl::build_water() {
  std::vector<float> v;
  for (const auto& t : polygon_triangles(header.world.water)) {
    for (const Vec2& p : t) {
      v.push_back(static_cast<float>(p.x()));
      v.push_back(static_cast<float>(p.y()));
      v.push_back(0.0f);
    }
  }
  water_count = static_cast<GLsizei>(v.size() / 3);
  gl.glGenVertexArrays(1, &water_vao);
  gl.glBindVertexArray(water_vao);
  gl.glGenBuffers(1, &water_vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, water_vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * 4), v.data(), GL_STATIC_DRAW);
  gl.glEnableVertexAttribArray(0);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);

  // Current tint texture over the bounds and the flow arrow grid.
  const Vec2 size = bounds.max - bounds.min;
  tint_nx = 96;
  tint_ny = std::clamp(static_cast<int>(std::lround(96.0 * size.y() / size.x())), 8, 256);
  const auto& var = header.world.current.variation;
  tint_varies = var.has_value() && var->amplitude != 0.0;
  // Never below 0.5 m/s, so that a slow uniform current does not get the fastest tint.
  speed_scale_mps =
      std::max(0.5, current.nominal_max_speed_mps() * (1.0 + (var ? std::abs(var->amplitude) : 0)));
  arrow_spacing_m = std::max(size.x(), size.y()) / 26.0;
  const int ax = static_cast<int>(size.x() / arrow_spacing_m);
  const int ay = static_cast<int>(size.y() / arrow_spacing_m);
  for (int j = 0; j <= ay; ++j) {
    for (int i = 0; i <= ax; ++i) {
      const Vec2 p = bounds.min + Vec2((i + 0.5) * arrow_spacing_m, (j + 0.5) * arrow_spacing_m);
      if (!contains(header.world.water, p)) continue;
      bool on_land = false;
      for (const auto& o : header.world.islands) on_land = on_land || contains(o.polygon, p);
      for (const auto& o : header.world.obstacles) on_land = on_land || contains(o.polygon, p);
      if (!on_land) arrow_points.push_back(p);
    }
  }
}

void Renderer::Impl::update_tint(double time_s) {
  if (tint_time_s >= 0.0 && (!tint_varies || tint_time_s == time_s)) return;
  tint_time_s = time_s;
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(tint_nx) * tint_ny * 4);
  const Vec2 size = bounds.max - bounds.min;
  const double t = tint_varies ? time_s : 0.0;
  for (int j = 0; j < tint_ny; ++j) {
    for (int i = 0; i < tint_nx; ++i) {
      const Vec2 p =
          bounds.min + Vec2(size.x() * (i + 0.5) / tint_nx, size.y() * (j + 0.5) / tint_ny);
      const double f = std::clamp(current.velocity(p, t).norm() / speed_scale_mps, 0.0, 1.0);
      // Deep blue for still water to light cyan at the fastest current.
      const double r = 0.10 + 0.22 * f, g = 0.28 + 0.42 * f, b = 0.52 + 0.30 * f;
      std::uint8_t* o = texels.data() + (static_cast<std::size_t>(j) * tint_nx + i) * 4;
      o[0] = static_cast<std::uint8_t>(std::lround(255.0 * r));
      o[1] = static_cast<std::uint8_t>(std::lround(255.0 * g));
      o[2] = static_cast<std::uint8_t>(std::lround(255.0 * b));
      o[3] = 255;
    }
  }
  gl.glBindTexture(GL_TEXTURE_2D, tint_tex);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tint_nx, tint_ny, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  texels.data());
}

void Renderer::Impl::build_statics(double px) {
  statics = FlatBuilder(font->white_u(), font->white_v());
  const world::WorldSpec& w = header.world;
  for (const auto& a : w.areas) {
    const bool danger = a.kind == "dangerous";
    statics.triangles(polygon_triangles(a.polygon), 0.0f, danger ? kDanger : kOtherArea);
    statics.polyline(a.polygon.points, true, 1.5 * px, 0.0f, danger ? kDangerEdge : kOtherArea);
  }
  for (const auto& o : w.islands) {
    statics.triangles(polygon_triangles(o.polygon), 0.0f, kLand);
    statics.polyline(o.polygon.points, true, 2.0 * px, 0.0f, kShore, true);
  }
  for (const auto& o : w.obstacles) {
    statics.triangles(polygon_triangles(o.polygon), 0.0f, kObstacle);
    statics.polyline(o.polygon.points, true, 1.5 * px, 0.0f, kObstacleEdge);
  }
  statics.polyline(w.water.points, true, 2.5 * px, 0.0f, kShore, true);
  if (w.base_station) {
    const Vec2 c = w.base_station->position_m;
    const double r = w.base_station->radio_range_m;
    // The range as a ring only: a translucent disc over most of the frame costs a blended fill.
    statics.ring(c, r - 0.75 * px, r + 0.75 * px, 0.0f, kRangeEdge, 160);
  }
}

double Renderer::Impl::boat_scale_for(double px_m) const {
  if (options.boat_scale > 0.0) return options.boat_scale;
  if (options.camera.kind == CameraKind::kChase) return 1.0;
  double length = 1.0;
  for (const auto& m : models) length = std::max(length, m.length_m);
  const double wanted_px = std::max(8.0, 0.022 * options.height);
  return std::max(1.0, wanted_px * px_m / length);
}

void Renderer::Impl::build_world_layer(const sim::Trace& trace, const SceneState& s, double px,
                                       double t) {
  FlatBuilder& b = world_layer;
  b = statics;
  const world::WorldSpec& w = header.world;
  // Flow arrows, as long as the spacing at the fastest current.
  for (const Vec2& p : arrow_points) {
    const Vec2 v = current.velocity(p, t);
    const double f = std::min(1.0, v.norm() / speed_scale_mps);
    if (f < 0.05) continue;
    const Vec2 vec = v.normalized() * (0.75 * arrow_spacing_m * f);
    b.arrow(p - 0.5 * vec, vec, std::max(1.2 * px, 0.05 * arrow_spacing_m), 0.0f, kArrow);
  }
  // Trails: sample positions in the window, thinned to >= 2 px apart, then the boat itself.
  for (std::size_t i = 0; i < s.boats.size(); ++i) {
    const BoatView& bv = s.boats[i];
    std::vector<Vec2>& pts = scratch_points;
    pts.clear();
    for (std::size_t k = bv.trail_begin; k < bv.trail_end; ++k) {
      const auto& st = trace.samples[k].boats;
      if (i >= st.size()) continue;
      const Vec2 p(st[i].x_m, st[i].y_m);
      if (pts.empty() || (p - pts.back()).norm() >= 2.0 * px) pts.push_back(p);
    }
    pts.emplace_back(bv.state.x_m, bv.state.y_m);
    Rgba c = bv.colour;
    c[3] = 0.85f;
    b.fading_polyline(pts, 2.0 * px, 0.0f, c, 0.0f);
  }
  // Locations: pending rings, visited discs in the visitor's colour.
  const double loc_r = std::max(4.0 * px, 0.5);
  for (std::size_t k = 0; k < w.locations.size(); ++k) {
    const Vec2 p = w.locations[k].position_m;
    const int by = k < s.location_visitor.size() ? s.location_visitor[k] : -1;
    if (by >= 0 && by < static_cast<int>(s.boats.size())) {
      b.disc(p, loc_r, 0.0f, s.boats[static_cast<std::size_t>(by)].colour, 16);
      b.ring(p, loc_r, loc_r + px, 0.0f, kDark, 16);
    } else {
      b.ring(p, loc_r - 1.5 * px, loc_r, 0.0f, kPending, 16);
    }
  }
  const double mark = std::max(6.0 * px, 0.8);
  for (const auto& r : w.recharge_stations) {
    const Vec2 p = r.position_m;
    b.disc(p, mark + px, 0.0f, kDark, 20);
    b.disc(p, mark, 0.0f, kRecharge, 20);
    // A lightning-like bolt: two dark triangles.
    b.triangle(p + Vec2(0.15, 0.7) * mark, p + Vec2(-0.35, -0.05) * mark, p + Vec2(0.1, 0.0) * mark,
               0.0f, kDark);
    b.triangle(p + Vec2(-0.15, -0.7) * mark, p + Vec2(0.35, 0.05) * mark,
               p + Vec2(-0.1, 0.0) * mark, 0.0f, kDark);
  }
  for (const auto& a : w.assembly_points) {
    const Vec2 p = a.position_m;
    const double m = mark + px;
    b.triangle(p + Vec2(0, m), p + Vec2(-m, 0), p + Vec2(0, -m), 0.0f, kDark);
    b.triangle(p + Vec2(0, m), p + Vec2(0, -m), p + Vec2(m, 0), 0.0f, kDark);
    b.triangle(p + Vec2(0, mark), p + Vec2(-mark, 0), p + Vec2(0, -mark), 0.0f, kAssembly);
    b.triangle(p + Vec2(0, mark), p + Vec2(0, -mark), p + Vec2(mark, 0), 0.0f, kAssembly);
  }
  if (w.base_station) {
    const Vec2 p = w.base_station->position_m;
    b.disc(p, mark + px, 0.0f, kDark, 4);
    b.disc(p, mark, 0.0f, kBase, 4);
  }
}

void Renderer::Impl::build_hud(const SceneState& s) {
  hud = FlatBuilder(font->white_u(), font->white_v());
  const double W = options.width, H = options.height;
  const Font& f = *font;
  const double lh = f.line_height();
  const double pad = std::round(0.5 * lh);
  // Labels next to boats (not for crowds).
  if (s.boats.size() <= 20) {
    for (const BoatView& bv : s.boats) {
      const Eigen::Vector2d px =
          world_to_pixel(view, Eigen::Vector3d(bv.state.x_m, bv.state.y_m, bv.state.z_m));
      if (!std::isfinite(px.x()) || px.x() < 0 || px.y() < 0 || px.x() > W || px.y() > H) continue;
      const double x = px.x() + 0.6 * lh, y = px.y() - 0.4 * lh;
      hud.text(f, bv.name, x + 1, y + 1, kDark);
      hud.text(f, bv.name, x, y, bv.colour);
    }
  }
  // Left panel: time and one line per boat (as many as fit).
  const int max_lines = std::max(1, static_cast<int>((H * 0.85 - 2 * pad) / lh) - 1);
  const int shown =
      std::min(static_cast<int>(s.boats.size()),
               static_cast<int>(s.boats.size()) > max_lines ? max_lines - 1 : max_lines);
  double name_w = 0, state_w = 0;
  for (int i = 0; i < shown; ++i) {
    name_w = std::max(name_w,
                      static_cast<double>(f.text_width(s.boats[static_cast<std::size_t>(i)].name)));
    state_w = std::max(state_w, static_cast<double>(
                                    f.text_width(s.boats[static_cast<std::size_t>(i)].state_text)));
  }
  const std::string title =
      (header.scenario_name.empty() ? std::string("run") : header.scenario_name) + "   " +
      format_time(s.time_s);
  const double swatch = std::round(0.6 * lh);
  const double bar_w = std::round(4.0 * lh);
  const double pct_w = f.text_width("100%");
  const double row_w =
      swatch + pad * 0.5 + name_w + pad + bar_w + pad * 0.5 + pct_w + pad + state_w;
  const double panel_w = std::max(row_w, static_cast<double>(f.text_width(title))) + 2 * pad;
  const int rows = shown + (shown < static_cast<int>(s.boats.size()) ? 1 : 0);
  hud.rect(0, 0, panel_w, (rows + 1) * lh + 2 * pad, kPanel);
  double y = pad + f.ascender();
  hud.text(f, title, pad, y, kText);
  for (int i = 0; i < shown; ++i) {
    const BoatView& bv = s.boats[static_cast<std::size_t>(i)];
    y += lh;
    double x = pad;
    const double top = y - f.ascender() + 0.5 * (f.ascender() - swatch);
    hud.rect(x, top, x + swatch, top + swatch, bv.colour);
    x += swatch + 0.5 * pad;
    hud.text(f, bv.name, x, y, kText);
    x += name_w + pad;
    const double frac = std::clamp(bv.state.battery_fraction, 0.0, 1.0);
    const Rgba bar_colour = frac > 0.3    ? Rgba{0.35f, 0.85f, 0.35f, 1.0f}
                            : frac > 0.15 ? Rgba{0.95f, 0.75f, 0.15f, 1.0f}
                                          : Rgba{0.95f, 0.25f, 0.20f, 1.0f};
    hud.rect(x, top, x + bar_w, top + swatch, Rgba{0.25f, 0.25f, 0.25f, 1.0f});
    hud.rect(x, top, x + bar_w * frac, top + swatch, bar_colour);
    x += bar_w + 0.5 * pad;
    char pct[16];
    std::snprintf(pct, sizeof pct, "%d%%", static_cast<int>(std::lround(100.0 * frac)));
    hud.text(f, pct, x, y, kText);
    x += pct_w + pad;
    hud.text(f, bv.state_text, x, y, kDim);
  }
  if (shown < static_cast<int>(s.boats.size())) {
    y += lh;
    hud.text(
        f, "+ " + std::to_string(s.boats.size() - static_cast<std::size_t>(shown)) + " more boats",
        pad, y, kDim);
  }

  // Right panel: mission (incidents, operator, plans and their marked places).
  std::vector<std::pair<std::string, Rgba>> lines;
  for (const std::string& inc : s.incidents) lines.emplace_back("incident: " + inc, kAlert);
  if (s.mission) {
    if (s.incidents.empty()) lines.emplace_back("no incident", kDim);
    std::string op = "operator: " + std::to_string(s.operator_clicks) + " clicks";
    lines.emplace_back(op, kText);
    if (!s.last_operator_action.empty())
      lines.emplace_back("  last: " + s.last_operator_action, kDim);
    if (!s.help_queue.empty()) lines.emplace_back(s.help_queue, kText);
  }
  for (const auto& [plan, status] : s.plans)
    lines.emplace_back("plan " + plan + ": " + status, kText);
  const int max_places =
      std::max(0, static_cast<int>((H * 0.85 - 2 * pad) / lh) - static_cast<int>(lines.size()) - 1);
  int place_count = 0;
  for (const auto& [place, tokens] : s.plan_places) {
    if (place_count == max_places) {
      lines.emplace_back("  ...", kDim);
      break;
    }
    lines.emplace_back("  " + place + "  x" + std::to_string(tokens), kDim);
    ++place_count;
  }
  if (!lines.empty()) {
    double w = 0;
    for (const auto& l : lines) w = std::max(w, static_cast<double>(f.text_width(l.first)));
    const double x0 = W - w - 2 * pad;
    hud.rect(x0, 0, W, static_cast<double>(lines.size()) * lh + 2 * pad, kPanel);
    double yy = pad + f.ascender();
    for (const auto& l : lines) {
      hud.text(f, l.first, x0 + pad, yy, l.second);
      yy += lh;
    }
  }
}

void Renderer::Impl::draw_flat(const FlatBuilder& b, const Eigen::Matrix4f& mvp) {
  if (b.vertices().empty()) return;
  gl.glUseProgram(flat.id);
  gl.glUniformMatrix4fv(flat.mvp, 1, GL_FALSE, mvp.data());
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, atlas_tex);
  gl.glUniform1i(flat.atlas, 0);
  gl.glBindVertexArray(flat_vao);
  gl.glBindBuffer(GL_ARRAY_BUFFER, flat_vbo);
  gl.glBufferData(GL_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(b.vertices().size() * sizeof(FlatVertex)),
                  b.vertices().data(), GL_STREAM_DRAW);
  gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(b.vertices().size()));
}

void Renderer::Impl::draw_boats(const SceneState& s, double scale) {
  gl.glUseProgram(mesh.id);
  const Eigen::Matrix4f vp = to_gl(view.view_projection);
  gl.glUniformMatrix4fv(mesh.view_projection, 1, GL_FALSE, vp.data());
  for (std::size_t m = 0; m < models.size(); ++m) {
    for (MeshPart& part : models[m].parts) {
      instance_data.clear();
      for (std::size_t i = 0; i < s.boats.size() && i < boat_model.size(); ++i) {
        if (boat_model[i] != static_cast<int>(m)) continue;
        const sim::TraceBoatState& st = s.boats[i].state;
        Eigen::Affine3d pose = Eigen::Translation3d(st.x_m, st.y_m, st.z_m) *
                               Eigen::AngleAxisd(st.yaw_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(st.pitch_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(st.roll_rad, Eigen::Vector3d::UnitX()) *
                               Eigen::Scaling(scale);
        const Eigen::Matrix4f model_m = (pose.matrix() * part.part_transform).cast<float>();
        instance_data.insert(instance_data.end(), model_m.data(), model_m.data() + 16);
        const Rgba& c = s.boats[i].colour;
        for (int k = 0; k < 3; ++k) instance_data.push_back(part.rgba[k] * c[k]);
        instance_data.push_back(1.0f);
      }
      if (instance_data.empty() || part.index_count == 0) continue;
      gl.glBindVertexArray(part.vao);
      gl.glBindBuffer(GL_ARRAY_BUFFER, part.instance_buffer);
      gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_data.size() * 4),
                      instance_data.data(), GL_STREAM_DRAW);
      gl.glDrawElementsInstanced(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, nullptr,
                                 static_cast<GLsizei>(instance_data.size() / 20));
    }
  }
}

void Renderer::Impl::make_view(const SceneState& s) {
  ChaseTarget target;
  if (chase_boat >= 0 && chase_boat < static_cast<int>(s.boats.size())) {
    const auto& st = s.boats[static_cast<std::size_t>(chase_boat)].state;
    target.position_m = Eigen::Vector3d(st.x_m, st.y_m, st.z_m);
    target.yaw_rad = st.yaw_rad;
  }
  view = make_camera(options.camera.kind, bounds, options.width, options.height, target);
}

Renderer::Renderer(const sim::TraceHeader& header, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  check_render_options(options);
  Impl& m = *impl_;
  m.header = header;
  m.options = options;
  if (options.camera.kind == CameraKind::kChase) {
    std::string names;
    for (std::size_t i = 0; i < header.boats.size(); ++i) {
      if (header.boats[i].name == options.camera.boat) m.chase_boat = static_cast<int>(i);
      names += (i ? ", " : "") + header.boats[i].name;
    }
    if (m.chase_boat < 0) {
      throw RenderError("unknown boat '" + options.camera.boat +
                        "' for the chase camera (boats: " + names + ")");
    }
  }
  const std::string font_path = options.font_path.empty() ? default_font_path() : options.font_path;
  if (font_path.empty()) {
    throw RenderError("no HUD font found: install the Debian package fonts-dejavu-core");
  }
  const int size = std::max(9, static_cast<int>(std::lround(options.height / 48.0)));
  m.font = std::make_unique<Font>(font_path, size);
  m.bounds = world_bounds(header.world);
  m.current = fields::CurrentField(header.world.current);
  m.init_gl();
  m.load_models();
  m.build_water();
}

Renderer::~Renderer() = default;

const CameraView& Renderer::last_view() const {
  return impl_->view;
}
const RenderOptions& Renderer::options() const {
  return impl_->options;
}

std::string Renderer::gl_renderer() const {
  const auto* r = reinterpret_cast<const char*>(impl_->gl.glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(impl_->gl.glGetString(GL_VERSION));
  return std::string(r ? r : "?") + "; " + (v ? v : "?");
}

Image Renderer::render(const sim::Trace& trace, double time_s) {
  Image out;
  render(trace, time_s, &out);
  return out;
}

void Renderer::render(const sim::Trace& trace, double time_s, Image* out) {
  Impl& m = *impl_;
  if (trace.samples.empty()) throw RenderError("the trace has no samples to render");
  const SceneState s = m.scene.at(trace, time_s, m.options.trail_s);
  m.make_view(s);
  const double px = m.view.metres_per_pixel;
  if (m.statics.vertices().empty()) m.build_statics(px);
  if (m.options.camera.kind == CameraKind::kChase) m.build_statics(px);
  m.update_tint(time_s);
  m.build_world_layer(trace, s, px, time_s);
  if (m.options.hud) m.build_hud(s);

  GlApi& gl = m.gl;
  m.context->make_current();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  gl.glViewport(0, 0, m.options.width, m.options.height);
  gl.glClearColor(kLand[0], kLand[1], kLand[2], 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glDisable(GL_DEPTH_TEST);
  gl.glDisable(GL_CULL_FACE);
  gl.glEnable(GL_BLEND);
  gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const Eigen::Matrix4f mvp = to_gl(m.view.view_projection);

  // Water.
  gl.glUseProgram(m.water.id);
  gl.glUniformMatrix4fv(m.water.mvp, 1, GL_FALSE, mvp.data());
  const Vec2 size = m.bounds.max - m.bounds.min;
  gl.glUniform4f(m.water.rect, static_cast<float>(m.bounds.min.x()),
                 static_cast<float>(m.bounds.min.y()), static_cast<float>(1.0 / size.x()),
                 static_cast<float>(1.0 / size.y()));
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, m.tint_tex);
  gl.glUniform1i(m.water.tint, 0);
  gl.glBindVertexArray(m.water_vao);
  gl.glDrawArrays(GL_TRIANGLES, 0, m.water_count);

  m.draw_flat(m.world_layer, mvp);

  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glDisable(GL_BLEND);
  m.draw_boats(s, m.boat_scale_for(px));
  gl.glDisable(GL_DEPTH_TEST);
  gl.glEnable(GL_BLEND);

  if (m.options.hud) {
    Eigen::Matrix4f pixels = Eigen::Matrix4f::Identity();
    pixels(0, 0) = 2.0f / static_cast<float>(m.options.width);
    pixels(1, 1) = 2.0f / static_cast<float>(m.options.height);
    pixels(0, 3) = -1.0f;
    pixels(1, 3) = -1.0f;
    m.draw_flat(m.hud, pixels);
  }

  GLuint read_fbo = m.fbo;
  if (m.options.msaa_samples > 0) {
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.resolve_fbo);
    gl.glBlitFramebuffer(0, 0, m.options.width, m.options.height, 0, 0, m.options.width,
                         m.options.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read_fbo = m.resolve_fbo;
  }
  gl.glBindFramebuffer(GL_FRAMEBUFFER, read_fbo);
  if (out->width != m.options.width || out->height != m.options.height) {
    *out = Image(m.options.width, m.options.height);
  }
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.glReadPixels(0, 0, m.options.width, m.options.height, GL_RGBA, GL_UNSIGNED_BYTE,
                  out->rgba.data());
  check_gl(gl, "rendering a frame");
}

}  // namespace flotilla::render
