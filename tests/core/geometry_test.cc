// Polygon predicates.
#include "engine/core/geometry.h"

#include <gtest/gtest.h>

#include <numbers>

namespace flotilla {
namespace {

Polygon square() {
  return Polygon{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
}

TEST(Geometry, AreaAndOrientation) {
  EXPECT_DOUBLE_EQ(signed_area(square()), 100.0);
  Polygon cw{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}};
  EXPECT_DOUBLE_EQ(signed_area(cw), -100.0);
}

TEST(Geometry, Contains) {
  EXPECT_TRUE(contains(square(), {5, 5}));
  EXPECT_TRUE(contains(square(), {0, 5}));  // boundary
  EXPECT_FALSE(contains(square(), {11, 5}));
  EXPECT_FALSE(contains(square(), {-0.001, 5}));
}

TEST(Geometry, SelfIntersection) {
  EXPECT_FALSE(find_self_intersection(square()).has_value());
  Polygon bowtie{{{0, 0}, {10, 10}, {10, 0}, {0, 10}}};
  auto hit = find_self_intersection(bowtie);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->first, 0u);
  EXPECT_EQ(hit->second, 2u);
}

TEST(Geometry, SegmentDistanceAndHits) {
  EXPECT_DOUBLE_EQ(distance_to_segment({5, 3}, {0, 0}, {10, 0}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_segment({-3, 4}, {0, 0}, {10, 0}), 5.0);
  EXPECT_TRUE(segment_hits_polygon(square(), {-5, 5}, {15, 5}));
  EXPECT_FALSE(segment_hits_polygon(square(), {-5, 15}, {15, 15}));
  EXPECT_TRUE(segment_hits_polygon(square(), {2, 2}, {3, 3}));  // inside
  EXPECT_DOUBLE_EQ(distance_to_boundary(square(), {5, 4}), 4.0);
}

TEST(Geometry, WrapAngle) {
  constexpr double kPi = std::numbers::pi;
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
}

}  // namespace
}  // namespace flotilla

namespace flotilla {
namespace {

TEST(Geometry, TriangulateConcavePolygonCoversItsArea) {
  // An L shape (concave) in clockwise order: 6 vertices -> 4 triangles of total area 75.
  Polygon l{{{0, 0}, {0, 10}, {5, 10}, {5, 5}, {10, 5}, {10, 0}}};
  const auto tris = triangulate(l);
  ASSERT_EQ(tris.size(), 4u);
  double area = 0.0;
  for (const auto& t : tris) {
    Polygon tri{{l.points[t[0]], l.points[t[1]], l.points[t[2]]}};
    EXPECT_GT(signed_area(tri), 0.0);  // counter-clockwise
    area += signed_area(tri);
  }
  EXPECT_NEAR(area, 75.0, 1e-9);
}

}  // namespace
}  // namespace flotilla
