// Golden images: 320x180 frames of the fixed small trace against stored PNGs (tests/render/golden/)
// with a per-pixel tolerance. A failure reports the difference and writes the actual frame and a
// diff image next to the test binary. FLOTILLA_UPDATE_GOLDEN=1 rewrites the stored images.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/png_io.h"
#include "render/render_error.h"
#include "tests/render/render_fixtures.h"

namespace flotilla::render {
namespace {

constexpr int kTolerance = 24;             // per channel, 0..255
constexpr double kMaxBadFraction = 0.004;  // of the pixels, over the tolerance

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
  const std::string golden =
      std::string(FLOTILLA_SOURCE_DIR) + "/tests/render/golden/" + c.name + ".png";
  if (std::getenv("FLOTILLA_UPDATE_GOLDEN") != nullptr) {
    write_png(golden, actual);
    GTEST_SKIP() << "wrote " << golden;
  }
  const Image expected = read_png(golden);
  const ImageDifference d = compare_images(actual, expected, kTolerance);
  const double bad = d.pixel_count > 0 ? static_cast<double>(d.pixels_over_tolerance) /
                                             static_cast<double>(d.pixel_count)
                                       : 1.0;
  if (!d.same_size || bad > kMaxBadFraction) {
    const std::filesystem::path dir = FLOTILLA_RENDER_ARTIFACTS;
    std::filesystem::create_directories(dir);
    const std::string a = (dir / (std::string(c.name) + ".actual.png")).string();
    const std::string df = (dir / (std::string(c.name) + ".diff.png")).string();
    write_png(a, actual);
    if (d.same_size) write_png(df, d.diff);
    ADD_FAILURE() << c.name << ": " << d.pixels_over_tolerance << " of " << d.pixel_count
                  << " pixels differ by more than " << kTolerance << " (max difference "
                  << d.max_channel_difference << ", mean " << d.mean_abs_difference
                  << "); actual: " << a << ", diff: " << df;
  }
}

INSTANTIATE_TEST_SUITE_P(SmallTrace, Golden,
                         ::testing::Values(GoldenCase{"top_t0", "top", 0.0},
                                           GoldenCase{"top_t10", "top", 10.0},
                                           GoldenCase{"top_t17_5", "top", 17.5},
                                           GoldenCase{"chase_red_t10", "chase:red", 10.0},
                                           GoldenCase{"free_t15", "free", 15.0}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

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
