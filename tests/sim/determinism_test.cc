// Test 5: the same seed gives a bit-identical trace; a different seed a different battery trace.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/core/file_io.h"
#include "engine/sim/simulation.h"
#include "engine/sim/trace_reader.h"
#include "engine/sim/trace_writer.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

world::ScenarioSpec busy_scenario(std::uint64_t seed) {
  world::ScenarioSpec s = testing::open_scenario(3, world::Fidelity::kFull, 600.0);
  s.sim.seed = seed;
  s.world.current.field = world::VortexCurrent{{20.0, 10.0}, 15.0, 0.25};
  s.world.wind.mean_velocity_mps = {3.0, -1.0};
  s.world.wind.gust_stddev_mps = 1.5;
  for (int i = 0; i < 3; ++i) {
    world::CommandSpec c;
    c.boat = "boat" + std::to_string(i);
    c.kind = world::CommandKind::kPath;
    c.points_m = {{30.0, 10.0 * i + 5.0}, {40.0, -10.0}, {0.0, 0.0}};
    s.commands.push_back(c);
  }
  return s;
}

std::string run_to_trace(std::uint64_t seed, const std::string& path) {
  const world::ScenarioSpec s = busy_scenario(seed);
  Simulation sim(s, testing::default_models(s));
  TraceWriter w(path, sim);
  sim.add_observer(&w);
  testing::run_for(sim, 30.0);
  w.finish(sim, "duration");
  return read_file(path).value();
}

TEST(Determinism, SameSeedGivesBitIdenticalTrace) {
  const test_support::TempDir dir("flotilla-test-determinism");
  const std::string a = run_to_trace(7, dir.file("a.trace"));
  const std::string b = run_to_trace(7, dir.file("b.trace"));
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "traces of the same seed differ";
}

TEST(Determinism, DifferentSeedGivesDifferentBatteryTrace) {
  const test_support::TempDir dir("flotilla-test-seeds");
  run_to_trace(7, dir.file("a.trace"));
  run_to_trace(8, dir.file("b.trace"));
  const Trace a = read_trace(dir.file("a.trace"));
  const Trace b = read_trace(dir.file("b.trace"));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    differing += a.samples[i].boats[0].battery_level != b.samples[i].boats[0].battery_level;
  }
  EXPECT_GT(differing, static_cast<int>(a.samples.size()) / 2);
}

// No boats and no gusts: two seeds differ only in the wind's RNG stream, which the state hash
// covers (a run restored from such a state must draw the same gusts).
TEST(Determinism, StateHashCoversTheWindRng) {
  world::ScenarioSpec s = testing::open_scenario(0, world::Fidelity::kPlanar);
  s.sim.seed = 1;
  world::ScenarioSpec t = s;
  t.sim.seed = 2;
  Simulation x(s, testing::default_models(s));
  Simulation y(t, testing::default_models(t));
  testing::run_for(x, 1.0);
  testing::run_for(y, 1.0);
  EXPECT_NE(x.state_hash(), y.state_hash());
}

// A control hook's own state (the mission layer's plan runtimes) is part of the state hash.
TEST(Determinism, StateHashCoversTheControlHook) {
  struct CountingHook : ControlHook {
    void on_control_tick(Simulation& /*sim*/) override { ++ticks; }
    void append_state(StateHasher& out) const override { out.add_int(ticks + offset); }
    int ticks = 0;
    int offset = 0;
  };
  const world::ScenarioSpec s = testing::open_scenario(1, world::Fidelity::kPlanar);
  Simulation sim(s, testing::default_models(s));
  const std::uint64_t bare = sim.state_hash();
  CountingHook hook;
  sim.set_control_hook(&hook);
  const std::uint64_t hooked = sim.state_hash();
  EXPECT_NE(hooked, bare);
  hook.offset = 1;  // only the hook's state changes
  EXPECT_NE(sim.state_hash(), hooked);
}

TEST(Determinism, StateHashMatchesSideBySide) {
  const world::ScenarioSpec s = busy_scenario(3);
  Simulation x(s, testing::default_models(s));
  Simulation y(s, testing::default_models(s));
  for (int i = 0; i < 2400; ++i) {
    x.step();
    y.step();
    if (i % 240 == 0) {
      ASSERT_EQ(x.state_hash(), y.state_hash()) << "tick " << i;
    }
  }
  EXPECT_EQ(x.state_hash(), y.state_hash());
}

}  // namespace
}  // namespace flotilla::sim
