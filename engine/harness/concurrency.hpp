#pragma once

namespace terrace {

// How much of a run computes beside the engine's thread; the log is the same
// bit for bit at every level. None: one thread. Loops: the MPC's node loops
// and perception's cell loops split over two threads, every task in place
// (each task's own time, uncontended). All: that, and the MPC and perception
// computing beside the clock (engine/core/engine.hpp, concurrent tasks).
enum class Concurrency { None, Loops, All };

}  // namespace terrace
