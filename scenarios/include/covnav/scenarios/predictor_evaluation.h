#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "covnav/collision/risk_calibration.h"
#include "covnav/prediction/metrics.h"

namespace covnav::scenarios {

/// Configuration of evaluatePredictors() (`covnav evaluate`): which registered predictors are
/// scored on which leave-one-scene-out splits (docs/metrics.md), and what else is measured.
struct PredictorEvaluationOptions {
  std::vector<std::string> predictors;  ///< registered predictor names
  /// A split name (eth, hotel, univ, zara1, zara2) or "all": every split, then an "average" row
  /// per predictor and agent set (prediction::averageReports).
  std::string split;
  std::string data_root;   ///< the ETH/UCY folder, resolved (prediction::resolveDataRoot)
  std::string models_dir;  ///< the models folder, resolved (prediction::resolveModelsDir)
  /// Also scored, each with the predictors built for the first split.
  std::vector<std::string> test_files;
  /// Non-empty: every scored prediction with its truth as JSON Lines to
  /// <dump_dir>/<predictor>_<split>.jsonl (prediction::predictionJsonLine).
  std::string dump_dir;
  int bootstrap = 1000;  ///< replicates of the 95 % cluster-bootstrap intervals, >= 10
  bool progress = true;  ///< progress bar on stderr
  /// test, the selection / calibration half of the val part, or nested: each val scene's
  /// selection half scored by predictors whose calibration was refitted without that scene
  /// (prediction::nestedSelectionFolds; one base and its _gsm, _ogsm, _igsm; no test files or
  /// dumps).
  std::string part = "test";
  /// nested only: the prior strengths and forgettings the online rows choose from inside each
  /// fold (empty: prediction::CalibrateOptions' grid, as `covnav calibrate ogsm`). One of each
  /// scores that pair held out, the way to compare pairs on the training scenes.
  std::vector<double> prior_strengths, forgettings;
  /// Online predictors also learn each step of a prediction once its own time has passed
  /// (prediction::EvaluationOptions::reveal_each_step), in every part; in the nested part the
  /// folds choose their prior strength and forgetting on walks that do the same.
  bool reveal_each_step = false;
  /// Also bins the exact collision probability of probe discs against the truth
  /// (collision::RiskCalibrationTally, docs/collision.md).
  bool risk_calibration = false;
  double probe_radius_m = 0.6;  ///< radius of the probe discs
  int probes_per_step = 4;      ///< probe discs per prediction step
  /// Called with the path of every file written (dumps, plots); may be empty.
  std::function<void(const std::string& path)> on_written;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// A group of prediction steps (1-based, inclusive) that the risk calibration and the HDR
/// figures also report apart: the planner commits to the first steps (the next replanning
/// period and its contingency), so their reliability matters most.
struct HorizonGroup {
  std::string name;  ///< e.g. "steps_1_3"
  int first_step = 1, last_step = 1;
};

/// Steps 1-3 (0.4-1.2 s at dt 0.4 s), 4-6 and 7-12; the last group also takes any step beyond
/// 12, so the groups partition the steps of every prediction.
const std::vector<HorizonGroup>& horizonGroups();

/// The index into horizonGroups() of a 1-based step (>= 1).
std::size_t horizonGroupOf(int step);

/// One row of the evaluation: one predictor on one split (or file, or "average") and agent set.
/// One fold of a nested row (part "nested"): the training scene held out, how many of its
/// selection-half windows were scored, and the online updater's prior strength and forgetting
/// chosen inside the fold (NaN for a row without an online updater).
struct NestedFoldScore {
  std::string held_out;
  std::size_t windows = 0;
  double prior_strength = std::numeric_limits<double>::quiet_NaN();
  double forgetting = std::numeric_limits<double>::quiet_NaN();
};

struct PredictorEvaluationRow {
  std::string predictor, split;
  bool oracle = false;
  prediction::MetricsReport report;
  /// With risk_calibration, on the rows of all agents.
  std::vector<collision::RiskCalibrationBin> risk_calibration{};
  /// With risk_calibration, on the rows of all agents: the same probes per horizon group
  /// (horizonGroups() order); their probes and hits add up to risk_calibration's.
  std::vector<std::vector<collision::RiskCalibrationBin>> risk_calibration_by_horizon{};
  prediction::AgentMotion agents = prediction::AgentMotion::kAll;
  std::size_t components = 1;  ///< the most mixture components of one step
  bool online = false;
  double dt_s = 0.0;  ///< the step of the scored predictions, s
  /// Part "nested", on a split's rows: its folds in the order scored (empty otherwise).
  std::vector<NestedFoldScore> nested_folds{};
};

/// What evaluatePredictors() measured, and on what.
struct PredictorEvaluation {
  std::vector<PredictorEvaluationRow> rows;
  std::string data_root;
  std::string part;
  std::string models_split_for_test_files;  ///< the first split: the models the files used
  bool risk_calibration = false;
  double probe_radius_m = 0.0;
};

/// Scores the predictors: per split the windows of its part, a predictor built with that
/// split's models (model_set = split), all / moving / standing rows; with split "all" the
/// average rows; then the test files. Throws covnav::Error for invalid options, an unknown
/// predictor, or a split or file that yields no window.
PredictorEvaluation evaluatePredictors(const PredictorEvaluationOptions& options);

/// The markdown table of the rows with its legend, then, with risk calibration, the risk
/// calibration table.
std::string evaluationTables(const PredictorEvaluation& evaluation);

/// The rows, units and provenance as a JSON document (2-space indent, final newline).
std::string evaluationJson(const PredictorEvaluation& evaluation);

/// Writes the SVG plots into `dir` (per split: coverage_, ppei_, mahalanobis_; with risk
/// calibration reliability_); calls `on_written` with each path.
void writeEvaluationPlots(const PredictorEvaluation& evaluation, const std::string& dir,
                          const std::function<void(const std::string& path)>& on_written = {});

}  // namespace covnav::scenarios
