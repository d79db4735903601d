// ORCA collision avoidance (engine/sim/collision_avoidance.h): the velocity linear program, the
// half-planes and the COLREGs passing rule, without the physics.
#include "engine/sim/collision_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace flotilla::sim {
namespace {

HalfPlane plane(const Vec2& point, const Vec2& normal) {
  return HalfPlane{point, normal.normalized()};
}

double violation(const HalfPlane& h, const Vec2& v) {
  return -(v - h.point).dot(h.normal);
}

TEST(VelocityLp, NoConstraintsKeepsThePreferredVelocityOrClipsItToTheDisc) {
  const VelocityLpResult in = solve_velocity_lp({}, Vec2(0.3, -0.4), 1.0);
  EXPECT_TRUE(in.feasible);
  EXPECT_EQ(in.velocity, Vec2(0.3, -0.4));
  const VelocityLpResult out = solve_velocity_lp({}, Vec2(3.0, 4.0), 1.0);
  EXPECT_NEAR(out.velocity.x(), 0.6, 1e-12);
  EXPECT_NEAR(out.velocity.y(), 0.8, 1e-12);
}

TEST(VelocityLp, ASatisfiedConstraintChangesNothing) {
  const VelocityLpResult r =
      solve_velocity_lp({plane({0.0, 0.0}, {1.0, 0.0})}, Vec2(0.5, 0.2), 2.0);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.velocity, Vec2(0.5, 0.2));
}

TEST(VelocityLp, ClosestFeasibleVelocityIsTheProjection) {
  // x >= 1: the closest point to (0, 0.5) is (1, 0.5).
  const VelocityLpResult one =
      solve_velocity_lp({plane({1.0, 0.0}, {1.0, 0.0})}, Vec2(0.0, 0.5), 2.0);
  EXPECT_TRUE(one.feasible);
  EXPECT_NEAR(one.velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(one.velocity.y(), 0.5, 1e-12);
  // x >= 1 and y >= 1: the corner.
  const VelocityLpResult two = solve_velocity_lp(
      {plane({1.0, 0.0}, {1.0, 0.0}), plane({0.0, 1.0}, {0.0, 1.0})}, Vec2(0.0, 0.0), 2.0);
  EXPECT_TRUE(two.feasible);
  EXPECT_NEAR(two.velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(two.velocity.y(), 1.0, 1e-12);
  // The same with a slanted third constraint x + y >= 3 (the corner violates it): the closest
  // point of the remaining wedge to the origin is (1.5, 1.5).
  const VelocityLpResult three = solve_velocity_lp(
      {plane({1.0, 0.0}, {1.0, 0.0}), plane({0.0, 1.0}, {0.0, 1.0}), plane({1.5, 1.5}, {1.0, 1.0})},
      Vec2(0.0, 0.0), 3.0);
  EXPECT_TRUE(three.feasible);
  EXPECT_NEAR(three.velocity.x(), 1.5, 1e-12);
  EXPECT_NEAR(three.velocity.y(), 1.5, 1e-12);
}

TEST(VelocityLp, TheSpeedDiscBoundsTheOptimum) {
  // y >= 0.6 in a unit disc, preferred (2, 0): the optimum is on the circle at y = 0.6.
  const VelocityLpResult r =
      solve_velocity_lp({plane({0.0, 0.6}, {0.0, 1.0})}, Vec2(2.0, 0.0), 1.0);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.velocity.x(), 0.8, 1e-12);
  EXPECT_NEAR(r.velocity.y(), 0.6, 1e-12);
}

TEST(VelocityLp, InfeasibleConstraintsFallBackToTheLeastViolation) {
  // x >= 1 and x <= -1 cannot both hold: the least largest violation is 1, on x = 0.
  const std::vector<HalfPlane> c = {plane({1.0, 0.0}, {1.0, 0.0}), plane({-1.0, 0.0}, {-1.0, 0.0})};
  const VelocityLpResult r = solve_velocity_lp(c, Vec2(0.0, 0.5), 2.0);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR(r.velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(std::max(violation(c[0], r.velocity), violation(c[1], r.velocity)), 1.0, 1e-12);
  // Deterministic: the same input gives the same bits.
  const VelocityLpResult again = solve_velocity_lp(c, Vec2(0.0, 0.5), 2.0);
  EXPECT_EQ(again.velocity, r.velocity);
  // A constraint beyond the speed disc: as far into it as the disc allows.
  const VelocityLpResult far = solve_velocity_lp({plane({3.0, 0.0}, {1.0, 0.0})}, Vec2(0, 0), 2.0);
  EXPECT_FALSE(far.feasible);
  EXPECT_NEAR(far.velocity.x(), 2.0, 1e-12);
  EXPECT_NEAR(far.velocity.y(), 0.0, 1e-12);
}

TEST(VelocityLp, FallbackMinimisesTheLargestViolationOfThree) {
  // Three half-planes whose feasible sides point away from each other (120 degrees apart, each
  // 1 from the origin, so no common point): by symmetry the least largest violation is at the
  // origin, 1 for each.
  std::vector<HalfPlane> c;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * M_PI * i / 3.0;
    const Vec2 n(std::cos(a), std::sin(a));
    c.push_back(plane(n, n));
  }
  const VelocityLpResult r = solve_velocity_lp(c, Vec2(0.4, 0.3), 2.0);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR(r.velocity.norm(), 0.0, 1e-9);
  for (const HalfPlane& h : c) EXPECT_NEAR(violation(h, r.velocity), 1.0, 1e-9);
}

AvoidanceBody body(const Vec2& p, const Vec2& v, double r = 1.5) {
  return AvoidanceBody{p, v, r};
}

TEST(Orca, TimeToContact) {
  // 20 m apart, closing at 2 m/s, radii 1.5 + 1.5: contact after (20 - 3) / 2 s.
  EXPECT_NEAR(time_to_contact(body({0, 0}, {1, 0}), body({20, 0}, {-1, 0}), 30.0), 8.5, 1e-12);
  EXPECT_LT(time_to_contact(body({0, 0}, {1, 0}), body({20, 0}, {-1, 0}), 8.0), 0.0);
  EXPECT_LT(time_to_contact(body({0, 0}, {1, 0}), body({20, 10}, {-1, 0}), 30.0), 0.0);  // clear
  EXPECT_LT(time_to_contact(body({0, 0}, {-1, 0}), body({20, 0}, {1, 0}), 30.0), 0.0);   // apart
  EXPECT_EQ(time_to_contact(body({0, 0}, {0, 0}), body({2, 0}, {0, 0}), 30.0), 0.0);     // touching
}

TEST(Orca, AReciprocalPairIsCollisionFreeWithinTheHorizon) {
  // ORCA's guarantee (the paper's theorem): when both boats pick velocities in their half-planes,
  // they do not meet within the horizon. Head-on, crossing, and an oblique meeting.
  const double tau = 10.0;
  const std::vector<std::pair<AvoidanceBody, AvoidanceBody>> cases = {
      {body({0, 0}, {1.5, 0}), body({20, 0}, {-1.5, 0})},
      {body({-10, 0}, {1.5, 0}), body({0, -10}, {0, 1.5})},
      {body({0, 0}, {1.2, 0.3}), body({15, 4}, {-1.0, -0.5})},
  };
  for (const auto& [a, b] : cases) {
    ASSERT_GE(time_to_contact(a, b, tau), 0.0) << "the case must start on a collision course";
    const AvoidanceInput ia{a, {{b, true}}, {}, {tau, 0.05, 1.5}};
    const AvoidanceInput ib{b, {{a, true}}, {}, {tau, 0.05, 1.5}};
    const Vec2 va = safe_velocity(ia, a.velocity_mps);
    const Vec2 vb = safe_velocity(ib, b.velocity_mps);
    // The optimum lies on the half-planes' boundaries: the new relative velocity grazes the
    // velocity obstacle (the circles just touch at the closest approach), so test with radii 1 um
    // smaller.
    const double r = a.radius_m - 1e-6;
    EXPECT_LT(time_to_contact(body(a.position_m, va, r), body(b.position_m, vb, r), tau), 0.0)
        << "a " << va.transpose() << ", b " << vb.transpose();
  }
}

TEST(Orca, HeadOnBoatsBothTurnToStarboard) {
  // Exactly head-on: plain ORCA picks a leg by the sign of a zero determinant; the COLREGs rule
  // makes each boat pass the other on its port side, i.e. both turn right.
  const AvoidanceBody a = body({0, 0}, {1.5, 0});
  const AvoidanceBody b = body({20, 0}, {-1.5, 0});
  EXPECT_EQ(passing_rule(a, {b, true}, 10.0), Passing::kStarboard);
  EXPECT_EQ(passing_rule(b, {a, true}, 10.0), Passing::kStarboard);
  const Vec2 va = safe_velocity({a, {{b, true}}, {}, {10.0, 0.05, 1.5}}, a.velocity_mps);
  const Vec2 vb = safe_velocity({b, {{a, true}}, {}, {10.0, 0.05, 1.5}}, b.velocity_mps);
  EXPECT_LT(va.y(), -0.05) << "alpha (eastbound) turns south, to its right";
  EXPECT_GT(vb.y(), 0.05) << "bravo (westbound) turns north, to its right";
  // Slightly off the centre line to alpha's starboard side, the closest leg would have alpha pass
  // it on the left (turning north); the rule still takes the starboard leg.
  const AvoidanceBody b2 = body({20, -2.0}, {-1.5, 0});
  EXPECT_EQ(passing_rule(a, {b2, true}, 10.0), Passing::kStarboard);
  EXPECT_GT(orca_half_plane(a, {b2, true}, 10.0, 0.05, Passing::kClosest).normal.y(), 0.0);
  const Vec2 va2 = safe_velocity({a, {{b2, true}}, {}, {10.0, 0.05, 1.5}}, a.velocity_mps);
  EXPECT_LT(va2.y(), 0.0);
}

TEST(Orca, CrossingGiveWayPassesAstern) {
  // Bravo comes from alpha's starboard side (alpha gives way, rule 15): alpha turns right, to pass
  // behind bravo.
  const AvoidanceBody a = body({0, -10}, {0, 1.5});  // northbound
  const AvoidanceBody b = body({10, 0}, {-1.5, 0});  // westbound, on alpha's starboard bow
  EXPECT_EQ(passing_rule(a, {b, true}, 10.0), Passing::kStarboard);
  const Vec2 va = safe_velocity({a, {{b, true}}, {}, {10.0, 0.05, 1.5}}, a.velocity_mps);
  EXPECT_GT(va.x(), 0.05) << "alpha turns east, towards bravo's stern";
}

TEST(Orca, OvertakingAndObstaclesUseTheClosestSide) {
  const AvoidanceBody a = body({0, 0}, {1.5, 0});
  // Overtaking a slower boat ahead on the same course.
  EXPECT_EQ(passing_rule(a, {body({10, 0.5}, {0.5, 0}), true}, 10.0), Passing::kClosest);
  // A boat holding station (an obstacle, not an avoider).
  EXPECT_EQ(passing_rule(a, {body({10, 0}, {-1.0, 0}), false}, 10.0), Passing::kClosest);
  // The obstacle takes no share: the whole change is ours (twice the reciprocal one).
  const AvoidanceBody b = body({10, 0.5}, {0, 0});
  const HalfPlane mine = orca_half_plane(a, {b, false}, 10.0, 0.05, Passing::kClosest);
  const HalfPlane half = orca_half_plane(a, {b, true}, 10.0, 0.05, Passing::kClosest);
  EXPECT_NEAR((mine.point - a.velocity_mps).norm(), 2.0 * (half.point - a.velocity_mps).norm(),
              1e-12);
  EXPECT_EQ(mine.normal, half.normal);
}

TEST(Orca, FarOrClearNeighboursLeaveThePreferredVelocityBitForBit) {
  const AvoidanceBody a = body({0, 0}, {1.5, 0});
  const Vec2 pref(1.5, 0.0);
  // Beyond the horizon's reach.
  EXPECT_EQ(safe_velocity({a, {{body({200, 0}, {-1.5, 0}), true}}, {}, {10.0, 0.05, 1.5}}, pref),
            pref);
  // Near, but going away.
  EXPECT_EQ(safe_velocity({a, {{body({-8, 0}, {-1.5, 0}), true}}, {}, {10.0, 0.05, 1.5}}, pref),
            pref);
}

TEST(Orca, ShoresLimitTheDodgeNotThePathFollower) {
  // A bank 3 m to the south (y = -3), radius 1.5, horizon 10 s: towards it at most 0.15 m/s,
  const AvoidanceBody a = body({0, 0}, {1.5, 0});
  const ShoreSegment bank{{-50, -3}, {50, -3}};
  const HalfPlane h = shore_half_plane(a, bank, Vec2(1.5, 0.0), 10.0);
  EXPECT_NEAR(violation(h, Vec2(1.0, -0.15)), 0.0, 1e-12);
  EXPECT_GT(violation(h, Vec2(1.0, -0.5)), 0.0);
  // unless the path follower itself heads that way faster.
  const HalfPlane own = shore_half_plane(a, bank, Vec2(1.0, -1.0), 10.0);
  EXPECT_NEAR(violation(own, Vec2(1.0, -1.0)), 0.0, 1e-12);
  // Head-on with a boat coming the other way: without the bank alpha turns right, towards the bank
  // faster than it allows; with it, no faster than that.
  const AvoidanceBody b = body({20, 0}, {-1.5, 0});
  AvoidanceInput in{a, {{b, true}}, {}, {10.0, 0.05, 1.5}};
  const Vec2 free = safe_velocity(in, a.velocity_mps);
  const std::vector<ShoreSegment> shores{bank};
  in.shores = shores;
  const Vec2 banked = safe_velocity(in, a.velocity_mps);
  EXPECT_LT(free.y(), -0.15);
  EXPECT_GE(banked.y(), -0.15 - 1e-9);
  // The shores alone change nothing.
  const AvoidanceInput alone{a, {}, shores, {10.0, 0.05, 1.5}};
  EXPECT_EQ(safe_velocity(alone, Vec2(1.5, -1.0)), Vec2(1.5, -1.0));
}

TEST(Orca, OverlappingBoatsSeparate) {
  // Already touching (centres 2 m apart, radii 1.5 + 1.5): the half-plane points away from the
  // other boat and asks for separation within one control period.
  const AvoidanceBody a = body({0, 0}, {0, 0});
  const AvoidanceBody b = body({2, 0}, {0, 0});
  const HalfPlane h = orca_half_plane(a, {b, true}, 10.0, 0.05, Passing::kClosest);
  EXPECT_LT(h.normal.x(), -0.99);
  const Vec2 v = safe_velocity({a, {{b, true}}, {}, {10.0, 0.05, 1.5}}, Vec2(1.0, 0.0));
  EXPECT_LT(v.x(), 0.0);
}

}  // namespace
}  // namespace flotilla::sim
