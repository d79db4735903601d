// Current fields: uniform, river profile, Rankine vortex, bilinear grid, time variation.
#include "engine/fields/current_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flotilla::fields {
namespace {

TEST(CurrentField, Uniform) {
  world::CurrentSpec s;
  s.field = world::UniformCurrent{{0.2, -0.1}};
  CurrentField f(s);
  EXPECT_DOUBLE_EQ(f.velocity({5, 5}, 0).x(), 0.2);
  EXPECT_DOUBLE_EQ(f.velocity({-50, 3}, 99).y(), -0.1);
}

TEST(CurrentField, RiverParabolicProfile) {
  world::CurrentSpec s;
  s.field = world::RiverCurrent{{0, 0}, {100, 0}, 20.0, 0.5};
  CurrentField f(s);
  EXPECT_NEAR(f.velocity({50, 0}, 0).x(), 0.5, 1e-12);
  EXPECT_NEAR(f.velocity({50, 10}, 0).x(), 0.5 * 0.75, 1e-12);
  EXPECT_NEAR(f.velocity({50, -10}, 0).x(), 0.5 * 0.75, 1e-12);
  EXPECT_NEAR(f.velocity({50, 25}, 0).norm(), 0.0, 1e-12);
  EXPECT_NEAR(f.velocity({50, 0}, 0).y(), 0.0, 1e-12);
}

TEST(CurrentField, RankineVortex) {
  world::CurrentSpec s;
  s.field = world::VortexCurrent{{0, 0}, 10.0, 0.3};
  CurrentField f(s);
  EXPECT_NEAR(f.velocity({5, 0}, 0).y(), 0.15, 1e-12);  // solid body inside the core
  EXPECT_NEAR(f.velocity({10, 0}, 0).y(), 0.3, 1e-12);
  EXPECT_NEAR(f.velocity({0, 20}, 0).x(), -0.15, 1e-12);  // 1/r outside, counter-clockwise
}

TEST(CurrentField, GridBilinearAndClamped) {
  world::GridCurrent g;
  g.origin_m = {0, 0};
  g.spacing_m = 10.0;
  g.nx = 2;
  g.ny = 2;
  g.samples = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  world::CurrentSpec s;
  s.field = g;
  CurrentField f(s);
  EXPECT_NEAR(f.velocity({5, 5}, 0).x(), 0.5, 1e-12);
  EXPECT_NEAR(f.velocity({5, 5}, 0).y(), 0.5, 1e-12);
  EXPECT_NEAR(f.velocity({2.5, 7.5}, 0).x(), 0.25, 1e-12);
  EXPECT_NEAR(f.velocity({100, -100}, 0).x(), 1.0, 1e-12);  // nearest edge outside
  EXPECT_NEAR(f.velocity({100, -100}, 0).y(), 0.0, 1e-12);
}

TEST(CurrentField, TimeVariationScalesTheField) {
  world::CurrentSpec s;
  s.field = world::UniformCurrent{{0.2, 0.0}};
  s.variation = world::TimeVariation{0.5, 100.0, 0.0};
  CurrentField f(s);
  EXPECT_NEAR(f.velocity({0, 0}, 25.0).x(), 0.3, 1e-12);
  EXPECT_NEAR(f.velocity({0, 0}, 75.0).x(), 0.1, 1e-12);
}

}  // namespace
}  // namespace flotilla::fields
