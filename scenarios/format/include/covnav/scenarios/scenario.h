#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "covnav/core/obstacles.h"
#include "covnav/core/scene.h"
#include "covnav/navigation/controller.h"
#include "covnav/navigation/risk_budget.h"
#include "covnav/planner/plan_types.h"
#include "covnav/scenarios/tracker_options.h"

namespace covnav::scenarios {

/// A drive's time limit is this factor times its straight line at the robot's top speed (the
/// closed loop's default, ClosedLoopOptions::time_limit_factor).
inline constexpr double kTimeLimitFactor = 3.0;

/// One start/goal pair of a scenario, with the time the robot sets off.
struct Episode {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;   ///< initial heading (unicycle); default: towards the goal
  double start_time_s = 0.0;  ///< on the crowd's real-time clock
  /// The replace-a-pedestrian protocol: the recorded pedestrian (agent id) whose walk the robot
  /// drives instead; that pedestrian is removed from the crowd for the episode. -1: none.
  int replaces_agent = -1;
  /// The robot's speed at the start along heading_rad (m/s, at most the robot's max_speed); NaN:
  /// the scenario's initial speed (Scenario::initial_speed_mps, 0 by default).
  double initial_speed_mps = std::numeric_limits<double>::quiet_NaN();
  /// The line of its start time in the scenario file (of the episode where it gives none), for
  /// messages about the time found when the crowd is loaded; 0: not read from a file.
  int line = 0;
};

/// Where the pedestrians come from.
struct CrowdSource {
  enum class Kind { kRecorded, kSynthetic };
  Kind kind = Kind::kSynthetic;
  // kRecorded: an ETH/UCY file, relative to the data folder, and its real time step.
  std::string file;  ///< e.g. "eth/test/biwi_eth.txt"
  std::int64_t first_frame = std::numeric_limits<std::int64_t>::min();  ///< frame window
  std::int64_t last_frame = std::numeric_limits<std::int64_t>::max();
  /// Real seconds between consecutive annotations (10 frame ids): 0.4 for the UCY files and
  /// biwi_hotel, 0.6667 for biwi_eth (annotated at 2.5 fps with ids 6 apart, stored
  /// interpolated to ids 10 apart: docs/scenarios.md). Defaults to that rule from the file name.
  double step_s = 0.4;
  // kSynthetic: pedestrians simulated by the Social Force Model.
  std::string pattern = "crossing";  ///< crossing (two streams in a corridor) | plaza
  int pedestrians = 20;
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  /// Where walkers appear: "edge" (0.6 m inside the map edge) or "outside" (beyond it, walking
  /// in: CrowdSimulationOptions::entry).
  std::string entry = "edge";
};

/// A scenario, format v1 (docs/scenarios.md): the map, the robot, what to plan and against
/// which predictor. Loaded from YAML by loadScenario().
struct Scenario {
  std::string name;
  std::string path;  ///< the file it was read from
  Eigen::Vector2d lo_m = Eigen::Vector2d::Zero(), hi_m = Eigen::Vector2d::Zero();
  std::vector<core::Obstacle> obstacles;  ///< including those of an occupancy grid
  planner::RobotOptions robot;
  std::vector<Episode> episodes;  ///< at least one; `start` + `goal` is a single episode
  double goal_tolerance_m = 0.3;
  double initial_speed_mps = 0.0;
  planner::PlannerOptions planner;  ///< delta, algorithm, deadline, risk model, ...
  /// `risk_budget`: one promise per drive (navigation::RiskBudget), in (0, 1); 0 (absent): a
  /// delta per plan.
  double risk_budget = 0.0;
  /// `budget_pace`: navigation::NavigationLoopOptions::budget_pace, in (0, 100] (100 when absent:
  /// each plan may take all that is left of the budget).
  double budget_pace = navigation::RiskBudget::kDefaultPace;
  /// `budget_plan_delta`: navigation::NavigationLoopOptions::budget_plan_delta, 0 or in (0, 1) (its
  /// default when absent).
  double budget_plan_delta = navigation::RiskBudget::kDefaultPlanDelta;
  /// `controller: {name: N, <parameter>: value, ...}`: who drives the closed loop (the planner
  /// when absent; docs/controllers.md).
  navigation::ControllerSettings controller;
  /// `tracker: {noise: M, dropout: P, latency_ms: L, range: M, ghosts: R}`: the people tracker
  /// between the crowd and the closed loop (absent: the perfect tracker).
  TrackerOptions tracker;
  std::string predictor = "cv";
  std::string model_set;  ///< empty: the crowd's scene (its split) for recorded, all5 otherwise
  CrowdSource crowd;
};

/// Reads and validates a scenario file. Throws covnav::Error naming file, line and key for:
/// a missing or unknown key, a wrong type or non-finite number, an unsupported version, bounds
/// that are empty, a start or goal outside the map or inside an obstacle, delta outside (0, 1),
/// an unreadable occupancy grid, or an unknown predictor (when `known_predictors` is not empty).
Scenario loadScenario(const std::string& path,
                      const std::vector<std::string>& known_predictors = {});

/// The same from text; `name` stands for the file in messages, relative paths (an occupancy
/// grid) are resolved against `base_dir`.
Scenario parseScenario(const std::string& text, const std::string& name,
                       const std::string& base_dir,
                       const std::vector<std::string>& known_predictors = {});

/// The scenario as YAML v1 that parseScenario() reads back to the same values (start and goal as
/// an `episodes:` list; the goal tolerance and initial speed are not written: defaults on
/// reading). Each line of `comment` becomes a leading `#` comment line.
std::string scenarioToYaml(const Scenario& scenario, const std::string& comment = "");

/// The robot's state at the start of `episode` (an index into scenario.episodes) at time t_s:
/// the episode's start point and heading, its own initial speed when it sets one, else the
/// scenario's, along the heading. Throws covnav::Error for an index out of range. The one start
/// state of the closed loop and of plan-once.
planner::RobotState episodeStartState(const Scenario& scenario, std::size_t episode, double t_s);

/// The model set a scenario uses by default: the scene's own split for a recorded ETH/UCY file
/// (its models were trained without that scene; all5 never predicts a test scene), all5 for a
/// synthetic crowd.
std::string defaultModelSet(const Scenario& scenario);

/// The protocol's rule for an evaluation (docs/scenarios.md, "Model sets"): empty when
/// `model_set` ("" = the scenario's default) may predict the scenario's crowd, else why not. A
/// recorded scene of a split is predicted with that split's models only (trained without it);
/// all5, or another split's models, saw it in training. Synthetic crowds take any set.
std::string modelSetProblem(const Scenario& scenario, const std::string& model_set = "");

/// The real time step of an ETH/UCY file by the documented rule: 0.6667 s for biwi_eth, else
/// 0.4 s.
double recordedStepSeconds(const std::string& file);

/// Loads an occupancy grid in the ROS map_server format (a YAML file naming a PGM image, with
/// resolution, origin, negate, occupied_thresh) and returns its occupied cells as boxes, each
/// row's runs of occupied cells merged into one box. Throws covnav::Error naming the file.
std::vector<core::Obstacle> loadOccupancyGrid(const std::string& yaml_path);

}  // namespace covnav::scenarios
