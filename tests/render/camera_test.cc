// Cameras: the top view fits the whole world; a boat at a known position lands at the expected
// pixel, in the maths and in the rendered frame; the chase camera keeps its boat in view.
#include "render/camera.h"

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "tests/render/render_fixtures.h"
#include "tests/support/source_paths.h"

namespace flotilla::render {
namespace {

// A 100 m square of still water centred on the origin and one boat at (20, 10).
sim::Trace square_trace() {
  sim::Trace t;
  t.header.world.water.points = {{-50, -50}, {50, -50}, {50, 50}, {-50, 50}};
  t.header.world.current.field = world::UniformCurrent{{0.0, 0.0}};
  t.header.boats.push_back(
      {"solo", "airboat", test_support::source_dir() + "/models/airboat/airboat.urdf"});
  sim::TraceSample s;
  sim::TraceBoatState b;
  b.x_m = 20.0;
  b.y_m = 10.0;
  b.battery_fraction = 1.0;
  s.boats.push_back(b);
  t.samples.push_back(s);
  return t;
}

TEST(Camera, TopViewFitsTheWholeWorld) {
  const sim::Trace t = testing::small_trace();
  const WorldBounds b = world_bounds(t.header.world);
  const CameraView v = make_camera(CameraKind::kTop, b, 320, 180);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Vec2& p : t.header.world.water.points) {
    const Eigen::Vector2d px = world_to_pixel(v, {p.x(), p.y(), 0.0});
    min_x = std::min(min_x, px.x());
    max_x = std::max(max_x, px.x());
    min_y = std::min(min_y, px.y());
    max_y = std::max(max_y, px.y());
  }
  EXPECT_GE(min_x, 0.0);
  EXPECT_LE(max_x, 320.0);
  EXPECT_GE(min_y, 0.0);
  EXPECT_LE(max_y, 180.0);
  // Fitted, not lost in a corner: one axis spans more than 90 % of the frame.
  EXPECT_TRUE(max_x - min_x > 0.9 * 320 || max_y - min_y > 0.9 * 180);
}

TEST(Camera, TopViewPutsAWorldPointAtTheExpectedPixel) {
  const sim::Trace t = square_trace();
  const CameraView v = make_camera(CameraKind::kTop, world_bounds(t.header.world), 320, 180);
  // 108 m (the world and a 4 % margin each side) over 180 pixels: 0.6 m per pixel; centred.
  EXPECT_NEAR(v.metres_per_pixel, 0.6, 1e-12);
  const Eigen::Vector2d px = world_to_pixel(v, {20.0, 10.0, 0.0});
  EXPECT_NEAR(px.x(), 160.0 + 20.0 / 0.6, 1e-9);
  EXPECT_NEAR(px.y(), 90.0 - 10.0 / 0.6, 1e-9);
}

TEST(Camera, RenderedBoatLandsAtItsPixel) {
  const sim::Trace t = square_trace();
  RenderOptions o = testing::small_options();
  o.hud = false;
  Renderer r(t.header, o);
  const Image img = r.render(t, 0.0);
  const int x = static_cast<int>(160.0 + 20.0 / 0.6), y = static_cast<int>(90.0 - 10.0 / 0.6);
  const std::uint8_t* boat = img.pixel(x, y);
  // Boat 0 is red-orange; the water around it is blue.
  EXPECT_GT(boat[0], boat[2] + 40) << int{boat[0]} << "," << int{boat[1]} << "," << int{boat[2]};
  const std::uint8_t* water = img.pixel(x + 20, y);
  EXPECT_GT(water[2], water[0] + 40);
  // Nowhere else on the row of water is red.
  for (int k = 82; k < 238; k += 4) {  // the water spans x = 76.7 .. 243.3
    if (std::abs(k - x) < 12) continue;
    EXPECT_LT(img.pixel(k, y)[0], img.pixel(k, y)[2]) << "x=" << k;
  }
}

TEST(Camera, ChaseKeepsItsBoatInTheMiddle) {
  const sim::Trace t = square_trace();
  ChaseTarget target;
  target.position_m = {20.0, 10.0, 0.0};
  target.yaw_rad = 0.7;
  const CameraView v =
      make_camera(CameraKind::kChase, world_bounds(t.header.world), 320, 180, target);
  const Eigen::Vector2d px = world_to_pixel(v, target.position_m);
  EXPECT_NEAR(px.x(), 160.0, 1.0);
  EXPECT_GT(px.y(), 90.0);  // below the middle: the camera looks a little ahead
  EXPECT_LT(px.y(), 180.0);
}

TEST(Camera, FreeViewSeesTheWholeWorld) {
  const sim::Trace t = testing::small_trace();
  const CameraView v = make_camera(CameraKind::kFree, world_bounds(t.header.world), 320, 180);
  for (const Vec2& p : t.header.world.water.points) {
    const Eigen::Vector2d px = world_to_pixel(v, {p.x(), p.y(), 0.0});
    EXPECT_GE(px.x(), 0.0);
    EXPECT_LE(px.x(), 320.0);
    EXPECT_GE(px.y(), 0.0);
    EXPECT_LE(px.y(), 180.0);
  }
}

}  // namespace
}  // namespace flotilla::render
