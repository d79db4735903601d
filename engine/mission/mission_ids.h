// Strong index types of the mission layer: a boat (its index in the simulation and the trace
// header), a plan run of the mission (0 is the root plan). The third id in play, a boat's proxy
// in one plan run, is spn::ProxyId; the three do not convert into one another, so passing one
// where another is meant does not compile.
#pragma once

#include <compare>
#include <cstddef>

namespace flotilla::mission {

struct BoatIndex {
  int value = -1;
  std::size_t slot() const { return static_cast<std::size_t>(value); }  // for per-boat vectors
  friend auto operator<=>(const BoatIndex&, const BoatIndex&) = default;
};

struct RunIndex {
  int value = -1;
  std::size_t slot() const { return static_cast<std::size_t>(value); }  // for per-run vectors
  friend auto operator<=>(const RunIndex&, const RunIndex&) = default;
};

// The root plan's run (the mission the operator starts first and restarts in standard models).
inline constexpr RunIndex kMainRun{0};

}  // namespace flotilla::mission
