// A downstream program built against an installed covnav through find_package(covnav): a
// predictor from the installed models and a Ceres risk functor of covnav::collision.
#include <ceres/ceres.h>
#include <covnav/collision/disc_probability.h>
#include <covnav/collision/risk_costs.h>
#include <covnav/prediction/folders.h>
#include <covnav/prediction/kinematic_predictor.h>
#include <covnav/prediction/predictor_registry.h>

#include <cmath>
#include <iostream>
#include <memory>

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
  const auto first = cv->predict(obs)[0].steps.front().top();
  std::cout << "downstream: installed cv model, first mean " << first.mean().transpose() << "\n";
  if (!(first.cov().trace() > 0)) return 1;
  // A Ceres risk functor (its header needs Ceres, which covnav::collision carries): the hinge on
  // the log collision bound is positive next to the pedestrian and ~0 far from it.
  std::unique_ptr<ceres::CostFunction> cost(
      covnav::collision::LogRiskCost::Create(first, 0.6, 0.01));
  auto residual = [&](double x, double y) {
    const double p[2] = {x, y};
    const double* params[] = {p};
    double r = 0.0;
    cost->Evaluate(params, &r, nullptr);
    return r;
  };
  const double near = residual(first.mean().x(), first.mean().y() + 0.1);
  const double far = residual(first.mean().x(), first.mean().y() + 10.0);
  std::cout << "downstream: risk residual near " << near << ", far " << far << "\n";
  return near > 0.1 && far < 1e-3 ? 0 : 1;
}
