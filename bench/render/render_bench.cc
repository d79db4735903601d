// Renderer throughput at 1280x720 (Google Benchmark; the `fps` counter is frames per second):
// render only and render + encode (the encoder on its own thread) for 10 and 100 boats of the
// airboat model on the lake, the H.264 encoder alone on synthetic frames, and a bare GL loop
// (clear, one draw call, read-back) as the floor of what any frame costs on this GL.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "engine/world/scenario_loader.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "render/shaders.h"
#include "render/video_encoder.h"

namespace flotilla::render {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

// The lake's world (worlds/lake.yaml) with `boats` airboats on lawnmower-ish
// paths, sampled at 10 Hz for 120 s, and a few mission records for the HUD.
sim::Trace lake_trace(int boats) {
  sim::Trace t;
  t.header.world =
      world::load_scenario(std::string(FLOTILLA_SOURCE_DIR) + "/worlds/lake.yaml").world;
  // A vortex instead of the lake's uniform current, so the tint texture has something to show.
  t.header.world.current.field = world::VortexCurrent{{80.0, 100.0}, 25.0, 0.5};
  const std::string model = std::string(FLOTILLA_SOURCE_DIR) + "/models/airboat/airboat.urdf";
  for (int b = 0; b < boats; ++b) {
    std::string name = "b";  // not `"b" + std::string&&`: GCC 12's bogus -Wrestrict (PR 105651)
    name += std::to_string(b);
    t.header.boats.push_back({name, "airboat", model});
  }
  for (int k = 0; k <= 1200; ++k) {
    sim::TraceSample s;
    s.tick = k;
    s.time_s = 0.1 * k;
    for (int b = 0; b < boats; ++b) {
      const double a = 0.05 * s.time_s + 0.7 * b;
      sim::TraceBoatState st;
      st.x_m = 150 + (40 + b % 7 * 10) * std::cos(a);
      st.y_m = 100 + (30 + b % 5 * 8) * std::sin(a);
      st.yaw_rad = a + 1.57;
      st.roll_rad = 0.1 * std::sin(s.time_s + b);
      st.battery_fraction = 1.0 - s.time_s / 300.0;
      st.mode = 2;
      s.boats.push_back(st);
    }
    t.samples.push_back(std::move(s));
  }
  t.mission.push_back({0, 0.0, sim::PlanStatusChanged{"survey", sim::PlanRunStatus::kRunning}});
  t.mission.push_back({0, 0.0, sim::PlanMarking{{{"survey/visit", boats}, {"survey/done", 0}}}});
  return t;
}

RenderOptions hd_options() {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  return o;
}

void BM_RenderOnly(benchmark::State& state) {
  const sim::Trace trace = lake_trace(static_cast<int>(state.range(0)));
  Renderer renderer(trace.header, hd_options());
  Image frame;
  double t = 0.0;
  for (auto _ : state) {
    renderer.render(trace, t, &frame);
    benchmark::DoNotOptimize(frame.rgba.data());
    t = std::fmod(t + 0.33, 120.0);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderAndEncode(benchmark::State& state) {
  const sim::Trace trace = lake_trace(static_cast<int>(state.range(0)));
  Renderer renderer(trace.header, hd_options());
  const std::string path =
      (std::filesystem::temp_directory_path() / "flotilla-render-bench.mp4").string();
  VideoSettings vs;
  vs.width = kWidth;
  vs.height = kHeight;
  std::int64_t frames = 0;
  {
    ThreadedVideoEncoder encoder(path, vs);
    double t = 0.0;
    for (auto _ : state) {
      Image frame = encoder.take_buffer();
      renderer.render(trace, t, &frame);
      encoder.submit(std::move(frame));
      t = std::fmod(t + 0.33, 120.0);
      ++frames;
    }
    encoder.finish();  // inside the timing: the frames are all encoded
  }
  std::filesystem::remove(path);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_EncoderAlone(benchmark::State& state) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "flotilla-encoder-bench.mp4").string();
  VideoSettings vs;
  vs.width = kWidth;
  vs.height = kHeight;
  // A moving gradient with a few edges: more work than flat colour, less than noise.
  std::vector<Image> frames;
  for (int k = 0; k < 8; ++k) {
    Image img(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        std::uint8_t* p = img.pixel(x, y);
        p[0] = static_cast<std::uint8_t>((x + 8 * k) / 5);
        p[1] = static_cast<std::uint8_t>(y / 3);
        p[2] = static_cast<std::uint8_t>(((x / 64 + y / 64 + k) % 2) * 160 + 60);
        p[3] = 255;
      }
    }
    frames.push_back(std::move(img));
  }
  std::int64_t n = 0;
  {
    VideoEncoder encoder(path, vs);
    for (auto _ : state) {
      encoder.add_frame(frames[static_cast<std::size_t>(n % 8)]);
      ++n;
    }
    encoder.finish();
  }
  std::filesystem::remove(path);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}

// The floor: an FBO of the same size, clear, one draw call of a few triangles, read back.
void BM_BareGlClearDraw(benchmark::State& state) {
  auto context = create_gl_context();
  const GlApi gl = load_gl_api([&](const char* n) { return context->proc_address(n); });
  GLuint fbo = 0, rb[2] = {0, 0};
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glGenRenderbuffers(2, rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, kWidth, kHeight);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_DEPTH_COMPONENT24, kWidth, kHeight);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  const FlatProgram flat = build_flat_program(gl);
  GLuint vao = 0, vbo = 0, tex = 0;
  gl.glGenVertexArrays(1, &vao);
  gl.glBindVertexArray(vao);
  gl.glGenBuffers(1, &vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
  // Two triangles covering the frame: x, y, z, u, v, r, g, b, a.
  const float quad[] = {-1, -1, 0, 0, 0, 0.2f, 0.4f, 0.8f, 1, 1,  -1, 0, 0, 0, 0.2f, 0.4f, 0.8f, 1,
                        1,  1,  0, 0, 0, 0.2f, 0.4f, 0.8f, 1, -1, -1, 0, 0, 0, 0.2f, 0.4f, 0.8f, 1,
                        1,  1,  0, 0, 0, 0.2f, 0.4f, 0.8f, 1, -1, 1,  0, 0, 0, 0.2f, 0.4f, 0.8f, 1};
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  for (GLuint i = 0; i < 3; ++i) gl.glEnableVertexAttribArray(i);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 36, nullptr);
  gl.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 36, reinterpret_cast<const void*>(12));
  gl.glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 36, reinterpret_cast<const void*>(20));
  const std::uint8_t white = 255;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &white);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glUseProgram(flat.id);
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  gl.glUniformMatrix4fv(flat.mvp, 1, GL_FALSE, identity);
  gl.glUniform1i(flat.atlas, 0);
  gl.glViewport(0, 0, kWidth, kHeight);
  Image frame(kWidth, kHeight);
  for (auto _ : state) {
    gl.glClearColor(0.3f, 0.4f, 0.3f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glDrawArrays(GL_TRIANGLES, 0, 6);
    gl.glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, frame.rgba.data());
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_BareGlClearDraw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderOnly)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncoderAlone)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderAndEncode)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace flotilla::render
