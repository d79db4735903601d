// Deterministic random streams: one master seed per scenario, one derived stream per subsystem.
// The transforms (uniform, normal) are written here because std::*_distribution differs between
// standard libraries; the same seed gives the same numbers everywhere.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace flotilla {

// The seed of the stream called `name` under `master_seed` (e.g. "battery/boat2"). Adding a stream
// never changes the draws of another.
std::uint64_t derive_seed(std::uint64_t master_seed, std::string_view name);

// xoshiro256** generator. Copyable: its whole state is four words (snapshots copy it).
class RngStream {
 public:
  explicit RngStream(std::uint64_t seed = 0);
  RngStream(std::uint64_t master_seed, std::string_view name)
      : RngStream(derive_seed(master_seed, name)) {}

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n) without modulo bias; n > 0.
  std::uint64_t below(std::uint64_t n);
  // Standard normal by the polar Box-Muller method (one spare value is kept).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  const std::array<std::uint64_t, 4>& state() const { return s_; }
  bool operator==(const RngStream&) const = default;

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace flotilla
