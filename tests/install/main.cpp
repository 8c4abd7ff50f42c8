// A downstream program built against an installed covnav through find_package(covnav).
#include <covnav/prediction/folders.h>
#include <covnav/prediction/kinematic_predictor.h>
#include <covnav/prediction/predictor_registry.h>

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
  if (std::abs(mean.x() - 6.5) > 1e-9) return 1;
  // The deployment door finds the installed models (share/covnav/models) without being told.
  std::cout << "downstream: models folder " << covnav::prediction::resolveModelsDir() << "\n";
  const auto cv = covnav::prediction::makePredictor("cv");
  const auto from_models = cv->predict(obs)[0].steps.back().top();
  std::cout << "downstream: installed cv model, final mean " << from_models.mean().transpose()
            << "\n";
  return std::abs(from_models.mean().x() - 6.5) < 1e-9 && from_models.cov().trace() > 0 ? 0 : 1;
}
