// Backing off a shore that pins the hull (see shore_back_off.h).
#include "engine/sim/shore_back_off.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flotilla::sim {
namespace {

constexpr double kFullSideways = 0.5;  // |away| across the hull from which the servo is hard over
constexpr double kAstern = 0.5;        // away this far along the bow: the shore is astern

double sgn(double v) {
  return v < 0.0 ? -1.0 : 1.0;
}

}  // namespace

HullFootprint footprint_of(const model::BoatModel& m) {
  return HullFootprint{m.collision_center_m.head<2>(), 0.5 * m.collision_box_m.head<2>()};
}

std::optional<ShoreProximity> nearest_shore(const HullFootprint& hull, const Vec2& position,
                                            double yaw_rad, std::span<const ShoreSegment> shores,
                                            double within_m) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const auto to_world = [&](const Vec2& b) -> Vec2 {
    return {c * b.x() - s * b.y(), s * b.x() + c * b.y()};
  };
  // (-> Vec2: an Eigen expression of a temporary would dangle.)
  const auto to_box = [&](const Vec2& w) -> Vec2 {
    const Vec2 r = w - position;
    return Vec2(c * r.x() + s * r.y(), -s * r.x() + c * r.y()) - hull.center_m;
  };
  const Vec2 centre = position + to_world(hull.center_m);
  const Vec2& h = hull.half_extent_m;
  const double reach = within_m + h.norm();
  const Polygon box{{{h.x(), h.y()}, {-h.x(), h.y()}, {-h.x(), -h.y()}, {h.x(), -h.y()}}};
  std::optional<ShoreProximity> best;
  for (const ShoreSegment& seg : shores) {
    // Far segments first, cheaply: the centre's distance less the footprint's half diagonal.
    if (distance_to_segment(centre, seg.a, seg.b) > reach) continue;
    const Vec2 a = to_box(seg.a);
    const Vec2 b = to_box(seg.b);
    double dist = 0.0;
    Vec2 away{0.0, 0.0};
    if (segment_hits_polygon(box, a, b)) {
      // Overlapping: away is the segment's normal on the side of the footprint's centre.
      Vec2 n(-(b - a).y(), (b - a).x());
      if (n.dot(-a) < 0.0) n = -n;
      away = n;
    } else {
      dist = std::numeric_limits<double>::infinity();
      for (const Vec2& corner : box.points) {
        Vec2 q;
        const double d = distance_to_segment(corner, a, b, &q);
        if (d < dist) {
          dist = d;
          away = corner - q;
        }
      }
      for (int i = 0; i < 2; ++i) {
        const Vec2& end = i == 0 ? a : b;
        const Vec2 q = end.cwiseMax(-h).cwiseMin(h);
        const double d = (q - end).norm();
        if (d < dist) {
          dist = d;
          away = q - end;
        }
      }
    }
    if (dist > within_m || (best && dist >= best->distance_m)) continue;
    const double n = away.norm();
    if (!(n > 0.0)) continue;  // a degenerate segment lying on the footprint
    best = ShoreProximity{dist, to_world(away / n)};
  }
  return best;
}

physics::ActuatorCommand back_off_command(const model::Actuators& actuators, const Vec2& away_body,
                                          double fraction) {
  // Forward only when the shore is astern; otherwise the fan reversed.
  const double thrust_sign = away_body.x() > kAstern ? 1.0 : -1.0;
  const double side = sgn(away_body.y()) * std::min(1.0, std::abs(away_body.y()) / kFullSideways);
  physics::ActuatorCommand cmd;
  if (actuators.layout == model::ActuatorLayout::kVectored) {
    // The fan's force T (cos d, sin d) pushes the stern sideways along `away`.
    cmd.fan_fraction[0] = thrust_sign * fraction;
    cmd.vector_angle_rad = thrust_sign * side * actuators.max_vector_angle_rad;
  } else {
    // Yaw moment -y_i T_i of each fan: left + d, right - d swings the stern along `away`.
    const bool first_is_left = actuators.fans[0].position_m.y() > 0.0;
    const double d = 0.5 * fraction * side;
    const double lo = thrust_sign > 0.0 ? 0.0 : -1.0;
    const double hi = thrust_sign > 0.0 ? 1.0 : 0.0;
    const double left = std::clamp(thrust_sign * fraction + d, lo, hi);
    const double right = std::clamp(thrust_sign * fraction - d, lo, hi);
    cmd.fan_fraction[0] = first_is_left ? left : right;
    cmd.fan_fraction[1] = first_is_left ? right : left;
  }
  return cmd;
}

physics::ActuatorCommand astern_turn_command(const model::Actuators& actuators, double side,
                                             double fraction) {
  physics::ActuatorCommand cmd;
  if (actuators.layout == model::ActuatorLayout::kVectored) {
    // Yaw moment x_f T sin(d) with T < 0: the servo's sign is the forward turn's, reversed.
    const model::Fan& fan = actuators.fans.front();
    cmd.fan_fraction[0] = -fraction;
    cmd.vector_angle_rad = -sgn(fan.position_m.x()) * side * actuators.max_vector_angle_rad;
  } else {
    // Yaw moment -y_i T_i: the left fan reversed turns left.
    const bool first_is_left = actuators.fans[0].position_m.y() > 0.0;
    const bool left_turn = side > 0.0;
    cmd.fan_fraction[0] = (first_is_left == left_turn) ? -fraction : 0.0;
    cmd.fan_fraction[1] = (first_is_left == left_turn) ? 0.0 : -fraction;
  }
  return cmd;
}

std::optional<physics::ActuatorCommand> ShoreBackOff::update(const physics::BoatKinematics& k,
                                                             const HullFootprint& hull,
                                                             std::span<const ShoreSegment> shores,
                                                             const model::Actuators& actuators,
                                                             double dt_s) {
  const Vec2 pos = k.position_m.head<2>();
  const std::optional<ShoreProximity> near = nearest_shore(hull, pos, k.yaw_rad, shores, kClear_m);
  const auto command = [&] {
    const double c = std::cos(k.yaw_rad);
    const double s = std::sin(k.yaw_rad);
    const Vec2 away_body(c * near->away.x() + s * near->away.y(),
                         -s * near->away.x() + c * near->away.y());
    return back_off_command(actuators, away_body, kFanFraction);
  };
  if (backing_off()) {
    backing_s_ += dt_s;
    if (!near || backing_s_ >= kMaxBackOff_s) {
      reset();
      return std::nullopt;
    }
    return command();
  }
  const Vec2 v = k.velocity_world_mps.head<2>();
  if (near && near->distance_m <= kContact_m && v.dot(near->away) < kAway_mps) {
    pinned_s_ += dt_s;
    if (pinned_s_ >= kPinned_s) {
      pinned_s_ = 0.0;
      backing_s_ = 0.0;
      return command();
    }
  } else {
    pinned_s_ = 0.0;
  }
  return std::nullopt;
}

void ShoreBackOff::reset() {
  pinned_s_ = 0.0;
  backing_s_ = -1.0;
}

void ShoreBackOff::append_state(std::vector<double>& out) const {
  if (pinned_s_ == 0.0 && !backing_off()) return;
  out.insert(out.end(), {pinned_s_, backing_s_});
}

}  // namespace flotilla::sim
