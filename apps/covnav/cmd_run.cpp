// `covnav run`, `covnav report`, `covnav scenarios generate`: the closed loop through crowds
// (scenarios/closed_loop/). Flags in, one library call out (--jobs: sc::runShard starts the
// job processes, each `covnav run-job` with its options as JSON).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/navigation/controller.h"
#include "covnav/prediction/folders.h"
#include "covnav/scenarios/closed_loop/episode_set.h"
#include "covnav/scenarios/closed_loop/evaluation.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/closed_loop/parallel_run.h"
#include "covnav/scenarios/closed_loop/results.h"

namespace covnav::apps {

namespace {

namespace fs = std::filesystem;
namespace sc = covnav::scenarios;

struct RunArgs {
  /// The run: most flags write into it directly; completeRunOptions() adds the rest.
  sc::EvaluationOptions options;
  std::vector<std::string> deltas_text, budgets_text;  ///< --delta, --risk-budget as typed
  std::string shard = "0/1";
  int jobs = 1;
  std::string data, models, json, motion = "replay";
  bool deadline_given = false;  ///< --cpu-deadline-ms (in options.planner.deadline_ms)
  bool no_refine = false, no_replays = false, no_progress = false;
  sc::TrackerOptions tracker;  ///< --tracker-*: replaces the scenarios' own when tracker_given
  bool tracker_given = false;
};

/// The --tracker-* flags and the fields they set.
const std::pair<const char*, double sc::TrackerOptions::*> kTrackerFlags[] = {
    {"--tracker-noise", &sc::TrackerOptions::noise_m},
    {"--tracker-dropout", &sc::TrackerOptions::dropout},
    {"--tracker-latency-ms", &sc::TrackerOptions::latency_ms},
    {"--tracker-range", &sc::TrackerOptions::range_m},
    {"--tracker-ghosts", &sc::TrackerOptions::ghosts_per_s},
    {"--tracker-inflate", &sc::TrackerOptions::inflate_m}};

constexpr std::size_t kMaxShards = 100000;

/// The hidden subcommand a job process of `covnav run --jobs` runs (sc::ShardRunOptions).
constexpr const char* kJobCommand = "run-job";

std::pair<std::size_t, std::size_t> parseShard(const std::string& s) {
  const auto slash = s.find('/');
  std::int64_t i = 0, n = 0;
  if (slash == std::string::npos ||
      !core::parseInteger(std::string_view(s).substr(0, slash), 0, kMaxShards - 1, &i).empty() ||
      !core::parseInteger(std::string_view(s).substr(slash + 1), 1, kMaxShards, &n).empty() ||
      i >= n)
    throw UsageError("--shard expects I/N with 0 <= I < N <= 100000, got " + core::quoteToken(s));
  return {static_cast<std::size_t>(i), static_cast<std::size_t>(n)};
}

std::string formatSeconds(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

/// Completes a.options from the flags that do not write into it, and checks it (UsageError).
void completeRunOptions(RunArgs& a) {
  sc::EvaluationOptions& o = a.options;
  if (const auto problem = sc::loopPredictorsProblem(o.predictors); !problem.empty())
    throw UsageError(problem);
  for (const auto& c : o.controllers)
    if (const auto problem = navigation::validateController({c, {}}); !problem.empty())
      throw UsageError("--controller: " + problem);
  if (const auto problem = sc::riskTemporalProblem(o.risk_temporal); !problem.empty())
    throw UsageError("--risk-temporal: " + problem);
  if (!a.deltas_text.empty()) {
    o.deltas.clear();
    for (const auto& d : a.deltas_text) {  // checked by deltaRange() when parsed
      double v = NAN;
      if (const auto problem = core::parseFiniteNumber(d, &v); !problem.empty())
        throw UsageError("--delta: " + problem);
      o.deltas.push_back(v);
    }
  }
  if (!a.budgets_text.empty()) {
    // A budget per drive replaces the default delta per plan unless --delta is given too.
    if (a.deltas_text.empty()) o.deltas.clear();
    for (const auto& d : a.budgets_text) {  // checked by deltaRange() when parsed
      double v = NAN;
      if (const auto problem = core::parseFiniteNumber(d, &v); !problem.empty())
        throw UsageError("--risk-budget: " + problem);
      o.risk_budgets.push_back(v);
    }
  }
  std::tie(o.shard_index, o.shard_count) = parseShard(a.shard);
  // --jobs J runs sub-shards of N J: their count must be a shard count too.
  if (o.shard_count * static_cast<std::size_t>(a.jobs) > kMaxShards)
    throw UsageError("--shard " + a.shard + " with --jobs " + std::to_string(a.jobs) +
                     " makes sub-shards of " +
                     std::to_string(o.shard_count * static_cast<std::size_t>(a.jobs)) +
                     ", more than " + std::to_string(kMaxShards) + "; use fewer shards or jobs");
  o.models_dir = prediction::resolveModelsDir(a.models);
  o.data_root = prediction::findDataRoot(a.data);
  try {
    o.motion = sc::parsePedestrianMotion(a.motion);
  } catch (const Error& e) {
    throw UsageError(std::string("--motion: ") + e.what());
  }
  if (a.deadline_given) o.planner.iterations = 0;  // the deadline instead of the budget
  o.planner.refine = !a.no_refine;
  o.replays = !a.no_replays;
  if (a.tracker_given) {
    if (const std::string problem = a.tracker.validate(); !problem.empty())
      throw UsageError("--tracker-*: " + problem);
    o.tracker = a.tracker;
  }
  const std::string problem = o.validate();
  if (!problem.empty()) throw UsageError(problem);
}

/// Prints a finished shard (`shard` as typed): its internal errors on stderr, then its table;
/// returns how many of its episodes ended in an internal error.
std::size_t printShard(const std::string& shard, const std::string& out_dir,
                       const sc::ShardRunReport& r) {
  std::size_t errors = 0;
  for (const auto& e : r.episodes)
    if (e.status == sc::EpisodeStatus::kError) {
      if (errors++ == 0)
        std::cerr << "covnav run: " << e.scenario << " episode " << e.episode
                  << " ended in an internal error: " << e.message << "\n";
    }
  if (errors > 0)
    std::cerr << "covnav run: " << errors
              << " episode(s) ended in an internal error; their rows are marked ERROR\n";
  std::cout << "covnav run: shard " << shard << ": " << r.episodes.size() << " episodes in "
            << out_dir << " (" << formatSeconds(r.wall_s) << " wall this call)\n"
            << sc::resultsMarkdown(r.rows) << "wrote " << r.json_path << "\n";
  return errors;
}

int runRun(RunArgs& a) {
  requireWritableFile("--json", a.json);
  requireWritableFolder("--out", a.options.out_dir);
  completeRunOptions(a);
  const sc::EvaluationOptions& o = a.options;
  if (o.data_root.empty())
    for (const auto& f : o.scenario_files) {
      const auto s = sc::loadScenario(f, sc::loopPredictorNames());
      if (s.crowd.kind == sc::CrowdSource::Kind::kRecorded)
        (void)replayDataRootFromFlag(a.data, f, s.crowd.file);  // throws, naming the folder tried
    }
  sc::ShardRunOptions run;
  run.evaluation = o;
  run.jobs = a.jobs;
  run.child_args = {"covnav", kJobCommand};
  run.json_path = a.json;
  if (!a.no_progress) run.progress_label = "covnav run " + a.shard;
  // An episode that ended in an internal error is no result: everything is written, and the run
  // exits 1 so that a script does not take the shard for a finished one.
  return printShard(a.shard, o.out_dir, sc::runShard(run)) > 0 ? 1 : 0;
}

/// A job of `covnav run --jobs`: its sub-shard's options as JSON (sc::ShardRunOptions).
int runJob(const std::string& options_json) {
  sc::ShardRunOptions run;
  run.evaluation = sc::evaluationOptionsFromJson(options_json);
  const sc::EvaluationOptions& o = run.evaluation;
  // A job's internal errors are in its episodes: the parent reports them after the merge (a job
  // that exits non-zero is one that failed to run).
  printShard(std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count), o.out_dir,
             sc::runShard(run));
  return 0;
}

struct ReportArgs {
  std::vector<std::string> folders;
  std::string out, json;
};

int runReport(const ReportArgs& a) {
  const std::string out = a.out.empty() ? a.folders.front() : a.out;
  const sc::ReportFiles f = sc::writeReport(a.folders, out, a.json);
  std::ifstream md(f.markdown);
  std::cout << md.rdbuf() << "\ncovnav report: " << f.episodes << " episodes, " << f.rows
            << " rows; wrote " << f.markdown << ", " << f.json << ", " << f.plot
            << (f.margin_plot.empty() ? "" : ", " + f.margin_plot) << ", " << f.index << "\n";
  return 0;
}

struct GenerateArgs {
  std::vector<std::string> templates;
  std::string out = "scenarios/data/closed_loop", data;
  std::string protocol = "crossing", part = "evaluation";
  sc::EpisodeSetOptions options;
};

int runGenerate(GenerateArgs a) {
  if (a.part != "evaluation" && a.part != "development")
    throw UsageError("--part expects evaluation or development, got " + core::quoteToken(a.part));
  if (a.protocol != "crossing" && a.protocol != "replace")
    throw UsageError("--protocol expects crossing or replace, got " + core::quoteToken(a.protocol));
  a.options.protocol = sc::parseEpisodeProtocol(a.protocol);
  a.options.development = a.part == "development";
  const std::string problem = a.options.validate();
  if (!problem.empty()) throw UsageError(problem);
  // Every output name first: two templates of one file name would write one file, the second
  // replacing the first.
  const bool replace = a.options.protocol == sc::EpisodeProtocol::kReplace;
  auto outputOf = [&](const std::string& t) {
    // eth.yaml -> eth.yaml (crossing), eth_replace.yaml; "_dev" for a development set.
    return (fs::path(a.out) / (fs::path(t).stem().string() + (replace ? "_replace" : "") +
                               (a.options.development ? "_dev" : "") + ".yaml"))
        .string();
  };
  std::map<std::string, std::string> template_of;
  for (const auto& t : a.templates) {
    const auto [it, fresh] = template_of.emplace(outputOf(t), t);
    if (!fresh)
      throw UsageError("templates " + it->second + " and " + t + " would both be written to " +
                       it->first + "; generate them into different --out folders");
  }
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw covnav::Error("cannot create " + a.out + ": " + ec.message());
  for (const auto& t : a.templates) {
    const sc::Scenario base = sc::loadScenario(t, sc::loopPredictorNames());
    std::string data_root;
    if (base.crowd.kind == sc::CrowdSource::Kind::kRecorded) {
      data_root = replayDataRootFromFlag(a.data, t, base.crowd.file);
    }
    const sc::EpisodeSet set = sc::generateEpisodeSet(base, data_root, a.options);
    const std::string path = outputOf(t);
    const std::string comment =
        set.scenario.name + ": closed-loop episode set generated from " +
        fs::path(t).filename().string() + " by\n  covnav scenarios generate " +
        fs::path(t).filename().string() + (replace ? " --protocol replace" : "") +
        (a.options.development ? " --part development" : "") + " --episodes " +
        std::to_string(a.options.episodes) + " --seed " + std::to_string(a.options.seed) + "\n" +
        set.summary + "Do not edit by hand: regenerate (docs/closed_loop.md).";
    core::writeFileAtomic(path, sc::scenarioToYaml(set.scenario, comment));
    sc::loadScenario(path, sc::loopPredictorNames());  // what was written reads back
    std::cout << "covnav scenarios generate: " << path << ": " << set.scenario.episodes.size()
              << " episodes, " << set.scenario.obstacles.size() << " obstacles ("
              << set.obstacle_cells << " never-entered cells), " << set.attempts
              << " candidates drawn\n";
  }
  return 0;
}

/// The options of `covnav run` whose use depends on others, checked after parsing.
struct RunFlags {
  const CLI::Option *iterations, *refine_iterations, *deadline, *risk_model, *delta, *budget,
      *temporal;
  std::vector<CLI::Option*> tracker;
};

/// Notes which flags were given in `a` and refuses those without the option they need.
void checkRunFlags(const RunFlags& f, RunArgs& a) {
  for (const CLI::Option* o : f.tracker) a.tracker_given |= o->count() > 0;
  a.deadline_given = f.deadline->count() > 0;
  // With only controllers (no planner) the planner's options do nothing.
  const auto& controllers = a.options.controllers;
  const bool planner = controllers.empty() || std::find(controllers.begin(), controllers.end(),
                                                        "planner") != controllers.end();
  for (const CLI::Option* o : {f.risk_model, f.delta, f.budget, f.temporal})
    requireCombination(o, planner, "the planner (--controller planner)");
  requireCombination(f.iterations, f.deadline->count() == 0,
                     "an iteration budget (not with --cpu-deadline-ms)");
  requireCombination(f.refine_iterations, f.deadline->count() == 0 && !a.no_refine,
                     "the refinement under an iteration budget (not with "
                     "--cpu-deadline-ms or --no-refine)");
}

/// The --tracker-* flags (kTrackerFlags), writing into *tracker; returns their options.
std::vector<CLI::Option*> addTrackerFlags(CLI::App* app, sc::TrackerOptions* tracker) {
  const char* tracker_help[] = {
      "tracker: position noise sigma, m (white plus a slowly varying bias; default 0)",
      "tracker: probability a detection is missed per frame, in [0, 1) (default 0)",
      "tracker: its output reaches the loop this late, ms (default 0)",
      "tracker: people farther from the robot are not seen, m (0, the default: all)",
      "tracker: short false tracks near the robot per second (default 0)",
      "the robot inflates every predicted covariance by a tracker noise of this sigma, m "
      "(default 0)"};
  const double tracker_max[] = {sc::TrackerOptions::kMaxNoiseM,     1.0,
                                sc::TrackerOptions::kMaxLatencyMs,  sc::TrackerOptions::kMaxRangeM,
                                sc::TrackerOptions::kMaxGhostsPerS, sc::TrackerOptions::kMaxNoiseM};
  std::vector<CLI::Option*> tracker_options;
  for (std::size_t i = 0; i < std::size(kTrackerFlags); ++i)
    tracker_options.push_back(
        app->add_option(kTrackerFlags[i].first, tracker->*kTrackerFlags[i].second, tracker_help[i])
            ->transform(numberIn(0.0, tracker_max[i])));
  return tracker_options;
}

/// `covnav run-job JSON`, the job processes of `covnav run --jobs` (sc::runShard): hidden from
/// --help, not for typing.
void addRunJobCommand(CLI::App& root, CommandList& commands) {
  auto job = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand(kJobCommand, "one job of covnav run --jobs");
  app->group("");
  app->add_option("options", *job, "the job's run options as JSON")->required();
  commands.push_back({app, [job] { return runJob(*job); }});
}

}  // namespace

/// `covnav run`'s settings of the budget per drive (pace, plan delta) and of the watch before a
/// drive.
void addBudgetAndWatchOptions(CLI::App* app, RunArgs* a) {
  app->add_option("--budget-pace", a->options.budget_pace,
                  "with --risk-budget: the share of what is left each plan may take, pace x its "
                  "horizon over the least remaining drive, in (0, 100] (default: the scenario's, "
                  "else 100: all that is left; docs/planner.md)")
      ->check(CLI::Range(1e-9, 100.0));
  app->add_option("--budget-plan-delta", a->options.budget_plan_delta,
                  "with --risk-budget: each plan's executed part (one replanning period) is held "
                  "to the cycle's allocation and its whole horizon to this delta (or the "
                  "allocation, if larger); 0: the whole plan within the allocation, as before "
                  "session 19; in [0, 1) (default: the scenario's, else 0.3; docs/planner.md)")
      ->check(CLI::Range(0.0, 0.999999));
  app->add_option("--watch", a->options.watch_s,
                  "seconds of the recording an online-adaptive predictor (covnet_igsm, ...) "
                  "watches before each drive, learning from the outcomes observed by its start; "
                  "its rows are named '... watch Ss' (default 0: none; docs/closed_loop.md)")
      ->check(CLI::Range(0.0, 600.0));
  app->add_flag("--reveal-each-step", a->options.reveal_each_step,
                "an online-adaptive predictor also learns each step of its earlier predictions "
                "once the step's time has passed, not only whole predictions once their horizon "
                "has; its rows are named '... each-step' (docs/closed_loop.md)");
}

void addRunCommand(CLI::App& root, CommandList& commands) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* app = root.add_subcommand(
      "run",
      "Closed loop: the robot drives every episode of each scenario, replanning every 0.4 s with "
      "each predictor; appends one JSON line per episode to OUT/episodes_<I>of<N>.jsonl");
  app->add_option("scenarios", a->options.scenario_files, "scenario YAML files with episodes")
      ->required();
  app->add_option("--predictor", a->options.predictors,
                  "predictor(s): registered ones, oracle, none (default: the scenario's)");
  CLI::Option* risk_model = app->add_option(
      "--risk-model", a->options.risk_models,
      "chance (default), margin:M (m) and/or set:A (each agent's set at miscoverage "
      "A per grid instant; a <base>_conf predictor is built at A); margin, set and "
      "none ignore --delta");
  CLI::Option* delta =
      app->add_option("--delta", a->deltas_text, "risk bound(s) in (0, 1) (default 0.05)")
          ->transform(deltaRange());
  CLI::Option* budget =
      app->add_option(
             "--risk-budget", a->budgets_text,
             "risk budget(s) in (0, 1) of each whole drive, allocated over its cycles (one "
             "promise per drive, docs/planner.md); replaces the default --delta unless "
             "--delta is given too")
          ->transform(deltaRange());
  addBudgetAndWatchOptions(app, a.get());
  app->add_option("--controller", a->options.controllers,
                  "who drives: planner (the risk-aware planner) and/or the controllers of `covnav "
                  "controllers` (orca, mpc, dwa, ...; no risk model, no delta); default: the "
                  "scenario's");
  CLI::Option* temporal = app->add_option(
      "--risk-temporal", a->options.risk_temporal,
      "how a chance constraint adds up over time: any (Boole, every correlation) or "
      "shared-draw (the chain bound under one persistent error per pedestrian); "
      "default: the scenario's");
  app->add_option("--episodes", a->options.episodes,
                  "the first N episodes of each scenario (0 = all)")
      ->transform(integerIn(0, 1000000));
  app->add_option("--episode", a->options.only_episodes,
                  "only episode K (0-based) of each scenario, repeatable; it keeps its random "
                  "streams, so it drives as it did in the full run (to replay a committed drive)")
      ->transform(integerIn(0, 1000000));
  app->add_option("--shard", a->shard, "run shard I of N (I/N, tasks i with i % N == I)");
  app->add_option("--jobs", a->jobs, "separate processes for this shard (default 1)")
      ->transform(integerIn(1, 64));
  addDataFlag(app, &a->data);
  addModelsFlag(app, &a->models);
  addOutFlag(app, &a->options.out_dir, "results folder (default out/closed_loop)");
  addJsonFlag(app, &a->json, "summary JSON (default OUT/results_<I>of<N>.json)");
  app->add_option("--motion", a->motion, "pedestrians: replay (default), reactive, sampled");
  CLI::Option* iterations =
      app->add_option("--iterations", a->options.planner.iterations,
                      "planner iteration budget per plan (deterministic; default 600)")
          ->transform(integerIn(1, 100000000));
  CLI::Option* refine_iterations =
      app->add_option("--refine-iterations", a->options.planner.refine_iterations,
                      "Ceres iterations of the refinement with --iterations (default 10)")
          ->transform(integerIn(1, 10000));
  CLI::Option* deadline =
      app->add_option("--cpu-deadline-ms", a->options.planner.deadline_ms,
                      "plan under a thread-CPU-time deadline instead of the iteration budget")
          ->transform(numberIn(0.001, 60000.0));
  app->add_option("--seed", a->options.seed, "seed of the per-episode random streams (default 1)")
      ->transform(seedRange());
  const std::vector<CLI::Option*> tracker_options = addTrackerFlags(app, &a->tracker);
  app->add_flag("--no-refine", a->no_refine, "skip the Ceres refinement");
  app->add_flag("--no-replays", a->no_replays, "write no HTML replays");
  app->add_flag("--no-progress", a->no_progress, "no progress bar");
  app->footer(kPredictorsFooter);
  const RunFlags flags{iterations, refine_iterations, deadline,       risk_model, delta,
                       budget,     temporal,          tracker_options};
  commands.push_back({app, [a, flags] {
                        checkRunFlags(flags, *a);
                        return runRun(*a);
                      }});
  addRunJobCommand(root, commands);
}

void addReportCommand(CLI::App& root, CommandList& commands) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* app = root.add_subcommand(
      "report",
      "Merge the episodes of `covnav run` folders (shards) into tables, JSON, plots, replay index");
  app->add_option("folders", a->folders, "results folders of covnav run")->required();
  addOutFlag(app, &a->out, "report folder (default: the first folder)");
  addJsonFlag(app, &a->json, "results JSON (default OUT/results.json)");
  commands.push_back({app, [a] {
                        requireWritableFile("--json", a->json);
                        requireWritableFolder("--out", a->out);
                        return runReport(*a);
                      }});
}

void addScenariosCommand(CLI::App& root, CommandList& commands) {
  auto a = std::make_shared<GenerateArgs>();
  CLI::App* group = root.add_subcommand("scenarios", "Scenario files");
  group->require_subcommand(1);
  CLI::App* app = group->add_subcommand(
      "generate",
      "Closed-loop episode sets from template scenarios: start/goal/time episodes crossing the "
      "pedestrian flows (or replacing recorded pedestrians), obstacles from the never-entered "
      "cells");
  app->add_option("templates", a->templates, "template scenario files (scenarios/data/*.yaml)")
      ->required();
  addOutFlag(app, &a->out, "output folder (default scenarios/data/closed_loop)");
  addDataFlag(app, &a->data);
  app->add_option("--episodes", a->options.episodes, "episodes per scenario (default 120)")
      ->transform(integerIn(1, 100000));
  app->add_option("--seed", a->options.seed, "seed (default 1)")->transform(seedRange());
  app->add_option("--protocol", a->protocol,
                  "crossing (default: cross the local flow) or replace (the robot replaces a "
                  "recorded pedestrian: their first and last positions and first time; written "
                  "to <template>_replace.yaml)");
  app->add_option("--part", a->part,
                  "evaluation (default) or development: the tuning set, named *_dev (crossing: "
                  "use another --seed; replace: the pedestrians after the evaluation set's)");
  app->add_option("--min-encounters", a->options.min_encounters,
                  "pedestrians met near the line (default 2)")
      ->transform(integerIn(0, 1000));
  app->add_option("--cell", a->options.cell_m, "obstacle cell size in m (default 0.5)")
      ->transform(numberIn(0.1, 5.0));
  commands.push_back({app, [a] {
                        requireWritableFolder("--out", a->out);
                        return runGenerate(*a);
                      }});
}

}  // namespace covnav::apps
