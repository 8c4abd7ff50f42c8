#pragma once

#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"
#include "covnav/core/scene.h"
#include "covnav/planner/plan_types.h"
#include "covnav/prediction/observation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/scenarios/scenario.h"

namespace covnav::scenarios {

/// The crowd of a scenario on its real-time clock: the recorded file (read with the scenario's
/// real step, restricted to its frame window) or the simulated synthetic crowd. Recorded files
/// are read from data_root; throws covnav::Error naming the file.
core::Scene loadCrowd(const Scenario& scenario, const std::string& data_root);

/// Throws covnav::Error naming the scenario file, the episode's line and its times unless the
/// episode's drive, from its start time for its time limit (time_limit_factor x the straight
/// line at the robot's top speed, as the runner gives it), overlaps the span of the recorded
/// crowd (its first to its last sample): otherwise the robot drives through an empty crowd.
/// Also when a recorded crowd has no sample at all. A synthetic crowd's span is checked when
/// the file is read. `time_s` >= 0 checks a drive from that time instead (`covnav plan --time`);
/// `episode` < the episode count checks that episode only.
void checkEpisodeTimes(const Scenario& scenario, const core::Scene& crowd,
                       std::size_t episode = static_cast<std::size_t>(-1), double time_s = -1.0,
                       double time_limit_factor = kTimeLimitFactor);

/// What a predictor may see at time t, from samples at or before t only: every agent seen within
/// the last dt_s (a tracker still holds it), its track put on the grid t - k dt_s
/// (k = history_steps - 1 .. 0) by prediction::resampleObservation (linear interpolation inside
/// the track's span, nothing extrapolated). Seconds and metres.
prediction::Observation observeAt(const core::Scene& crowd, double t_s, double dt_s = 0.4,
                                  int history_steps = 8, int horizon_steps = 12);

/// Everything one `covnav plan` produces.
struct PlanOnceReport {
  prediction::Observation observation;
  std::vector<core::PredictedTrajectory> predictions;
  planner::RobotState start;
  planner::PlanGoal goal;
  planner::PlanResult result;
  double prediction_ms = 0.0;
};

/// Options of planOnce(); empty strings take the scenario's own values.
struct PlanOnceOptions {
  std::size_t episode = 0;
  double time_s = -1.0;    ///< < 0: the episode's start time
  std::string predictor;   ///< "" = the scenario's
  std::string model_set;   ///< "" = defaultModelSet()
  std::string data_root;   ///< the ETH/UCY folder (recorded crowds only)
  std::string models_dir;  ///< "" = prediction::resolveModelsDir("")
};

/// Plans once from the scenario's episode at the given time: observation, prediction, plan.
PlanOnceReport planOnce(const Scenario& scenario, const PlanOnceOptions& options);

/// The predictor options a risk model needs: for a model whose predictor must build sets at a
/// miscoverage (planner::RiskModel::predictorAlpha(), the set model) alpha = that miscoverage, so
/// that a `<base>_conf` predictor emits the set the planner avoids.
prediction::PredictorOptions predictorOptionsFor(const planner::CrowdRiskOptions& risk);

/// Writes the picture of one plan as SVG: static obstacles, observed tracks, predicted means
/// with 1- and 3-sigma ellipses of each component, the path before (dashed) and after
/// refinement, goal, and the per-step risk as a strip chart below the map.
void writePlanSvg(const std::string& path, const Scenario& scenario, const PlanOnceReport& report);

}  // namespace covnav::scenarios
