// A downstream program built against an installed covnav through find_package(covnav).
#include <covnav/prediction/kinematic_predictor.h>

#include <cmath>
#include <iostream>

int main() {
  covnav::prediction::KinematicPredictor predictor({});
  covnav::prediction::Observation obs;
  obs.t0_s = 0.4;
  covnav::core::AgentTrack t;
  t.id = 1;
  t.append(0.0, {0, 0});
  t.append(0.4, {0.5, 0});
  obs.agents = {t};
  const auto mean = predictor.predict(obs)[0].steps.back().top().mean();
  std::cout << "downstream: final mean " << mean.transpose() << "\n";
  return std::abs(mean.x() - 6.5) < 1e-9 ? 0 : 1;
}
