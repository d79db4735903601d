// The draws of the queueing model that engine/core's RngStream does not offer: the exponential
// transform (written here, not taken from std, so every standard library gives the same numbers).
#pragma once

#include <cmath>

#include "engine/core/rng.h"

namespace flotilla::queueing {

// An exponential draw of rate `rate` (> 0): -log(1 - U) / rate with U uniform in [0, 1).
inline double exponential(RngStream& rng, double rate) {
  return -std::log1p(-rng.uniform01()) / rate;
}

}  // namespace flotilla::queueing
