#pragma once

#include <vector>

#include "covnav/core/gaussian_mixture.h"

namespace covnav::core {

/// The predicted future of one agent: step k (0-based) is the distribution of the agent's
/// world position at time t0_s + (k + 1) * dt_s. Seconds and metres.
struct PredictedTrajectory {
  int agent_id = -1;
  double t0_s = 0.0;
  double dt_s = 0.4;
  std::vector<GaussianMixture2> steps;

  std::size_t horizon() const { return steps.size(); }
  /// Time of step k in seconds.
  double timeOf(std::size_t k) const { return t0_s + static_cast<double>(k + 1) * dt_s; }
};

}  // namespace covnav::core
