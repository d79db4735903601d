// ORCA half-planes, the COLREGs passing rule and the 2-D velocity linear program (see the header
// for the method and its sources).
#include "engine/sim/collision_avoidance.h"

#include <algorithm>
#include <cmath>

namespace flotilla::sim {
namespace {

constexpr double kParallel = 1e-12;          // |direction . normal| below this: parallel lines
constexpr double kMinCourseSpeed_mps = 0.3;  // slower boats have no course for the passing rule
constexpr double kOvertakingCourse_rad = 1.1780972450961724;  // 67.5 deg: COLREGs rule 13's arc

double det(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// What the 1-D and 2-D programs optimise: the distance to a target point, or the extent along a
// direction (the fallback's inner program).
struct Objective {
  Vec2 vector{0.0, 0.0};
  bool direction = false;
};

// The optimum on the boundary line of constraint `i`, subject to constraints 0..i-1 and the disc
// of radius `r`. False when that part of the line is empty.
bool solve_on_line(const std::vector<HalfPlane>& c, std::size_t i, double r, const Objective& obj,
                   Vec2& out) {
  const Vec2& p = c[i].point;
  const Vec2 d(-c[i].normal.y(), c[i].normal.x());  // along the line
  // The disc: |p + t d|^2 <= r^2.
  const double pd = p.dot(d);
  const double disc = pd * pd + r * r - p.squaredNorm();
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  double lo = -pd - s;
  double hi = -pd + s;
  for (std::size_t j = 0; j < i; ++j) {
    // (p + t d - p_j) . n_j >= 0  <=>  t (d . n_j) >= (p_j - p) . n_j
    const double denom = d.dot(c[j].normal);
    const double numer = (c[j].point - p).dot(c[j].normal);
    if (std::abs(denom) <= kParallel) {
      if (numer > 0.0) return false;  // parallel and on its wrong side
      continue;
    }
    const double t = numer / denom;
    if (denom > 0.0) {
      lo = std::max(lo, t);
    } else {
      hi = std::min(hi, t);
    }
    if (lo > hi) return false;
  }
  double t = 0.0;
  if (obj.direction) {
    const double along = obj.vector.dot(d);
    if (along > kParallel) {
      t = hi;
    } else if (along < -kParallel) {
      t = lo;
    } else {
      t = std::clamp(-pd, lo, hi);  // perpendicular: the point of the line nearest the origin
    }
  } else {
    t = std::clamp((obj.vector - p).dot(d), lo, hi);
  }
  out = p + t * d;
  return true;
}

// The incremental 2-D program over constraints in order; returns c.size() when it succeeds, else
// the index of the first constraint that cannot be met (v then holds the optimum of those before).
std::size_t solve_2d(const std::vector<HalfPlane>& c, double r, const Objective& obj, Vec2& v) {
  if (obj.direction) {
    v = obj.vector * r;  // obj.vector has unit length
  } else {
    v = obj.vector;
    const double n = v.norm();
    if (n > r) v *= r / n;
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if ((v - c[i].point).dot(c[i].normal) >= 0.0) continue;
    Vec2 on_line;
    if (!solve_on_line(c, i, r, obj, on_line)) return i;
    v = on_line;
  }
  return c.size();
}

// The fallback when the constraints have no common point: from constraint `first` on, minimise
// the largest violation max_i -(v - p_i) . n_i over the disc. Where constraint i is violated more
// than the best so far, the new optimum has i as (one of) the most violated: minimise its
// violation subject to "no earlier constraint violated more than i", each such condition again a
// half-plane.
Vec2 least_violation(const std::vector<HalfPlane>& c, std::size_t first, double r, Vec2 v) {
  double worst = 0.0;
  std::vector<HalfPlane> projected;
  for (std::size_t i = first; i < c.size(); ++i) {
    const HalfPlane& ci = c[i];
    if (-(v - ci.point).dot(ci.normal) <= worst) continue;
    projected.clear();
    for (std::size_t j = 0; j < i; ++j) {
      // viol_j(v) <= viol_i(v)  <=>  v . (n_j - n_i) >= p_j . n_j - p_i . n_i
      const Vec2 dn = c[j].normal - ci.normal;
      const double len = dn.norm();
      if (len < 1e-9) continue;  // same direction: i stays the more violated one everywhere
      const double rhs = c[j].point.dot(c[j].normal) - ci.point.dot(ci.normal);
      projected.push_back({dn * (rhs / (len * len)), dn / len});
    }
    Vec2 best;
    if (solve_2d(projected, r, Objective{ci.normal, true}, best) == projected.size()) v = best;
    worst = -(v - ci.point).dot(ci.normal);
  }
  return v;
}

}  // namespace

VelocityLpResult solve_velocity_lp(const std::vector<HalfPlane>& constraints, const Vec2& preferred,
                                   double max_speed_mps) {
  VelocityLpResult out;
  const std::size_t failed =
      solve_2d(constraints, max_speed_mps, Objective{preferred, false}, out.velocity);
  if (failed < constraints.size()) {
    out.feasible = false;
    out.velocity = least_violation(constraints, failed, max_speed_mps, out.velocity);
  }
  return out;
}

double time_to_contact(const AvoidanceBody& a, const AvoidanceBody& b, double horizon_s) {
  const Vec2 p = b.position_m - a.position_m;
  const Vec2 v = a.velocity_mps - b.velocity_mps;  // how fast a closes on b
  const double r = a.radius_m + b.radius_m;
  const double c = p.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  // |p - v t|^2 = r^2: |v|^2 t^2 - 2 (p . v) t + c = 0, the smaller root.
  const double aa = v.squaredNorm();
  const double bb = p.dot(v);
  if (aa <= 0.0 || bb <= 0.0) return -1.0;  // not closing
  const double disc = bb * bb - aa * c;
  if (disc < 0.0) return -1.0;  // passes clear
  const double t = (bb - std::sqrt(disc)) / aa;
  return t <= horizon_s ? t : -1.0;
}

Passing passing_rule(const AvoidanceBody& self, const AvoidanceNeighbour& other,
                     double time_horizon_s) {
  const Vec2& va = self.velocity_mps;
  const Vec2& vb = other.body.velocity_mps;
  if (!other.reciprocal || va.norm() < kMinCourseSpeed_mps || vb.norm() < kMinCourseSpeed_mps) {
    return Passing::kClosest;
  }
  if (!(time_to_contact(self, other.body, time_horizon_s) > 0.0)) return Passing::kClosest;
  const double courses =
      std::abs(wrap_angle(std::atan2(vb.y(), vb.x()) - std::atan2(va.y(), va.x())));
  return courses > kOvertakingCourse_rad ? Passing::kStarboard : Passing::kClosest;
}

HalfPlane orca_half_plane(const AvoidanceBody& self, const AvoidanceNeighbour& other,
                          double time_horizon_s, double control_period_s, Passing passing) {
  const Vec2 p = other.body.position_m - self.position_m;
  const Vec2 v = self.velocity_mps - other.body.velocity_mps;
  const double r = self.radius_m + other.body.radius_m;
  const double dist2 = p.squaredNorm();
  Vec2 u;
  Vec2 normal;
  if (dist2 > r * r) {
    // Not touching: the velocity obstacle is the cone of the disc (centre p, radius r) seen from
    // the origin, cut off by the disc of centre p / tau and radius r / tau.
    const Vec2 w = v - p / time_horizon_s;
    const double w2 = w.squaredNorm();
    const double wp = w.dot(p);
    // On a collision course within the horizon the half-plane is built on a leg even where the
    // cut-off circle is closer: the cut-off only slows the boat so that the collision stays just
    // beyond the horizon, step after step, and a boat aimed straight at another (head-on, or at a
    // boat holding station on its track) slows down to a stop in front of it. A leg turns it.
    const bool on_course = time_to_contact(self, other.body, time_horizon_s) > 0.0;
    if (!on_course && wp < 0.0 && wp * wp > r * r * w2) {
      // Closest to the cut-off circle.
      const double wl = std::sqrt(w2);
      normal = w / wl;
      u = (r / time_horizon_s - wl) * normal;
    } else {
      // A leg: the left one when w lies left of p, the right one (whose side passes the other
      // boat on our port side) when the passing rule says starboard. On a collision course the
      // left leg needs v clearly left of p (by half the cone's half-angle): with the other boat
      // near dead ahead the closest leg flips from side to side with every small yaw, and the
      // boat never commits to either; this way it goes right, and once on a leg it stays there.
      const double leg = std::sqrt(dist2 - r * r);
      const bool left = passing == Passing::kClosest &&
                        (on_course ? det(p, v) > 0.5 * r * v.norm() : det(p, w) > 0.0);
      Vec2 dir;
      if (left) {
        dir = Vec2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / dist2;
        normal = Vec2(-dir.y(), dir.x());
      } else {
        dir = Vec2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / dist2;
        normal = Vec2(dir.y(), -dir.x());
      }
      u = v.dot(dir) * dir - v;
    }
  } else {
    // Touching: get out within one control period.
    const Vec2 w = v - p / control_period_s;
    const double wl = w.norm();
    if (wl > 1e-12) {
      normal = w / wl;
    } else if (dist2 > 0.0) {
      normal = -p / std::sqrt(dist2);
    } else {
      normal = Vec2(1.0, 0.0);  // the same place: any fixed direction (both sides see it mirrored)
    }
    u = (r / control_period_s - wl) * normal;
  }
  const double share = other.reciprocal ? 0.5 : 1.0;
  return HalfPlane{self.velocity_mps + share * u, normal};
}

HalfPlane shore_half_plane(const AvoidanceBody& self, const ShoreSegment& shore,
                           const Vec2& preferred, double time_horizon_s) {
  Vec2 nearest;
  const double d = distance_to_segment(self.position_m, shore.a, shore.b, &nearest);
  Vec2 towards;
  if (d > 1e-9) {
    towards = (nearest - self.position_m) / d;
  } else {
    const Vec2 along = shore.b - shore.a;  // on the segment: across it, either side
    towards = along.norm() > 0.0 ? Vec2(-along.y(), along.x()).normalized() : Vec2(1.0, 0.0);
  }
  // v . towards <= limit  <=>  (v - towards * limit) . (-towards) >= 0
  const double limit = std::max(preferred.dot(towards), (d - self.radius_m) / time_horizon_s);
  return HalfPlane{towards * limit, -towards};
}

Vec2 safe_velocity(const AvoidanceInput& input, const Vec2& preferred) {
  const AvoidanceParams& prm = input.params;
  const double max_speed = std::max(prm.max_speed_mps, preferred.norm());
  std::vector<HalfPlane> constraints;
  constraints.reserve(input.neighbours.size());
  for (const AvoidanceNeighbour& n : input.neighbours) {
    // Beyond what either boat can close within the horizon nothing constrains us yet.
    const double gap =
        (n.body.position_m - input.self.position_m).norm() - input.self.radius_m - n.body.radius_m;
    if (gap > prm.time_horizon_s * (max_speed + n.body.velocity_mps.norm())) continue;
    constraints.push_back(orca_half_plane(input.self, n, prm.time_horizon_s, prm.control_period_s,
                                          passing_rule(input.self, n, prm.time_horizon_s)));
  }
  if (constraints.empty()) return preferred;
  const double reach = input.self.radius_m + prm.time_horizon_s * max_speed;
  for (const ShoreSegment& shore : input.shores) {
    if (distance_to_segment(input.self.position_m, shore.a, shore.b) > reach) continue;
    constraints.push_back(shore_half_plane(input.self, shore, preferred, prm.time_horizon_s));
  }
  return solve_velocity_lp(constraints, preferred, max_speed).velocity;
}

}  // namespace flotilla::sim
