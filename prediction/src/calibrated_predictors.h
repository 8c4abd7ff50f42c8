#pragma once

// The post-hoc calibrated predictors <base>_gsm, <base>_conf, <base>_aci (private; the registry
// builds them from their model files, calibration.cpp from a model in memory).

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "calibration_model.h"
#include "covnav/prediction/conformal.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/scale_mixture.h"

namespace covnav::prediction {
class PredictorRegistry;
namespace detail {

/// 0 moving, 1 standing (observedNetSpeed below the threshold with at least two samples).
int motionClassOf(const core::AgentTrack& track, double standing_speed_mps);

/// <base>_gsm: per step and motion class, the base Gaussian replaced by a scale mixture of it.
class GsmPredictor final : public Predictor {
 public:
  GsmPredictor(std::string name, std::unique_ptr<Predictor> base, CalibrationModel model);
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  /// With every component's covariance also multiplied by extra[class][step] (ACI's scale).
  std::vector<core::PredictedTrajectory> predictScaled(
      const Observation& observation, const std::vector<std::vector<double>>& extra) const;
  /// The law of one motion class and step.
  const ScaleMixtureLaw& law(int motion_class, int step) const;
  const CalibrationModel& model() const { return model_; }

 private:
  std::string name_;
  std::unique_ptr<Predictor> base_;
  CalibrationModel model_;
  std::vector<std::vector<ScaleMixtureLaw>> laws_;  ///< [class][step]
};

/// <base>_conf: the base covariance of step k scaled so that its (1 - alpha) ellipse is the
/// split-conformal set: Sigma' = q_k^2 / (-2 ln alpha) Sigma (floored).
class ConformalPredictor final : public Predictor {
 public:
  /// alpha 0 = the model's; throws covnav::Error when alpha is below what the scores support.
  ConformalPredictor(std::string name, std::unique_ptr<Predictor> base, CalibrationModel model,
                     double alpha);
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  double alpha() const { return alpha_; }
  /// The conformal radius (base Mahalanobis distance) of step k.
  double radius(int step) const { return radius_.at(step); }

 private:
  std::string name_;
  std::unique_ptr<Predictor> base_;
  CalibrationModel model_;
  double alpha_;
  std::vector<double> radius_, scale_;
};

/// <base>_aci: <base>_gsm with one covariance multiplier per step and motion class, set from
/// the ACI level alpha_t of that step: c = Q(1 - alpha_t) / Q(1 - alpha) with Q the quantile of
/// the squared radius under the class's law (so its HDR at 1 - alpha is the set at 1 - alpha_t).
class AciPredictor final : public OnlinePredictor {
 public:
  AciPredictor(std::string name, std::unique_ptr<GsmPredictor> gsm, CalibrationModel model,
               double alpha);
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  void reset() override;
  void reveal(const core::PredictedTrajectory& prediction,
              const std::vector<Eigen::Vector2d>& truth) override;
  /// The current alpha_t of step k.
  double alphaOf(int step) const;

 private:
  std::string name_;
  std::unique_ptr<GsmPredictor> gsm_;
  CalibrationModel model_;
  double alpha_;
  std::vector<std::vector<double>> q_target_;  ///< [class][step] Q(1 - alpha)
  mutable std::mutex mutex_;
  AciUpdater updater_;
};

/// Builds a calibrated predictor from a model already in memory around `base`.
std::unique_ptr<Predictor> makeCalibratedPredictor(const std::string& name,
                                                   std::unique_ptr<Predictor> base,
                                                   const CalibrationModel& model, double alpha);

/// Registers covnet_gsm, cv_gsm, covnet_conf, cv_conf, covnet_aci, cv_aci and `recommended`.
void registerCalibratedPredictors(PredictorRegistry& registry);

}  // namespace detail
}  // namespace covnav::prediction
