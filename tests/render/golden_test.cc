// Golden images: 320x180 frames of the fixed small trace against stored PNGs (tests/render/golden/)
// with a tolerance tight enough that a missing boat fails. A failure reports the difference and
// writes the actual frame and a diff image next to the test binary. FLOTILLA_UPDATE_GOLDEN=1
// rewrites the stored images.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/png_io.h"
#include "render/render_error.h"
#include "tests/render/render_fixtures.h"
#include "tests/support/source_paths.h"

namespace flotilla::render {
namespace {

// A frame matches when at most kMaxBadPixels pixels differ by more than kTolerance in a channel
// (0..255). Sized so that one missing boat fails: at 320x180 the top view draws the boats at their
// minimum size (8 px long), and one hull alone then makes 27 to 30 pixels differ by more than 16;
// by more than 24 the blue hull on the water makes only 0 to 13, hence 16. The frames of this
// machine match the goldens exactly; the slack is for other Mesa builds. Guarded by the
// GoldenTolerance tests below.
constexpr int kTolerance = 16;
constexpr long kMaxBadPixels = 8;

long bad_pixels(const Image& actual, const Image& expected) {
  const ImageDifference d = compare_images(actual, expected, kTolerance);
  return d.same_size ? d.pixels_over_tolerance : d.pixel_count + 1;
}

struct GoldenCase {
  const char* name;
  const char* camera;
  double time_s;
};

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, FrameMatchesTheStoredImage) {
  const GoldenCase& c = GetParam();
  const sim::Trace trace = testing::small_trace();
  Renderer renderer(trace.header, testing::small_options(c.camera));
  const Image actual = renderer.render(trace, c.time_s);
  const std::string golden = test_support::source_dir() + "/tests/render/golden/" + c.name + ".png";
  if (std::getenv("FLOTILLA_UPDATE_GOLDEN") != nullptr) {
    write_png(golden, actual);
    GTEST_SKIP() << "wrote " << golden;
  }
  const Image expected = read_png(golden);
  const ImageDifference d = compare_images(actual, expected, kTolerance);
  if (!d.same_size || d.pixels_over_tolerance > kMaxBadPixels) {
    const std::filesystem::path dir = FLOTILLA_RENDER_ARTIFACTS;
    std::filesystem::create_directories(dir);
    const std::string a = (dir / (std::string(c.name) + ".actual.png")).string();
    const std::string df = (dir / (std::string(c.name) + ".diff.png")).string();
    write_png(a, actual);
    if (d.same_size) write_png(df, d.diff);
    ADD_FAILURE() << c.name << ": " << d.pixels_over_tolerance << " of " << d.pixel_count
                  << " pixels differ by more than " << kTolerance << " (at most " << kMaxBadPixels
                  << " may; max difference " << d.max_channel_difference << ", mean "
                  << d.mean_abs_difference << "); actual: " << a << ", diff: " << df;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTrace, Golden,
                         ::testing::Values(GoldenCase{"top_t0", "top", 0.0},
                                           GoldenCase{"top_t10", "top", 10.0},
                                           GoldenCase{"top_t17_5", "top", 17.5},
                                           GoldenCase{"chase_red_t10", "chase:red", 10.0},
                                           GoldenCase{"free_t15", "free", 15.0}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

Image stored(const char* name) {
  return read_png(test_support::source_dir() + "/tests/render/golden/" + name + ".png");
}

// The tolerance above cannot hide one boat at its minimum size. In the top view a boat lifted 10
// km above the water leaves the view volume: only its hull is gone (label, trail and HUD line stay
// where they were), and each such frame fails.
TEST(GoldenTolerance, OneMissingHullFails) {
  for (const GoldenCase& c : {GoldenCase{"top_t0", "top", 0.0}, GoldenCase{"top_t10", "top", 10.0},
                              GoldenCase{"top_t17_5", "top", 17.5}}) {
    const sim::Trace trace = testing::small_trace();
    const Image expected = stored(c.name);
    Renderer renderer(trace.header, testing::small_options(c.camera));
    ASSERT_LE(bad_pixels(renderer.render(trace, c.time_s), expected), kMaxBadPixels) << c.name;
    for (std::size_t boat = 0; boat < trace.header.boats.size(); ++boat) {
      sim::Trace lifted = trace;
      for (sim::TraceSample& sample : lifted.samples) sample.boats[boat].z_m = 1e4;
      const long bad = bad_pixels(renderer.render(lifted, c.time_s), expected);
      EXPECT_GT(bad, kMaxBadPixels)
          << c.name << ": the frame without the hull of " << trace.header.boats[boat].name
          << " passes (" << bad << " pixels over the tolerance)";
    }
  }
}

// In every view, a frame without one of the boats (taken out of the trace) or without the hulls
// (drawn too small to see) fails.
TEST(GoldenTolerance, AMissingBoatFailsInEveryView) {
  for (const GoldenCase& c :
       {GoldenCase{"top_t10", "top", 10.0}, GoldenCase{"chase_red_t10", "chase:red", 10.0},
        GoldenCase{"free_t15", "free", 15.0}}) {
    const sim::Trace trace = testing::small_trace();
    const Image expected = stored(c.name);
    sim::Trace without_blue = trace;  // "blue" is the second boat
    without_blue.header.boats.erase(without_blue.header.boats.begin() + 1);
    for (sim::TraceSample& sample : without_blue.samples) {
      sample.boats.erase(sample.boats.begin() + 1);
    }
    Renderer one_boat(without_blue.header, testing::small_options(c.camera));
    EXPECT_GT(bad_pixels(one_boat.render(without_blue, c.time_s), expected), kMaxBadPixels)
        << c.name << ": a frame without the blue boat passes";

    RenderOptions no_hulls = testing::small_options(c.camera);
    no_hulls.boat_scale = 1e-4;
    Renderer hidden(trace.header, no_hulls);
    EXPECT_GT(bad_pixels(hidden.render(trace, c.time_s), expected), kMaxBadPixels)
        << c.name << ": a frame without hulls passes";
  }
}

TEST(Determinism, SameTraceAndTimeGiveIdenticalBytes) {
  const sim::Trace trace = testing::small_trace();
  Renderer a(trace.header, testing::small_options());
  const Image first = a.render(trace, 7.25);
  a.render(trace, 13.0);  // another frame in between must not leave state behind
  EXPECT_TRUE(a.render(trace, 7.25) == first);
  Renderer b(trace.header, testing::small_options());
  EXPECT_TRUE(b.render(trace, 7.25) == first);
}

TEST(Determinism, CompareImagesReportsTheDifference) {
  Image x(4, 4), y(4, 4);
  y.pixel(1, 2)[1] = 100;
  const ImageDifference d = compare_images(x, y, 10);
  EXPECT_EQ(d.pixels_over_tolerance, 1);
  EXPECT_EQ(d.max_channel_difference, 100);
  EXPECT_EQ(d.diff.pixel(1, 2)[0], 255);  // marked red
  EXPECT_FALSE(compare_images(x, Image(3, 4), 10).same_size);
}

}  // namespace
}  // namespace flotilla::render

namespace flotilla::render {
namespace {

TEST(Backends, EglSurfacelessDrawsTheSameFrameAsOsMesa) {
  const sim::Trace trace = testing::small_trace();
  RenderOptions egl = testing::small_options();
  egl.backend = GlBackend::kEglSurfaceless;
  std::unique_ptr<Renderer> with_egl;
  try {
    with_egl = std::make_unique<Renderer>(trace.header, egl);
  } catch (const RenderError& e) {
    GTEST_SKIP() << "no EGL surfaceless context here: " << e.what();
  }
  Renderer with_osmesa(trace.header, testing::small_options());
  const ImageDifference d =
      compare_images(with_egl->render(trace, 10.0), with_osmesa.render(trace, 10.0), 2);
  EXPECT_EQ(d.pixels_over_tolerance, 0) << "max difference " << d.max_channel_difference;
}

}  // namespace
}  // namespace flotilla::render
