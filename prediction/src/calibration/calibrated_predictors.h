#pragma once

// The post-hoc calibrated predictors <base>_gsm, <base>_conf, <base>_aci, <base>_ogsm (private;
// the registry builds them from their model files, calibration.cpp from a model in memory).

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "calibration/calibration_model.h"
#include "covnav/prediction/conformal.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/scale_mixture.h"

namespace covnav::prediction {
class PredictorRegistry;
namespace detail {

/// 0 moving, 1 standing (observedNetSpeed below the threshold with at least two samples).
int motionClassOf(const core::AgentTrack& track, double standing_speed_mps);

/// The base prediction of one agent behind a scale-mixture prediction.
struct BaseRecord {
  int motion_class = 0;
  std::vector<core::Gaussian2> steps;
};

/// Laws per motion class and step: [class][step].
using ClassStepLaws = std::vector<std::vector<ScaleMixtureLaw>>;

/// <base>_gsm: per step and motion class, the base Gaussian replaced by a scale mixture of it.
class GsmPredictor final : public Predictor {
 public:
  GsmPredictor(std::string name, std::unique_ptr<Predictor> base, CalibrationModel model);
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  /// With every component's covariance also multiplied by extra[class][step] (ACI's scale).
  std::vector<core::PredictedTrajectory> predictScaled(
      const Observation& observation, const std::vector<std::vector<double>>& extra) const;
  /// With the given laws instead of the model's; `record` (if given) receives each agent's
  /// motion class and base Gaussians.
  std::vector<core::PredictedTrajectory> predictWithLaws(const Observation& observation,
                                                         const ClassStepLaws& laws,
                                                         std::vector<BaseRecord>* record) const;
  /// The law of one motion class and step.
  const ScaleMixtureLaw& law(int motion_class, int step) const;
  const CalibrationModel& model() const { return model_; }

 private:
  std::vector<core::PredictedTrajectory> assemble(const Observation& observation,
                                                  const ClassStepLaws& laws,
                                                  const std::vector<std::vector<double>>& extra,
                                                  std::vector<BaseRecord>* record) const;
  std::string name_;
  std::unique_ptr<Predictor> base_;
  CalibrationModel model_;
  ClassStepLaws laws_;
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

/// <base>_ogsm: <base>_gsm whose weights (per step and motion class) are updated online from
/// revealed outcomes by OnlineScaleMixture, with the gsm weights as the Dirichlet prior of the
/// model's strength. It keeps the motion class and base Gaussians of every prediction it emitted,
/// keyed by (agent id, t0), until that prediction is revealed; at most kMaxPending of them, the
/// oldest forgotten first (an outcome whose prediction it no longer holds, or never made, is
/// ignored and counted in unmatched()). predict() and reveal() may run concurrently (one mutex).
/// With `incremental` (<base>_igsm, issue 28) the weights come from IncrementalScaleMixture (the
/// same model and settings, O(J) per revealed truth) instead of OnlineScaleMixture's SQUAREM
/// cycle over the whole window.
class OgsmPredictor final : public OnlinePredictor {
 public:
  static constexpr std::size_t kMaxPending = 16384;
  OgsmPredictor(std::string name, std::unique_ptr<GsmPredictor> gsm, CalibrationModel model,
                bool incremental = false);
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  void reset() override;
  void reveal(const core::PredictedTrajectory& prediction,
              const std::vector<Eigen::Vector2d>& truth) override;
  /// Learns the steps of `truth` not yet learned for this prediction and keeps holding it.
  void revealSoFar(const core::PredictedTrajectory& prediction,
                   const std::vector<Eigen::Vector2d>& truth) override;
  /// The current weights (before pruning) of a motion class and step.
  std::vector<double> weightsOf(int motion_class, int step) const;
  /// Revealed truths absorbed so far (all classes and steps), and outcomes ignored.
  std::size_t absorbed() const;
  std::size_t unmatched() const;
  /// Predictions held awaiting their outcome.
  std::size_t pending() const;

 private:
  using Key = std::pair<int, long long>;  ///< agent id, t0 in microseconds
  void absorb(const core::PredictedTrajectory& prediction,
              const std::vector<Eigen::Vector2d>& truth, bool whole);
  struct Held {
    std::uint64_t seq = 0;
    BaseRecord base;
    std::size_t revealed = 0;  ///< steps learned so far (revealSoFar)
  };
  std::string name_;
  std::unique_ptr<GsmPredictor> gsm_;
  CalibrationModel model_;
  mutable std::mutex mutex_;
  bool incremental_ = false;
  std::vector<std::vector<OnlineScaleMixture>> mix_;       ///< [class][step], !incremental_
  std::vector<std::vector<IncrementalScaleMixture>> inc_;  ///< [class][step], incremental_
  mutable std::map<Key, Held> held_;
  mutable std::deque<std::pair<Key, std::uint64_t>> order_;  ///< insertion order
  mutable std::uint64_t seq_ = 0;
  std::size_t absorbed_ = 0, unmatched_ = 0;
};

/// Builds a calibrated predictor from a model already in memory around `base`.
std::unique_ptr<Predictor> makeCalibratedPredictor(const std::string& name,
                                                   std::unique_ptr<Predictor> base,
                                                   const CalibrationModel& model, double alpha);

/// Registers <base>_gsm, _conf, _aci, _ogsm, _igsm for covnet and cv, and `recommended`.
void registerCalibratedPredictors(PredictorRegistry& registry);

}  // namespace detail
}  // namespace covnav::prediction
