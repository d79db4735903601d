// Scalable P/T nets for benchmarks and tests, and a PNML writer for any P/T net.
#pragma once

#include <string>

#include "engine/spn/pt_net.h"

namespace flotilla::spn {

// The Model Checking Contest's Philosophers-PT-<n> net (same place, transition and arc names):
// philosopher i takes its left fork (Fork_{i-1}, FF1a_i) or its right one (Fork_i, FF1b_i) first,
// then the other (FF2a_i / FF2b_i), eats and puts both back (End_i). 3^n reachable markings, and
// a deadlock (everyone holds one fork). n from 2 to 100 000.
PtNet dining_philosophers(int n);

// PNML (ISO/IEC 15909-2, net type ptnet) of `net`: places with initial markings, transitions, one
// arc per (node, node) pair with its weight as inscription. import_pnml reads it back unchanged.
std::string write_pnml(const PtNet& net);

}  // namespace flotilla::spn
