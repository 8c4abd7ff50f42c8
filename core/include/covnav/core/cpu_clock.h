#pragma once

namespace covnav::core {

/// The calling thread's CPU time in milliseconds (CLOCK_THREAD_CPUTIME_ID): what a dedicated core
/// would have given, unaffected by other processes sharing the machine. Only differences of two
/// readings on one thread mean anything. The one thread-CPU clock of the library (the planner's
/// deadline, the navigation loop's timings, the benchmarks).
double threadCpuMs();

}  // namespace covnav::core
