// The built-in default boat model.
#include "engine/model/boat_model.h"

namespace flotilla::model {

BoatModel default_boat_model() {
  BoatModel m;
  m.name = "default_airboat";
  Fan fan;
  fan.name = "fan";
  m.actuators.layout = ActuatorLayout::kVectored;
  m.actuators.fans.push_back(fan);
  // The collision box stands on the hull bottom.
  m.collision_center_m = {0.0, 0.0, m.hull.bottom_z_m + 0.5 * m.collision_box_m.z()};
  return m;
}

}  // namespace flotilla::model
