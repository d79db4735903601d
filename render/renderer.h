// Frames of a run: the world of a trace header and the trace's records up to time t, drawn
// offscreen (OSMesa by default) into an RGBA image. Deterministic: the same trace, time and
// options give the same bytes on the same machine.
//
// Layers, back to front: land, water tinted by the current speed, flow arrows, dangerous areas
// (translucent), islands, obstacles, shorelines, base-station range, trails, locations (pending
// rings; visited discs in the visiting boat's colour), recharge stations, assembly points, boats
// (their URDF visual meshes, instanced, at full pose), then the HUD (FreeType text).
#pragma once

#include <memory>
#include <string>

#include "engine/sim/trace_format.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/image.h"

namespace flotilla::render {

struct RenderOptions {
  int width = 1280, height = 720;  // pixels, each 16..8192
  CameraSpec camera;               // top (default), chase:BOAT, free
  int msaa_samples = 0;            // 0: no multisampling; 2, 4 or 8
  double trail_s = 60.0;           // how far back boat trails reach
  // Boats drawn this many times their size; 0: automatic (top and free views enlarge boats to
  // about 2.2 % of the frame height so they stay visible on a whole lake; the chase view: 1).
  double boat_scale = 0.0;
  std::string font_path;  // "": default_font_path()
  GlBackend backend = GlBackend::kOsMesa;
  bool hud = true;
};

// Throws RenderError for an impossible size ("impossible frame size 0x720: width and height must
// be 16..8192 pixels") or multisample count.
void check_render_options(const RenderOptions& options);

class Renderer {
 public:
  // Loads the boats' models (model paths of the header, read with flotilla::read_file), the font,
  // and creates the GL context. Throws RenderError (GL, font, options, unknown chase boat) or
  // LoadError (a boat model).
  Renderer(const sim::TraceHeader& header, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame at simulated time t from the records of `trace` at or before t (the trace needs at
  // least one sample and the header this renderer was made for). `out` is resized as needed.
  // Frames in increasing time apply each mission record once (SceneStateCursor); an earlier time
  // replays the records from the start.
  void render(const sim::Trace& trace, double time_s, Image* out);
  Image render(const sim::Trace& trace, double time_s);

  // The camera of the last frame (pixel positions of world points, for tests).
  const CameraView& last_view() const;
  const RenderOptions& options() const;
  std::string gl_renderer() const;  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe ...; 4.5 ..."

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flotilla::render
