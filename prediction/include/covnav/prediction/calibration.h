#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "covnav/prediction/calibration_split.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// The post-hoc calibration methods `covnav calibrate` fits (docs/calibration.md):
/// - gsm: per-step Gaussian scale mixture of the base covariance, weights by maximum likelihood
///   (per motion class: moving / standing agents);
/// - conf: split-conformal per-step quantile of the base's Mahalanobis distance, one window per
///   pedestrian, with the finite-sample correction;
/// - aci: adaptive conformal inference around `<base>_gsm`, its step size chosen on the
///   selection half;
/// - ogsm: online scale mixture around `<base>_gsm`, its prior strength and forgetting chosen on
///   the selection half walked online, scene by scene, each scene's prior fitted on the
///   calibration half of the other scenes (the scene shift the test faces).
const std::vector<std::string>& calibrationMethods();

/// The sigma floor (m) of every component a calibrated predictor emits.
inline constexpr double kCalibrationSigmaFloorM = 0.05;
/// The miscoverage conf and aci target by default: 1 - 98.89 %, the mass of PPEI_3 / HDR_3.
inline constexpr double kDefaultConformalAlpha = 0.011108996538242;

/// The predictor the planner, the closed loop and the demo use by default, registered also as
/// `recommended`: covnet_igsm, chosen by the nested leave-one-scene-out rule (docs/calibration.md,
/// "The selection rule"; session 11 to 16: covnet_gsm, chosen on the selection halves).
inline constexpr const char* kRecommendedPredictor = "covnet_igsm";

/// What one `covnav calibrate METHOD --base BASE --split SET` run does.
struct CalibrateOptions {
  std::string method;      ///< gsm | conf | aci | ogsm
  std::string base;        ///< registered predictor (one Gaussian per step), e.g. covnet, cv
  std::string model_set;   ///< eth|hotel|univ|zara1|zara2|all5
  std::string data_root;   ///< ETH/UCY root
  std::string models_dir;  ///< where the base's files are read and the result is written
  /// gsm: covariance multipliers of the components (the default: 1/16 .. 64, ratio 4).
  std::vector<double> scales = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0};
  /// gsm: a motion class keeps its own weights only with at least this many points per step.
  std::size_t min_class_points = 200;
  double alpha = kDefaultConformalAlpha;  ///< conf, aci: target miscoverage
  /// aci: candidate step sizes. Among those whose online coverage of the adapted level on the
  /// selection half is within 0.5 point of 1 - alpha the lowest online NLL wins, else the one
  /// closest to the level.
  std::vector<double> gammas = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05};
  /// ogsm: candidate Dirichlet prior strengths (pseudo-points) and forgetting factors; the pair
  /// with the lowest online NLL over the held-out scenes of the selection half wins.
  std::vector<double> prior_strengths = {3, 10, 30, 100, 300};
  std::vector<double> forgettings = {1.0, 0.995, 0.98};
  /// ogsm: the unit the held-out walks hold out: "scene" (default since session 18: each
  /// benchmark scene, benchmarkSceneOf, as the nested selection does; crowds_zara03 and
  /// uni_examples are never held out and stay in every fit) or "file" (each val file alone, the
  /// rule of the models made before: a held-out file's prior saw the other files of its scene).
  std::string held_out = "scene";
  /// ogsm: the held-out walks also reveal each step of a prediction once its own time has
  /// passed (EvaluationOptions::reveal_each_step), not only whole windows.
  bool reveal_each_step = false;
  std::uint64_t val_seed = kValHalfSeed;  ///< the calibration / selection split of val
  std::uint64_t seed = 1;                 ///< conf: which window of each pedestrian is kept
  bool progress = true;
  std::string command;  ///< stored in the file
  std::string validate() const;
};

/// Empty when every prior strength is finite and > 0 and every forgetting lies in (0, 1], else
/// what is wrong (CalibrateOptions::validate, and the grids `covnav evaluate --part nested`
/// takes). Empty lists are valid here.
std::string onlineGridProblem(const std::vector<double>& prior_strengths,
                              const std::vector<double>& forgettings);

struct CalibrateReport {
  std::string model_path;
  std::string summary;  ///< a paragraph for the log and models/README.md
  double seconds = 0.0;
};

/// Fits the method on the calibration half of the set's val part (after running the base
/// predictor from its model files), measures the result on the selection half, and writes
/// <models_dir>/<base>_<method>_<set>.json atomically. Never reads a test part. Throws
/// covnav::Error on bad options, a base that is not one Gaussian per step, or missing files.
CalibrateReport calibrate(const CalibrateOptions& options);

/// What nestedSelectionFolds() builds (issue 28, the nested leave-one-scene-out selection).
struct NestedSelectionOptions {
  std::string data_root;        ///< ETH/UCY root
  std::string models_dir;       ///< the base's model files and the ogsm files (lambda, rho)
  std::string split;            ///< eth|hotel|univ|zara1|zara2: its val part only is read
  std::string base = "covnet";  ///< one Gaussian per step
  /// Registered names: the base itself, <base>_gsm, <base>_ogsm, <base>_igsm.
  std::vector<std::string> predictors;
  CalibrateOptions fit;  ///< scales and min_class_points of the gsm fits, val_seed; the grid of
                         ///< prior strengths and forgettings the online rows choose from
  /// The unit held out: false (default) the benchmark scene of each val file
  /// (benchmarkSceneOf: the split's four training scenes; crowds_zara03 and uni_examples are
  /// never held out and are in every fit); true each val file alone (session 16's folds).
  bool by_file = false;
  /// The online rows' prior strength and forgetting: true (default) chosen inside each fold
  /// as `covnav calibrate ogsm` chooses them, on the other units only; false the model file's.
  bool online_params_per_fold = true;
  bool progress = false;
};

/// An online row's prior strength and forgetting (NaN for the other rows).
struct OnlineParams {
  double prior_strength = std::numeric_limits<double>::quiet_NaN();
  double forgetting = std::numeric_limits<double>::quiet_NaN();
};

/// One held-out training scene: its selection-half windows and, per requested predictor (in
/// options.predictors order), one built with every calibration fitted without that scene.
struct NestedSelectionFold {
  std::string held_out;  ///< the unit held out: a benchmark scene, or a val file stem (by_file)
  std::vector<Window> windows;
  std::vector<std::unique_ptr<Predictor>> predictors;
  std::vector<OnlineParams> online_params;  ///< per predictor, what its online updater uses
};

/// The nested leave-one-scene-out selection (docs/calibration.md, "The selection rule"): for
/// each unit X of the split's val part (a benchmark scene, or a val file with by_file), the gsm
/// weights are refitted on the calibration half of the other units and the predictors are built
/// around them (ogsm and igsm with that gsm as their prior, and the prior strength and
/// forgetting chosen on the other units' held-out walks, or the model file's); X's
/// selection-half windows are what they are scored on. Reads the val part only, never the
/// split's test part. Throws covnav::Error on an unsupported predictor name or a val part with
/// fewer than two units (three with per-fold online parameters).
std::vector<NestedSelectionFold> nestedSelectionFolds(const NestedSelectionOptions& options);

/// <models_dir>/<base>_<method>_<set>.json
std::string calibrationModelPath(const std::string& models_dir, const std::string& base,
                                 const std::string& method, const std::string& model_set);

}  // namespace covnav::prediction
