#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "covnav/planner/plan_types.h"
#include "covnav/scenarios/closed_loop/evaluation.h"
#include "covnav/scenarios/closed_loop/results.h"
#include "covnav/scenarios/closed_loop/runner.h"

namespace covnav::scenarios {

/// The most episodes one demo runs (the full sets are for `covnav run`).
inline constexpr std::size_t kMaxDemoEpisodes = 120;

/// Configuration of runDemo() (`covnav demo`): a few closed-loop episodes of one shipped episode
/// set with the recommended predictor, written as pictures and HTML replays.
struct DemoOptions {
  /// A shipped closed-loop episode set (demoSceneNames()): `crossing` or `plaza` (synthetic
  /// crowds, no dataset needed, all5 models) or a recorded ETH/UCY scene (`eth`, `hotel`, `univ`,
  /// `zara1`, `zara2`: the real crowd, predicted with that split's models).
  std::string scene = "crossing";
  std::string scenarios_dir;  ///< "" = prediction::resolveScenariosDir("")
  std::string models_dir;     ///< "" = prediction::resolveModelsDir("")
  std::string data_root;      ///< the ETH/UCY folder; recorded scenes only ("" = not found)
  std::string predictor = "recommended";  ///< a loop predictor (loopPredictorNames())
  std::size_t first_episode = 0;          ///< the episodes run: first_episode .. + episodes - 1
  std::size_t episodes = 3;
  /// Every plan's options over the scenario's (as EvaluationOptions::planner: the budget; an
  /// iteration budget, the same result on any machine), and planner.delta, every plan's bound on
  /// P(any collision over its horizon).
  planner::PlannerOptions planner = evaluationPlannerDefaults();
  std::uint32_t seed = 1;
  std::string out_dir = "out/demo";
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The scenes runDemo() knows, synthetic first.
std::vector<std::string> demoSceneNames();

/// What runDemo() ran and wrote.
struct DemoReport {
  std::string scenario_file;       ///< the episode set that was run
  std::string scenario;            ///< its name
  bool recorded = false;           ///< a recorded ETH/UCY crowd
  std::string predictor;           ///< as asked (e.g. `recommended`)
  std::string resolved_predictor;  ///< what it stands for (`recommended` -> covnet_gsm)
  std::string model_set;  ///< all5 for a synthetic crowd, the scene's split for a recorded one
  std::string models_dir;
  int max_observed = 0;  ///< the most pedestrians one cycle observed
  DemoOptions options;
  std::vector<EpisodeResult> episodes;             ///< without their traces
  ResultRow summary;                               ///< aggregateEpisodes() over the episodes
  std::vector<std::string> svg_files, html_files;  ///< one picture and one replay per episode
  std::string episodes_file, summary_file;         ///< OUT/episodes.jsonl, OUT/summary.json
  double wall_s = 0.0;                             ///< the whole run, wall clock
};

/// Progress after each episode: done, total and the finished episode.
using DemoProgress =
    std::function<void(std::size_t done, std::size_t total, const EpisodeResult& result)>;

/// The demo: loads the scene's shipped episode set (SCENARIOS/closed_loop/<scene>.yaml), runs
/// its episodes in closed loop with ClosedLoopRunner (replayed crowd, iteration budget,
/// latencies in thread CPU time) and writes, for each episode, writeEpisodeSvg() and
/// writeReplayHtml() as OUT/<scenario>_ep<i>.{svg,html}, then OUT/episodes.jsonl and
/// OUT/summary.json (resultsJson). A recorded scene is predicted with the models trained
/// without it (its split); the demo refuses to run all5 models, which saw the scene's test
/// part, on it. Throws covnav::Error on invalid options, an unknown scene, a missing scenario,
/// model or data file (a recorded scene without a data folder), or an unwritable OUT.
DemoReport runDemo(const DemoOptions& options, const DemoProgress& progress = {});

/// A plain-text summary of a demo for a terminal: one line per episode, then success,
/// collisions (realized) against the promised risk, clearance, per-cycle latency and the files.
std::string demoSummaryText(const DemoReport& report);

}  // namespace covnav::scenarios
