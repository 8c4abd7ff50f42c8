#pragma once
// The clock a plan's deadline is measured on (private to the planner).

#include <chrono>

#include "covnav/core/cpu_clock.h"

namespace covnav::planner::detail {

/// Milliseconds since construction on the wall clock (steady) or on the calling thread's CPU
/// clock (CLOCK_THREAD_CPUTIME_ID: what a dedicated core would have given, unaffected by other
/// processes sharing the machine).
class BudgetClock {
 public:
  explicit BudgetClock(bool thread_cpu) : cpu_(thread_cpu), start_(nowMs()) {}
  double elapsedMs() const { return nowMs() - start_; }
  bool threadCpu() const { return cpu_; }

 private:
  double nowMs() const {
    if (cpu_) return core::threadCpuMs();
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool cpu_;
  double start_;
};

}  // namespace covnav::planner::detail
