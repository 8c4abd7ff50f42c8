#pragma once

// The calibration model files <base>_<method>_<set>.json (private): what `covnav calibrate`
// writes and the calibrated predictors read.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "covnav/prediction/calibration.h"
#include "covnav/prediction/metrics.h"

namespace covnav::prediction::detail {

/// Motion classes of the gsm weights: 0 moving, 1 standing (observedNetSpeed below
/// standing_speed_mps; an agent seen once counts as moving).
inline constexpr int kMotionClasses = 2;

struct CalibrationModel {
  static constexpr int kFormatVersion = 1;
  std::string method;  ///< gsm | conf | aci | ogsm
  std::string base;    ///< registry name of the base predictor
  std::string model_set;
  double dt_s = 0.4;
  int horizon_steps = 12;
  double sigma_floor_m = kCalibrationSigmaFloorM;
  double standing_speed_mps = kStandingSpeedMps;
  std::uint64_t val_seed = kValHalfSeed;
  std::string command;
  /// gsm: covariance multipliers and weights [class][step][scale].
  std::vector<double> scales;
  std::vector<std::vector<std::vector<double>>> weights;
  /// conf: target miscoverage and the calibration scores (base Mahalanobis distance) per step,
  /// ascending, one window per pedestrian. aci: target miscoverage.
  double alpha = kDefaultConformalAlpha;
  std::vector<std::vector<double>> scores;
  /// aci: step size and the bounds of the covariance multiplier (alpha_t <= 0 gives max_scale,
  /// alpha_t >= 1 min_scale).
  double gamma = 0.005;
  double min_scale = 0.01, max_scale = 100.0;
  /// ogsm: the Dirichlet prior strength (pseudo-points) of the gsm weights, the forgetting
  /// factor per revealed truth, the uniform share of the prior, the truths kept and the EM
  /// iterations per update (OnlineScaleMixtureOptions).
  double prior_strength = 100.0, forgetting = 1.0, uniform_share = 0.01;
  int window = 2000, em_iterations = 1;
  nlohmann::json report = nlohmann::json::object();  ///< fit and selection-half figures
  std::string validate() const;                      ///< empty when valid
};

void saveCalibrationModel(const CalibrationModel& model, const std::string& path);
/// Reads and checks a file; throws covnav::Error naming the file and the command that
/// regenerates it.
CalibrationModel loadCalibrationModel(const std::string& path, const std::string& method,
                                      const std::string& base, const std::string& model_set);

}  // namespace covnav::prediction::detail
