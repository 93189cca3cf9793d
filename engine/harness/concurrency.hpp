#pragma once

namespace terrace {

// How much of a run computes beside the engine's thread; the log is the same
// bit for bit at every level. None: one thread. Solver: the MPC's per-node
// loops split over two threads, every task in place (the solver's own time,
// uncontended). All: that, and the MPC and perception computing beside the
// clock (engine/core/engine.hpp, concurrent tasks).
enum class Concurrency { None, Solver, All };

}  // namespace terrace
