#pragma once
// A predictor for the navigation loop's tests: each agent stays where it was last seen.

#include <string>
#include <vector>

#include "covnav/prediction/predictor.h"

namespace covnav::test {

/// One trajectory per observed agent of o (its id, o's t0 and dt), step k = 1 .. horizon_steps
/// given by step(agent, k): the frame every test predictor shares.
template <class Step>
std::vector<core::PredictedTrajectory> predictEachAgent(const prediction::Observation& o,
                                                        Step&& step) {
  std::vector<core::PredictedTrajectory> out;
  for (const auto& a : o.agents) {
    core::PredictedTrajectory p;
    p.agent_id = a.id;
    p.t0_s = o.t0_s;
    p.dt_s = o.dt_s;
    for (int k = 1; k <= o.horizon_steps; ++k) p.steps.emplace_back(step(a, k));
    out.push_back(std::move(p));
  }
  return out;
}

/// Each agent stays where it was last seen, with a 0.4 m standard deviation.
class StandingPredictor final : public prediction::Predictor {
 public:
  std::string name() const override { return "standing"; }
  std::vector<core::PredictedTrajectory> predict(const prediction::Observation& o) const override {
    return predictEachAgent(o, [](const core::AgentTrack& a, int) {
      return core::Gaussian2::fromSigmaRho(a.p_world.back(), 0.4, 0.4, 0.0);
    });
  }
};

}  // namespace covnav::test
