// Reactive boat-boat collision avoidance under the path follower: optimal reciprocal collision
// avoidance (ORCA; J. van den Berg, S. J. Guy, M. Lin, D. Manocha, "Reciprocal n-Body Collision
// Avoidance", Robotics Research (ISRR 2009), Springer STAR 70, 2011, pp. 3-19) with a COLREGs
// passing rule: head-on and crossing boats both alter to starboard and pass port side to port side
// (COLREGs rules 14, 15 and 17(c); as constraints on velocity obstacles in Y. Kuwata, M. T. Wolf,
// D. Zarzhitsky, T. L. Huntsberger, "Safe Maritime Autonomous Navigation With COLREGS, Using
// Velocity Obstacles", IEEE J. Oceanic Engineering 39(1), 2014). Written from the papers; no code
// of RVO2 is used.
//
// Everything is in the world frame on the water plane: positions in m, ground velocities in m/s.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "engine/core/geometry.h"

namespace flotilla::sim {

// A half-plane of velocities {v : (v - point) . normal >= 0}; `normal` has unit length.
struct HalfPlane {
  Vec2 point{0.0, 0.0};
  Vec2 normal{1.0, 0.0};
};

// The result of the velocity linear program.
struct VelocityLpResult {
  Vec2 velocity{0.0, 0.0};
  // True when every half-plane holds (within 1e-9 m/s). False: the half-planes have no common
  // point inside the speed disc, and `velocity` is the point of the disc whose largest violation
  // of any half-plane is least (ORCA's fallback, section 5.3 of the paper).
  bool feasible = true;
};

// The velocity closest to `preferred` with |v| <= max_speed_mps that lies in every half-plane
// (an incremental 2-D linear program in the constraints' order, de Berg et al., "Computational
// Geometry", ch. 4, with the distance to `preferred` as the objective). Deterministic: the same
// constraints in the same order give the same bits. Precondition: max_speed_mps >= 0.
VelocityLpResult solve_velocity_lp(const std::vector<HalfPlane>& constraints, const Vec2& preferred,
                                   double max_speed_mps);

// One boat as the avoidance sees it: the centre of its collision circle and its ground velocity.
struct AvoidanceBody {
  Vec2 position_m{0.0, 0.0};
  Vec2 velocity_mps{0.0, 0.0};
  double radius_m = 0.0;  // collision circle (the collision box's bounding circle plus a margin)
  double hull_radius_m = 0.0;  // the collision box's bounding circle alone
};

struct AvoidanceNeighbour {
  AvoidanceBody body;
  // True when the neighbour avoids too (it follows a path, or holds station with its motors on,
  // with avoidance on): each boat then takes half of the avoiding (ORCA's reciprocity). False
  // (coasting to learn the drift, idle, drifting, capsized, or avoidance off): an obstacle moving
  // at its velocity, avoided by this boat alone.
  bool reciprocal = false;
};

// Which side of the velocity obstacle an ORCA half-plane is built on.
enum class Passing {
  kClosest,    // ORCA: the boundary point closest to the relative velocity
  kStarboard,  // the right-hand leg: this boat passes with the other on its port side
};

struct AvoidanceParams {
  double time_horizon_s = 10.0;  // collisions later than this are not avoided yet
  double control_period_s = 0.05;
  double max_speed_mps = 1.5;  // the speed disc of the linear program
};

// A straight piece of shore (the water's edge, an island's or an obstacle's side).
struct ShoreSegment {
  Vec2 a{0.0, 0.0};
  Vec2 b{0.0, 0.0};
};

// Everything one boat needs at one control step: itself, the other boats in boat-index order, and
// the shore segments near it (in the world's order).
struct AvoidanceInput {
  AvoidanceBody self;
  std::vector<AvoidanceNeighbour> neighbours;
  std::span<const ShoreSegment> shores;  // not owned: the caller keeps them alive
  AvoidanceParams params;
};

// The ORCA half-plane of permitted velocities of `self` against `other` (the paper's ORCA_A|B^tau):
// u is the smallest change of the relative velocity that takes it out of the velocity obstacle
// truncated at the time horizon; a reciprocal neighbour leaves half of u to the other boat. Boats
// already overlapping use the control period as the horizon (they separate within one step).
// One change to the paper: on a collision course within the horizon, u goes to a leg of the cone
// (the right one for kStarboard, and for kClosest unless the relative velocity is clearly on the
// left) even where the cut-off circle is closer, because the cut-off's pure slowing-down brings
// boats aimed at each other to a stop bow to bow, and a closest leg that flips sides with every
// yaw of a boat aimed at another leaves it dithering.
HalfPlane orca_half_plane(const AvoidanceBody& self, const AvoidanceNeighbour& other,
                          double time_horizon_s, double control_period_s, Passing passing);

// The passing rule for a pair: kStarboard when both boats move (>= 0.3 m/s over the ground), both
// avoid, they are on a collision course within the horizon, and their courses differ by more than
// 67.5 degrees (head-on or crossing, COLREGs rules 14 and 15; overtaking, rule 13, takes the
// closest side). Symmetric: both boats of a pair get the same answer, and the starboard legs of the
// two boats are the same passing manoeuvre, so the rule breaks the head-on tie consistently.
Passing passing_rule(const AvoidanceBody& self, const AvoidanceNeighbour& other,
                     double time_horizon_s);

// The first time in [0, horizon] at which two circles moving at constant velocities touch, or a
// negative number when they do not (0 when they overlap now).
double time_to_contact(const AvoidanceBody& a, const AvoidanceBody& b, double horizon_s);

// The half-plane that keeps avoidance from pushing a boat onto a shore: towards the segment's
// nearest point (at distance d) the velocity may be at most (d - radius) / horizon, or what
// `preferred` itself has towards it if that is more (the path follower's own way is not the
// avoidance's business).
HalfPlane shore_half_plane(const AvoidanceBody& self, const ShoreSegment& shore,
                           const Vec2& preferred, double time_horizon_s);

// The safe ground velocity closest to `preferred`: one ORCA half-plane per neighbour that could be
// met within the horizon (neighbours in the input's order) and, when there is one, a shore
// half-plane per shore segment within reach, solved with solve_velocity_lp. Returns `preferred`
// unchanged (bit for bit) when it already satisfies every half-plane, and always when no
// neighbour is in reach (the shores alone never change the path follower's velocity).
Vec2 safe_velocity(const AvoidanceInput& input, const Vec2& preferred);

}  // namespace flotilla::sim
