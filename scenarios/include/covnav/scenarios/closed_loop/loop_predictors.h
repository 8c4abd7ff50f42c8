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

/// The predictor name of the closed loop's static-only planner: no pedestrian is predicted.
constexpr const char* kNoPredictorName = "none";

/// Every name the closed loop accepts: the registered predictors (prediction::PredictorRegistry,
/// so that predictors added later appear without a change here), `oracle` and `none`.
std::vector<std::string> loopPredictorNames();

/// Empty when every name is one of loopPredictorNames(), else "unknown predictor '...' (known:
/// ...)" for the first that is not.
std::string loopPredictorsProblem(const std::vector<std::string>& names);

/// Builds a loop predictor by name: nullptr for `none`, a FuturePredictor for `oracle`, else
/// prediction::makePredictor(name, models_dir, model_set, options). Throws covnav::Error on an
/// unknown name (listing loopPredictorNames()) or a missing model file.
std::unique_ptr<prediction::Predictor> makeLoopPredictor(
    const std::string& name, const std::string& models_dir, const std::string& model_set,
    const prediction::PredictorOptions& options = {});

/// Whether the named loop predictor sees the future (`oracle`, or a registered oracle).
bool isOracleLoopPredictor(const std::string& name);

}  // namespace covnav::scenarios
