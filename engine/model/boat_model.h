// A boat model as the simulation uses it: rigid-body, hull, hydrodynamic, actuator, wind, battery
// and controller parameters (SI units), plus visual meshes for the renderer. Loaded from a URDF
// (urdfdom) with meshes (assimp) and a YAML sidecar of the parameters URDF has no tags for; see
// docs/boat-model-format.md. Defaults are those of the hydrodynamics note (a ~10 kg Lutra
// air-boat).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flotilla::model {

// Triangle mesh in the link frame, Z up (glTF's Y-up is rotated on load), metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  // per vertex, may be empty
  std::vector<std::uint32_t> indices;    // 3 per triangle
};

// A drawable part: draw `mesh` transformed by origin * diag(scale); vertices are in the mesh file's
// own units and axes (Z up after the glTF rotation), the scale is the URDF <mesh scale>.
struct VisualPart {
  std::string link;
  std::string mesh_path;  // resolved path ("" for primitive shapes turned into meshes)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the body frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector4f rgba{0.8f, 0.8f, 0.8f, 1.0f};
  TriangleMesh mesh;
};

// Hull geometry for buoyancy and collision: a box-like planing hull.
struct Hull {
  double length_m = 1.0;      // L
  double beam_m = 0.5;        // B
  double height_m = 0.20;     // draft + freeboard of each buoyancy column (H_i)
  double bottom_z_m = -0.05;  // hull bottom plane below the body origin (body z)
  // Roll or pitch beyond this (full fidelity) is a capsize: thrust cut, the boat out of the run.
  double capsize_angle_rad = 1.0472;  // 60 deg
  // A shore contact that begins with the boat closing on the shore faster than this (m/s) is a
  // grounding: thrust cut, the boat out of the run, like a capsize. None (the default): a contact
  // never grounds the boat (docs/physics.md, "Capsizes and groundings").
  std::optional<double> aground_speed_mps;
  int columns_x = 6;  // point-column grid, along x
  int columns_y = 3;  // across y
};

// Fossen-style lumped hydrodynamics (body frame), all coefficients >= 0.
struct Hydrodynamics {
  double water_density_kgpm3 = 1000.0;
  double x_u = 5.0;            // linear surge damping, kg/s
  double x_uu = 2.5;           // quadratic surge damping, kg/m
  double y_v = 2.0;            // linear sway damping, kg/s
  double z_w = 170.0;          // linear heave damping, kg/s
  double k_p = 2.0;            // linear roll damping, N m s
  double m_q = 15.0;           // linear pitch damping, N m s
  double n_r = 1.7;            // linear yaw damping, N m s
  double n_rr = 17.0;          // quadratic yaw damping, N m s^2
  double crossflow_cd = 0.56;  // cross-flow drag coefficient (flat bottom)
  int crossflow_strips = 20;
  bool added_mass = true;  // scale body-frame forces by k_i = m/(m + m_A)
  // ... with the added mass's Coriolis-centripetal forces (docs/physics.md, "Added mass in
  // turns"); off (the default, as before issue 14): the scaling alone.
  bool added_mass_coriolis = false;
  double k_x = 0.91;
  double k_y = 0.40;
  double k_yaw = 0.37;
};

struct Fan {
  std::string name;
  Eigen::Vector3d position_m{-0.4, 0.0, 0.25};  // thrust application point, body frame
  double diameter_m = 0.30;
  double thrust_coeff = 0.10;       // C_T
  double power_coeff = 0.05;        // C_P
  double max_speed_rps = 150.0;     // n_max
  double motor_tau_s = 0.15;        // first-order motor lag
  double advance_ratio_zero = 0.7;  // J_0: thrust vanishes at this advance ratio
  double air_density_kgpm3 = 1.225;
  int spin_direction = 1;  // +1: the shaft reaction torque Q = P/(2 pi n) acts about +thrust axis
  double electrical_efficiency = 0.6;  // shaft power / electrical power
};

enum class ActuatorLayout { kVectored, kDifferential };

struct Actuators {
  ActuatorLayout layout = ActuatorLayout::kVectored;
  std::vector<Fan> fans;                 // 1 for vectored, 2 (left, right) for differential
  double max_vector_angle_rad = 0.6981;  // 40 deg
  double vector_rate_radps = 2.0;
};

struct WindDrag {
  double c_x = 0.07;  // kg/m
  double c_y = 0.09;  // kg/m
  double c_n = 0.01;  // kg
};

enum class BatteryModelKind { kDistance, kEnergy };

struct BatteryParams {
  BatteryModelKind kind = BatteryModelKind::kDistance;
  double capacity = 100.0;          // battery units (distance model) or Wh (energy model)
  double units_per_m = 0.05;        // K, distance model
  double interval_s = 1.0;          // tau, distance model
  double noise = 0.1;               // R ~ U(-noise, noise)
  double hotel_load_w = 5.0;        // energy model
  double low_fraction = 0.3;        // BatteryLow below this fraction of capacity
  double critical_fraction = 0.15;  // BatteryCritical below this fraction
};

// How the path follower steers (engine/sim/boat_controller.h, docs/physics.md "Guidance").
enum class Guidance {
  kVelocityVector,  // aim point ahead on the leg, bow along the corrected ground velocity
  kPivotTurns,      // line of sight, slowing before corners, turns on the spot where needed
};

// Boat-level controller gains (path following, heading, speed, station keeping).
struct ControlParams {
  double cruise_speed_mps = 1.5;
  double acceptance_radius_m = 2.0;
  Guidance guidance = Guidance::kPivotTurns;
  double lookahead_m = 4.0;           // velocity_vector: the aim point's distance ahead on the leg
  double los_lookahead_m = 8.0;       // pivot_turns: the line of sight's lookahead along the leg
  double heading_kp = 2.0;            // vector angle (or differential) per rad of heading error
  double heading_kd = 0.8;            // per rad/s of yaw rate
  double speed_kp = 0.8;              // thrust fraction per m/s of speed error
  double station_radius_m = 3.0;      // station keeping: the radius to stay within (default)
  double station_hysteresis_m = 1.5;  // motors on when drifted beyond radius - hysteresis; off
                                      // again within 0.4 radius with the bow into the current
  // Boat-boat avoidance (ORCA, engine/sim/collision_avoidance.h) while following paths.
  bool avoidance = true;
  double avoidance_margin_m = 1.0;         // added to the collision box's bounding circle
  double avoidance_time_horizon_s = 10.0;  // collisions further ahead are not avoided yet
  // A hull pinned against a shore backs off with the fan reversed (engine/sim/shore_back_off.h).
  bool shore_back_off = true;
  // A boat about to touch another brakes with its fan (BoatController::brake_before_contact).
  bool contact_brake = true;
};

struct BoatModel {
  std::string name;
  std::string source_path;  // the URDF it was loaded from
  double mass_kg = 10.0;
  Eigen::Vector3d inertia_kgm2{0.25, 0.9, 1.0};     // principal moments Ixx, Iyy, Izz about the CoM
  Eigen::Vector3d com_m{0.0, 0.0, 0.0};             // centre of mass in the body frame
  Eigen::Vector3d collision_box_m{1.0, 0.5, 0.25};  // full extents of the collision box
  Eigen::Vector3d collision_center_m{0.0, 0.0, 0.0};  // centre of the collision box, body frame
  Hull hull;
  Hydrodynamics hydro;
  Actuators actuators;
  WindDrag wind;
  BatteryParams battery;
  ControlParams control;
  std::vector<VisualPart> visuals;
};

// Loads a boat model: the URDF at `urdf_path` (read with flotilla::read_file, so "builtin:" paths
// work), its meshes and its parameter sidecar. Throws LoadError with every problem found, each as
// "path:line:col: error: ...". Format: docs/boat-model-format.md.
BoatModel load_boat_model(const std::string& urdf_path);

// The built-in default: every parameter at the hydrodynamics note's default, one vectored fan,
// no visuals. Used by tests that need a boat without files.
BoatModel default_boat_model();

}  // namespace flotilla::model
