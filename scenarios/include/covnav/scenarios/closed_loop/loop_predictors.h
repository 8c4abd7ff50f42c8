#pragma once

#include <memory>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::scenarios {

/// The closed loop's `oracle`: every observed pedestrian's true future (the recorded samples
/// after t0, linearly interpolated onto the prediction grid; constant velocity of the last
/// recorded segment once the recording ends, i.e. walking out of the scene) with a tiny isotropic
/// covariance sigma_m^2 I. An OraclePredictor: only a harness that knows the future (the closed
/// loop on replayed crowds) can run it, and every table marks its rows as oracle. It sees only
/// the agents observed at t0: a pedestrian that enters later is unknown to it until then.
class FuturePredictor final : public prediction::OraclePredictor {
 public:
  static constexpr const char* kName = "oracle";
  /// Throws covnav::Error unless 0 < sigma_m <= 1.
  explicit FuturePredictor(double sigma_m = 0.02);
  std::string name() const override { return kName; }
  std::vector<core::PredictedTrajectory> predictWithFuture(
      const prediction::Observation& observation,
      const std::vector<core::AgentTrack>& future) const override;

 private:
  double sigma_m_;
};

/// Prefixes of the two diagnostic transforms of a base predictor, which split the loop's losses
/// between a predictor's mean errors and its spread (docs/closed_loop.md, "Mean against
/// spread"): `truemean_<base>` and `sharp_<base>`, where base is a registered predictor that
/// neither sees the future nor learns online.
constexpr const char* kTrueMeanPrefix = "truemean_";
constexpr const char* kSharpPrefix = "sharp_";
/// The largest spread scale S of `truemean<S>_<base>`.
constexpr double kMaxSpreadScale = 4.0;

/// `truemean_<base>`: the base's distributions, each step's mixture moved as a whole so that its
/// mean is the oracle's position (FuturePredictor); the spread and shape stay the base's. An
/// oracle (replayed crowds only): with it the loop loses only what the base's spread costs.
/// `truemean<S>_<base>` (e.g. truemean0.5_covnet_gsm) also scales every component's standard
/// deviations by S (covariances by S^2): the spread of a base whose errors were S times its own.
class TrueMeanPredictor final : public prediction::OraclePredictor {
 public:
  /// Throws covnav::Error unless 0 < spread_scale <= kMaxSpreadScale.
  explicit TrueMeanPredictor(std::unique_ptr<prediction::Predictor> base,
                             double spread_scale = 1.0);
  /// truemean_<base>, or truemean<S>_<base> with S as the shortest decimal (%g).
  std::string name() const override;
  std::vector<core::PredictedTrajectory> predictWithFuture(
      const prediction::Observation& observation,
      const std::vector<core::AgentTrack>& future) const override;

 private:
  std::unique_ptr<prediction::Predictor> base_;
  double spread_scale_;
  FuturePredictor truth_;
};

/// `sharp_<base>`: each step of the base's prediction replaced by one Gaussian at its mixture
/// mean with the oracle's covariance sigma_m^2 I: the base's mean errors with no spread to hedge
/// them (deployable, but overconfident by construction).
class SharpPredictor final : public prediction::Predictor {
 public:
  /// Throws covnav::Error unless 0 < sigma_m <= 1.
  explicit SharpPredictor(std::unique_ptr<prediction::Predictor> base, double sigma_m = 0.02);
  std::string name() const override { return kSharpPrefix + base_->name(); }
  std::vector<core::PredictedTrajectory> predict(
      const prediction::Observation& observation) const override;

 private:
  std::unique_ptr<prediction::Predictor> base_;
  double sigma_m_;
};

/// The predictor name of the closed loop's static-only planner: no pedestrian is predicted.
constexpr const char* kNoPredictorName = "none";

/// Every name the closed loop accepts: the registered predictors (prediction::PredictorRegistry,
/// so that predictors added later appear without a change here), `oracle` and `none`. The
/// diagnostic transforms (`truemean_<base>`, `sharp_<base>`) are accepted too but not listed.
std::vector<std::string> loopPredictorNames();

/// Empty when every name is one of loopPredictorNames(), else "unknown predictor '...' (known:
/// ...)" for the first that is not.
std::string loopPredictorsProblem(const std::vector<std::string>& names);

/// Builds a loop predictor by name: nullptr for `none`, a FuturePredictor for `oracle`, a
/// transform around its base for `truemean_<base>` and `sharp_<base>`, else
/// prediction::makePredictor(name, models_dir, model_set, options). Throws covnav::Error on an
/// unknown name (listing loopPredictorNames()), a transform of an oracle or online base, or a
/// missing model file.
std::unique_ptr<prediction::Predictor> makeLoopPredictor(
    const std::string& name, const std::string& models_dir, const std::string& model_set,
    const prediction::PredictorOptions& options = {});

/// Whether the named loop predictor sees the future (`oracle`, `truemean_<base>`, or a
/// registered oracle).
bool isOracleLoopPredictor(const std::string& name);

/// Whether the named loop predictor reads the replayed pedestrians' recorded future, so that it
/// runs only on replayed crowds and without a tracker: `oracle` and `truemean_<base>`.
bool readsTheReplayedFuture(const std::string& name);

}  // namespace covnav::scenarios
