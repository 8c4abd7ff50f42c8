#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "covnav/planner/plan_types.h"
#include "covnav/scenarios/closed_loop/runner.h"
#include "covnav/scenarios/scenario.h"

namespace covnav::scenarios {

/// The planner budget of `covnav run` and `covnav demo` (EvaluationOptions::planner): 600 planner
/// iterations per plan (deterministic), 10 Ceres iterations of the refinement, timings in thread
/// CPU time; the other fields are planner::PlannerOptions' own defaults.
planner::PlannerOptions evaluationPlannerDefaults();

/// The fields of a run's planner budget (EvaluationOptions::planner) set on one plan's options:
/// iterations, deadline_ms, cpu_time_budget, refine and refine_iterations.
void applyEvaluationBudget(const planner::PlannerOptions& budget, planner::PlannerOptions* plan);

/// Empty when `name` may be EvaluationOptions::risk_temporal (empty, or a temporal model that
/// planner::CrowdRiskOptions::parseTemporal() knows), else what is wrong.
std::string riskTemporalProblem(const std::string& name);

/// Configuration of runEvaluation() (`covnav run`): which scenarios, predictors, risk models and
/// deltas, how many episodes, which shard.
struct EvaluationOptions {
  std::vector<std::string> scenario_files;
  /// Loop predictor names (loopPredictorNames()); empty = each scenario's own predictor.
  std::vector<std::string> predictors;
  /// "chance" and/or "margin:M"; a margin model, and the `none` predictor, ignore delta and run
  /// once per episode (delta recorded as null).
  std::vector<std::string> risk_models = {"chance"};
  std::vector<double> deltas = {0.05};
  /// One promise per drive (navigation::RiskBudget): each budget in (0, 1) is a run of every
  /// chance-model task with that budget for the whole drive instead of a delta per plan (the
  /// episodes' delta is the budget, their risk model "... per-drive"). Empty: the scenario's own
  /// risk_budget where it sets one, else none.
  std::vector<double> risk_budgets;
  /// The budget's allocation pace (navigation::NavigationLoopOptions::budget_pace) of every
  /// per-drive task, in (0, 100]; 0 = each scenario's own (`budget_pace`, 100 when absent).
  double budget_pace = 0.0;
  /// The whole plan's delta under a budget (navigation::NavigationLoopOptions::budget_plan_delta)
  /// of every per-drive task: 0 (off) or in (0, 1); negative = each scenario's own
  /// (`budget_plan_delta`).
  double budget_plan_delta = -1.0;
  /// Seconds of the recording an online-adaptive predictor watches before each drive
  /// (ClosedLoopOptions::watch_s), in [0, 600]; 0: none.
  double watch_s = 0.0;
  /// Online-adaptive predictors learn each step once its time has passed
  /// (ClosedLoopOptions::reveal_each_step).
  bool reveal_each_step = false;
  /// Who drives (navigation::controllerInfos()): "planner" runs the risk models, deltas and
  /// budgets above; a controller runs once per predictor and episode (no risk model, no delta),
  /// with the scenario's controller parameters when it names the same controller. Empty = each
  /// scenario's own (the planner when it names none).
  std::vector<std::string> controllers;
  /// How a chance constraint adds up over time, "any" or "shared-draw" (planner::TemporalModel);
  /// empty = each scenario's own. Recorded in the episodes' risk_model ("chance shared-draw").
  std::string risk_temporal;
  std::size_t episodes = 0;  ///< the first N of each scenario's episodes; 0 = all
  /// Given: only the episodes of these indices (0-based, within the first `episodes`) of each
  /// scenario that has them. An episode keeps its index and so its random streams
  /// (episodeSeed()): run alone, it drives as it did in the full run. Empty: every episode.
  std::vector<std::size_t> only_episodes;
  std::size_t shard_index = 0, shard_count = 1;  ///< this process runs tasks i % count == index
  std::string data_root, models_dir;
  std::string out_dir = "out/closed_loop";
  PedestrianMotion motion = PedestrianMotion::kReplay;
  /// Given: the people tracker of every episode, instead of each scenario's own `tracker`.
  std::optional<TrackerOptions> tracker;
  /// The planner budget of every plan (evaluationPlannerDefaults()): its iterations (> 0, an
  /// iteration budget, deterministic) or, when iterations is 0, deadline_ms of the planning
  /// thread's CPU time, and refine, refine_iterations and cpu_time_budget replace each scenario's
  /// own (applyEvaluationBudget()). The rest of every plan's options is the scenario file's, with
  /// the task's risk model and delta (the sweep above) and risk_temporal.
  planner::PlannerOptions planner = evaluationPlannerDefaults();
  std::uint32_t seed = 1;
  /// HTML replays: the first episode of each (scenario, predictor, risk model, delta) this shard
  /// runs, and every collision. 0 disables them.
  bool replays = true;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The scenarios of a run (loadScenario() with the loop's predictor names), checked together
/// before any work: two files of one `name` are refused (a run keys its runners and episodes by
/// name: the second file's episodes never ran, the first's ran twice in their place), and with
/// options.data_root set every episode of a recorded crowd must start inside its recording
/// (checkEpisodeTimes()). Throws covnav::Error naming the files.
std::vector<Scenario> loadEvaluationScenarios(const EvaluationOptions& options);

/// A scenario file's identity in episode records and run manifests: "fnv1a64:" and the FNV-1a
/// hash of its bytes in hex. Throws covnav::Error when the file cannot be read.
std::string scenarioFileId(const std::string& path);

/// The identity of this covnav build: the FNV-1a hash of the running executable and of every
/// covnav library it has loaded, in hex (computed once per process).
std::string buildIdentity();

/// An exclusive lock on shard `index`/`count` of a results folder (flock on
/// OUT/.lock_<index>of<count>, released when it is destroyed or the process ends): a second run
/// of that shard into that folder, concurrent with this one, fails at once instead of running
/// and writing every task twice. Creates the folder. Throws covnav::Error naming the folder.
class ShardLock final {
 public:
  ShardLock(const std::string& out_dir, std::size_t index, std::size_t count);
  ~ShardLock();
  ShardLock(const ShardLock&) = delete;
  ShardLock& operator=(const ShardLock&) = delete;

 private:
  int fd_ = -1;
};

/// The settings of a run that its episodes' keys do not show (the covnav build, the planner
/// budget and refinement, the seed, the models and data folders), as JSON: what must match for
/// two runs' episodes to be merged or resumed.
std::string runManifestJson(const EvaluationOptions& options);

/// The options as one JSON object (every field; the planner's those of its budget,
/// applyEvaluationBudget()), for the processes of a run with several jobs
/// (runShard()); evaluationOptionsFromJson() reads it back to the same options.
std::string evaluationOptionsToJson(const EvaluationOptions& options);
/// The options evaluationOptionsToJson() wrote. Throws covnav::Error on malformed JSON or a
/// missing or mistyped field, naming it.
EvaluationOptions evaluationOptionsFromJson(const std::string& text);

/// The first run into a results folder writes OUT/run_manifest.json (runManifestJson()); every
/// later one (a resume, another shard) must match it: otherwise throws covnav::Error naming each
/// setting that differs (old episodes would mix with new ones silently). A folder of episodes
/// from before manifests were written gets one.
void checkRunManifest(const EvaluationOptions& options);

/// One episode to run.
struct EvaluationTask {
  std::size_t scenario = 0;  ///< index into the loaded scenarios
  std::string predictor;
  std::string risk_model;
  double delta = std::numeric_limits<double>::quiet_NaN();  ///< NaN: runs without a delta
  std::size_t episode = 0;
  bool per_drive = false;  ///< delta is the drive's risk budget (EvaluationOptions::risk_budgets)
  std::string controller = "planner";
};

/// The whole task list in its fixed order (scenario, controller, predictor, risk model, delta
/// then budget, episode), the
/// same in every shard; shardTasks() then keeps every shard_count-th one.
std::vector<EvaluationTask> evaluationTasks(const EvaluationOptions& options,
                                            const std::vector<Scenario>& scenarios);
std::vector<EvaluationTask> shardTasks(const std::vector<EvaluationTask>& tasks,
                                       std::size_t shard_index, std::size_t shard_count);

/// The runner options of one task: the scenario's own (closedLoopOptionsFor) with the task's
/// predictor, risk model and delta, and the evaluation's folders, planner budget (thread CPU
/// time), refinement, pedestrian motion, seed and record_trace = options.replays.
ClosedLoopOptions taskLoopOptions(const EvaluationOptions& options, const Scenario& scenario,
                                  const EvaluationTask& task);

/// The episodes file of a shard: OUT/episodes_<index>of<count>.jsonl.
std::string episodesFileName(std::size_t shard_index, std::size_t shard_count);

/// Progress after each episode: done and total in this shard, the finished result.
using EvaluationProgress =
    std::function<void(std::size_t done, std::size_t total, const EpisodeResult& result)>;

/// Runs this shard's tasks one after another (one runner per scenario and method, reused over its
/// episodes), appending each result as one line to its episodes file as soon as it is done;
/// tasks already in that file (a run that was stopped) are skipped. Writes replays under
/// OUT/replays/. Returns this shard's results, including those found in the file. Throws
/// covnav::Error on invalid options or a scenario, model or data file that cannot be read.
std::vector<EpisodeResult> runEvaluation(const EvaluationOptions& options,
                                         const EvaluationProgress& progress = {});

/// What writeReport() wrote (empty where nothing was written).
struct ReportFiles {
  std::string markdown, json, plot, margin_plot, index;
  std::size_t episodes = 0, rows = 0;
};

/// The report of one or more results folders (the shards of `covnav run`, merged):
/// OUT/report.md (the tables), the JSON (json_path, default OUT/results.json),
/// OUT/realized_vs_promised.svg, OUT/margin_sweep.svg (when margin rows exist) and OUT/index.html
/// linking every replay found in the folders' replays/ subfolders. Throws covnav::Error on a
/// missing folder, a malformed or impossible episode line, folders without any episode ("no
/// episodes"), and folders whose run manifests (checkRunManifest()) differ: episodes of other
/// builds or settings are not merged into one row.
ReportFiles writeReport(const std::vector<std::string>& folders, const std::string& out_dir,
                        const std::string& json_path = "");

}  // namespace covnav::scenarios
