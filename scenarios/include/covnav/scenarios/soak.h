#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "covnav/navigation/navigation_loop.h"

namespace covnav::scenarios {

/// A soak of the navigation loop (docs/results.md, "Soak").
struct SoakOptions {
  std::size_t cycles = 20000;
  std::uint64_t seed = 1;
  /// Each fault class is injected into a cycle with this probability, independently.
  double fault_rate = 0.02;
  int pedestrians = 10;           ///< per drive, crossing the robot's way (makeSyntheticCrowd)
  std::size_t iterations = 100;   ///< the planner's iteration budget per plan
  double cycle_budget_ms = 50.0;  ///< NavigationLoopOptions::cycle_budget_ms
  double overrun_ms = 60.0;       ///< CPU time an injected slow prediction spends
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The fault classes the soak injects (the input's and the predictor's; CycleFault has them all
/// but kPlannerFailed, which no input can cause).
enum class SoakFault {
  kBadSample,
  kOutOfOrder,
  kFutureSample,
  kDuplicateId,
  kOffMap,
  kNoTracks,
  kBadRobotState,
  kClockBackwards,
  kBadGoal,
  kPredictorThrows,
  kPredictorBadOutput,
  kOverrun,
};
inline constexpr int kSoakFaultCount = 12;
/// The CycleFault a cycle with this injected fault must name.
navigation::CycleFault expectedCycleFault(SoakFault fault);
/// "bad_sample", ..., "clock_backwards", "predictor_throws", "predictor_bad_output", "overrun".
std::string soakFaultName(SoakFault fault);

/// What a soak measured.
struct SoakReport {
  std::size_t cycles = 0;
  std::size_t drives = 0;
  std::size_t exceptions = 0;            ///< exceptions that escaped cycle() (must be 0)
  std::size_t commands_checked = 0;      ///< commands and controls checked against the limits
  std::size_t commands_over_limits = 0;  ///< of which not finite or over a limit (must be 0)
  std::array<std::size_t, kSoakFaultCount> injected{};  ///< cycles with each fault injected
  /// Of the cycles with only that fault injected (and, for the predictor's faults, someone to
  /// predict), those whose status did not name it (must be 0).
  std::array<std::size_t, kSoakFaultCount> unnamed{};
  std::size_t clean_cycles = 0;    ///< cycles with nothing injected
  std::size_t braking_cycles = 0;  ///< CycleAction::kBraking
  std::size_t continued_cycles = 0;
  /// Peak resident set size (from /proc/self/statm, sampled every 50 cycles) over the first and
  /// the last quarter of the cycles, KiB.
  double rss_first_quarter_kib = 0.0, rss_last_quarter_kib = 0.0;
  /// Wall-clock latency of cycle(), ms.
  double latency_p50_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;
  /// The p99 over the cycles with nothing injected (no slow prediction among them), ms.
  double clean_latency_p99_ms = 0.0;
  /// The same two p99s on the thread's CPU clock (what a dedicated core gives), ms.
  double cpu_latency_p99_ms = 0.0, clean_cpu_latency_p99_ms = 0.0;
  /// The figures as text, one per line.
  std::string text() const;
};

/// Runs the loop (the cv predictor, the planner under an iteration budget) for options.cycles
/// cycles: drives across a synthetic crowd (makeSyntheticCrowd, a new one per drive, the robot
/// executing each plan for one period), with every SoakFault injected at random (seeded), and
/// checks every cycle's command. Throws covnav::Error for invalid options only.
SoakReport runSoak(const SoakOptions& options);

}  // namespace covnav::scenarios
