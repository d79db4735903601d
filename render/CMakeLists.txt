# render/: offscreen frames of a run (OSMesa, or EGL surfaceless), HUD text (FreeType), PNG (libpng)
# and MP4 (libavcodec/libavformat). flotilla::render depends on core, fields, model and the trace
# types, never Bullet; flotilla::render_live adds rendering during a run and links the simulation.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

flotilla_library(render
  SOURCES gl_api.cc osmesa_context.cc egl_context.cc gl_context.cc image.cc png_io.cc font.cc
          camera.cc tessellate.cc scene_state.cc scene_geometry.cc renderer.cc shaders.cc
          video_encoder.cc frame_schedule.cc frame_output.cc render_job.cc trace_playback.cc
  PUBLIC_DEPS Threads::Threads
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::EGL PkgConfig::FREETYPE PkgConfig::LIBPNG
               PkgConfig::LIBAV)

flotilla_library(render_live
  SOURCES live_trace.cc live_frames.cc)
