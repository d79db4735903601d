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
  return m;
}

}  // namespace flotilla::model
