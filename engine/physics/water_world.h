// The physical world of one run: a fresh Bullet btDiscreteDynamicsWorld with one rigid body per
// boat, shores/islands/obstacles as static shapes, and the hull force model applied in Bullet's
// pre-tick callback at a fixed dt. Two fidelities: full 6-DOF with point-column buoyancy, and
// planar (x, y, yaw). Bullet stays behind this interface (pimpl): nothing else includes its
// headers.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/fields/current_field.h"
#include "engine/fields/wind_field.h"
#include "engine/model/boat_model.h"
#include "engine/physics/actuators.h"
#include "engine/world/world_spec.h"

namespace flotilla::physics {

// A NaN or exploding state, caught at the step it happens.
class PhysicsError : public std::runtime_error {
 public:
  PhysicsError(std::string boat, double time_s, std::string cause);
  const std::string& boat() const { return boat_; }
  double time_s() const { return time_s_; }
  const std::string& cause() const { return cause_; }

 private:
  std::string boat_;
  double time_s_;
  std::string cause_;
};

struct BoatPlacement {
  Vec2 position_m{0.0, 0.0};
  double yaw_rad = 0.0;
  double roll_rad = 0.0;      // full fidelity only
  double pitch_rad = 0.0;     // full fidelity only
  std::optional<double> z_m;  // body origin height; default: the calm-water equilibrium
  Eigen::Vector3d velocity_body_mps = Eigen::Vector3d::Zero();
};

// Pose and velocities of a boat's body origin.
struct BoatKinematics {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();             // body origin, world (ENU)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;            // ZYX Euler angles
  Eigen::Vector3d velocity_world_mps = Eigen::Vector3d::Zero();     // of the CoM
  Eigen::Vector3d velocity_body_mps = Eigen::Vector3d::Zero();      // [u v w]
  Eigen::Vector3d angular_body_radps = Eigen::Vector3d::Zero();     // [p q r]
  double ground_speed_mps() const { return velocity_world_mps.head<2>().norm(); }
};

// A contact that began during the last step. `other` >= 0 is a boat, < 0 a static shape
// (static index = -1 - other).
struct ContactBegin {
  int boat = 0;
  int other = 0;
  Vec2 point_m{0.0, 0.0};
  // How fast `boat` closed on `other` when the contact began: the horizontal velocity of its centre
  // of mass relative to the other's, at the start of the step (before the contact's impulse),
  // along the horizontal contact normal; the whole horizontal relative speed when the normal is
  // nearly vertical. >= 0 (0 for a contact that begins while the two move apart).
  double approach_speed_mps = 0.0;
};

struct WaterWorldOptions {
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = 1.0 / 240.0;
  bool apply_forces = true;     // false: bare Bullet bodies (benchmark baseline)
  double max_speed_mps = 50.0;  // beyond this a state counts as exploded
  double max_angular_speed_radps = 100.0;
};

class WaterWorld {
 public:
  // `current` and `wind` must outlive the world. `wind` is advanced by the caller.
  WaterWorld(const world::WorldSpec& spec, WaterWorldOptions options,
             const fields::CurrentField* current, const fields::WindField* wind);
  ~WaterWorld();
  WaterWorld(const WaterWorld&) = delete;
  WaterWorld& operator=(const WaterWorld&) = delete;

  // Adds a boat; returns its index (0, 1, ...).
  int add_boat(std::shared_ptr<const model::BoatModel> model, const std::string& name,
               const BoatPlacement& placement);

  void set_command(int boat, const ActuatorCommand& cmd);
  void set_powered(int boat, bool powered);  // false: motors get zero command (empty battery)

  // Advances the world by one dt from simulated time `time_s`. Throws PhysicsError on a
  // non-finite or exploding state, naming the boat.
  void step(double time_s);

  int boat_count() const;
  const std::string& boat_name(int boat) const;
  const model::BoatModel& boat_model(int boat) const;
  BoatKinematics kinematics(int boat) const;
  const ActuatorState& actuator_state(int boat) const;
  const ActuatorCommand& command(int boat) const;
  const std::vector<ContactBegin>& contacts_begun() const;
  const std::string& static_name(int static_index) const;
  const WaterWorldOptions& options() const;

  // Appends every number of the dynamic state (for determinism hashes).
  void append_state(std::vector<double>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flotilla::physics
