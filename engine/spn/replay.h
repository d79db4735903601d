// Replay of recorded runs: feeds a recorded stream of proxy joins, mission starts, commands and
// received events into a fresh runtime, which then makes the same firings and marking changes.
#pragma once

#include <vector>

#include "engine/spn/recorder.h"
#include "engine/spn/runtime.h"

namespace flotilla::spn {

// `fresh` must be a runtime of the same plan library that has not run yet. Handlers registered on
// it are called again (usually none are: the recorded events already contain their answers).
// Timers do not expire on their own during replay; the recorded TimerExpired events replace them.
void replay(const std::vector<Record>& records, Runtime& fresh);

}  // namespace flotilla::spn
