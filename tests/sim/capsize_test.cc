// Capsizes (full fidelity): a hull tilted beyond its model's capsize angle raises one Capsized
// event, its thrust is cut and it takes no more commands; the summary marks it. The default hull
// at full thrust in a hard turn stays upright. Groundings (both fidelities): a boat driven at full
// thrust into the shore of a model with an aground speed below its speed is grounded (a Grounded
// event with the speed it hit at, thrust cut, out of the run); without a limit, or with one above
// that speed, it only touches the shore, as before.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "engine/sim/run_summary.h"
#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using world::Fidelity;

struct Outcome {
  int capsizes = 0;
  double fan_rps_end = 0.0;
  ControlMode mode_end = ControlMode::kIdle;
  bool summary_capsized = false;
};

// The run summary's boolean `key` of the first boat, as `--summary` writes it.
bool summary_flag(const Simulation& sim, const char* key) {
  return summary_to_json(summarize(sim, 1.0, "duration", {})).at("boats").at(0).at(key).get<bool>();
}

// A sharp zig-zag at full speed: the thrust line's roll and the turns tilt the hull.
Outcome drive_hard(const model::BoatModel& m) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kFull);
  Simulation sim(s, default_models(s, m));
  sim.follow_path(0, {{40, 0}, {40, 30}, {0, 30}, {0, 0}}, 2.0, 2.0);
  Outcome o;
  const Tick ticks = static_cast<Tick>(40.0 / sim.dt_s());
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) o.capsizes += e.kind == SimEventKind::kCapsized;
    if (o.capsizes > 0 && i % 240 == 0) sim.follow_path(0, {{100, 100}});  // ignored
  }
  o.fan_rps_end = sim.actuators(0).fan_speed_rps[0];
  o.mode_end = sim.controller(0).mode();
  o.summary_capsized = summary_flag(sim, "capsized");
  return o;
}

TEST(Capsize, TiltBeyondTheModelsLimitCutsThrustAndTakesTheBoatOut) {
  model::BoatModel m = model::default_boat_model();
  m.hull.capsize_angle_rad = 0.002;  // a hull that capsizes at the least heel
  const Outcome o = drive_hard(m);
  EXPECT_EQ(o.capsizes, 1);
  EXPECT_NEAR(o.fan_rps_end, 0.0, 1e-6);
  EXPECT_EQ(o.mode_end, ControlMode::kIdle);
  EXPECT_TRUE(o.summary_capsized);
}

TEST(Capsize, DefaultHullStaysUprightInHardTurns) {
  const Outcome o = drive_hard(model::default_boat_model());
  EXPECT_EQ(o.capsizes, 0);
  EXPECT_FALSE(o.summary_capsized);
}

struct Impact {
  int shore_contacts = 0;
  int groundings = 0;
  int back_offs = 0;  // ShoreBackOff: pinned against the shore, it backed off
  Grounding grounding;
  double speed_before_contact_mps = 0.0;  // ground speed at the last step before the contact
  double fan_rps_end = 0.0;
  bool backing_off_end = false;  // the controller was backing off the shore at the end
  ControlMode mode_end = ControlMode::kIdle;
  bool grounded = false;
  bool summary_grounded = false;
};

// Full thrust straight at the shore of a 60 m square of water (x = 30 m), from rest at its centre.
Impact ram_the_shore(const model::BoatModel& m, Fidelity f) {
  world::ScenarioSpec s = open_scenario(1, f, 60.0);
  Simulation sim(s, default_models(s, m));
  sim.go_to(0, {100, 0}, 5.0);  // faster than the boat can go: full thrust
  Impact o;
  double speed = 0.0;
  const Tick ticks = static_cast<Tick>(40.0 / sim.dt_s());
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) {
      if (e.kind == SimEventKind::kCollisionShore && o.shore_contacts++ == 0) {
        o.speed_before_contact_mps = speed;
      }
      o.back_offs += e.kind == SimEventKind::kShoreBackOff;
      if (e.kind == SimEventKind::kGrounded) {
        ++o.groundings;
        o.grounding = e.as<Grounding>();
      }
    }
    speed = sim.kinematics(0).ground_speed_mps();
    if (o.groundings > 0 && i % 240 == 0) sim.go_to(0, {0, 0});  // ignored
  }
  o.fan_rps_end = sim.actuators(0).fan_speed_rps[0];
  o.backing_off_end = sim.controller(0).backing_off();
  o.mode_end = sim.controller(0).mode();
  o.grounded = sim.stats(0).grounded;
  o.summary_grounded = summary_flag(sim, "grounded");
  return o;
}

class Aground : public ::testing::TestWithParam<Fidelity> {};

TEST_P(Aground, AShoreMetFasterThanTheModelsLimitGroundsTheBoat) {
  model::BoatModel m = model::default_boat_model();
  m.hull.aground_speed_mps = 1.0;
  const Impact o = ram_the_shore(m, GetParam());
  ASSERT_EQ(o.groundings, 1);
  EXPECT_GE(o.shore_contacts, 1);
  EXPECT_EQ(o.grounding.shore, "shore");
  EXPECT_GT(o.speed_before_contact_mps, 1.5) << "it hit the shore at speed";
  // Head-on into a straight shore: the speed towards it is the speed it had.
  EXPECT_NEAR(o.grounding.speed_mps, o.speed_before_contact_mps, 0.05 * o.speed_before_contact_mps);
  EXPECT_NEAR(o.fan_rps_end, 0.0, 1e-6);
  EXPECT_EQ(o.mode_end, ControlMode::kIdle);
  EXPECT_TRUE(o.grounded);
  EXPECT_TRUE(o.summary_grounded);
}

TEST_P(Aground, WithoutALimitOrWithAHigherOneTheBoatOnlyTouchesTheShore) {
  model::BoatModel m = model::default_boat_model();
  for (const std::optional<double> limit : {std::optional<double>{}, std::optional<double>{10.0}}) {
    m.hull.aground_speed_mps = limit;
    const Impact o = ram_the_shore(m, GetParam());
    EXPECT_GE(o.shore_contacts, 1);
    EXPECT_GT(o.speed_before_contact_mps, 1.5);
    EXPECT_EQ(o.groundings, 0);
    EXPECT_FALSE(o.grounded);
    EXPECT_FALSE(o.summary_grounded);
    EXPECT_EQ(o.mode_end, ControlMode::kGoto) << "still trying to reach its point";
    // Its point lies beyond the shore: pressed against it, the boat backs off and tries again
    // (shore_back_off.h); its fan is never cut: reversed while it backs off, forward otherwise.
    EXPECT_GE(o.back_offs, 1);
    if (o.backing_off_end) {
      EXPECT_LT(o.fan_rps_end, -10.0);
    } else {
      EXPECT_GT(o.fan_rps_end, 10.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothFidelities, Aground,
                         ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                         [](const auto& param_info) {
                           return param_info.param == Fidelity::kFull ? std::string("Full")
                                                                      : std::string("Planar");
                         });

}  // namespace
}  // namespace flotilla::sim
