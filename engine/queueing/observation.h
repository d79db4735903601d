// What a boat sees when it must decide whether to join the operator's queue or balk: its request
// (type), the queue (N_q: requests in the operator's system, waiting plus in service, not counting
// its own), its unfinished tasks (N_tasks, including the one it is on) and, for the FullState
// learner, the whole team.
#pragma once

#include <cstdint>
#include <span>

namespace flotilla::queueing {

// S_b of thesis 6.3.1: a boat runs its tasks (Autonomy), has a fresh request (Deciding, the
// thesis' E_j), waits for the operator, or has failed (absorbing failure mode only).
enum class BoatStatus : std::uint8_t { kAutonomy, kDeciding, kWaiting, kFailed };

struct Observation {
  int boat = 0;
  int type = 0;          // index into the model's request types
  double p_fail = 0.0;   // of that type
  int queue_length = 0;  // N_q
  int tasks_left = 0;    // N_tasks, >= 1 at a decision of the team model
  double time_s = 0.0;
  std::span<const BoatStatus> statuses;  // every boat (empty in the plain queue)
  std::span<const int> tasks;            // every boat's tasks left (empty in the plain queue)
};

}  // namespace flotilla::queueing
