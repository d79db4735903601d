// Liveness of a P/T net from its stored state space: every bottom strongly connected component of
// the reachability graph enables every transition. Tarjan's algorithm, iterative, recomputing
// successors from the packed store instead of keeping the graph's edges (8 bytes per state).
#pragma once

#include <cstdint>
#include <optional>

#include "engine/core/run_control.h"
#include "engine/spn/pt_compiled_net.h"
#include "engine/spn/pt_marking_layout.h"
#include "engine/spn/pt_state_store.h"

namespace flotilla::spn {

// Live or not; nullopt when `stop` was requested first. `store` must hold the whole state space.
// *bytes_used gets the pass's own memory (dfs numbers, stacks, flags).
std::optional<bool> live_by_bottom_sccs(const PtCompiledNet& net, const PtMarkingLayout& layout,
                                        const PtStateStore& store, const StopFlag* stop,
                                        std::uint64_t* bytes_used);

}  // namespace flotilla::spn
