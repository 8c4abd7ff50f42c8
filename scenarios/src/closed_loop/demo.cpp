#include "covnav/scenarios/closed_loop/demo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/splits.h"
#include "covnav/scenarios/closed_loop/evaluation.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/closed_loop/replay.h"
#include "covnav/scenarios/plan_once.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string percent(double p) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(p < 0.1 ? 1 : 0) << 100.0 * p << " %";
  return os.str();
}

std::string number(double v, int precision) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

std::string latency(const LatencySummary& l) {
  return number(l.p50_ms, 1) + " / " + number(l.p95_ms, 1) + " / " + number(l.max_ms, 1) + " ms";
}

}  // namespace

std::vector<std::string> demoSceneNames() {
  std::vector<std::string> names = {"crossing", "plaza"};
  for (const auto& s : prediction::splitNames()) names.push_back(s);
  return names;
}

std::string DemoOptions::validate() const {
  std::ostringstream os;
  const auto scenes = demoSceneNames();
  if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) {
    os << "unknown demo scene '" << scene.substr(0, 40) << "' (known: " << joined(scenes) << ")";
  } else if (episodes < 1 || episodes > kMaxDemoEpisodes) {
    os << "the demo runs 1 to " << kMaxDemoEpisodes << " episodes, got " << episodes;
  } else if (const std::string problem = planner.validate(); !problem.empty()) {
    os << problem;
  } else if (planner.iterations < 1 || planner.iterations > 1000000) {
    // The demo's own rule: a quick run under an iteration budget.
    os << "planner iterations must be in [1, 1000000], got " << planner.iterations;
  } else if (out_dir.empty()) {
    os << "no output folder given";
  } else {
    const auto names = loopPredictorNames();
    if (std::find(names.begin(), names.end(), predictor) == names.end())
      os << "unknown predictor '" << predictor.substr(0, 40) << "' (known: " << joined(names)
         << ")";
  }
  return os.str();
}

namespace {

/// Resolves and loads the demo scene's episode set into r, and checks its model set (a recorded
/// scene takes its own split's models, a synthetic crowd all5) and episode range.
Scenario loadDemoScenario(const DemoOptions& o, DemoReport& r) {
  r.scenario_file = (fs::path(prediction::resolveScenariosDir(o.scenarios_dir)) / "closed_loop" /
                     (o.scene + ".yaml"))
                        .string();
  std::error_code ec;
  if (!fs::is_regular_file(r.scenario_file, ec))
    throw Error("demo: the episode set " + r.scenario_file +
                " does not exist; set the scenarios folder (or COVNAV_SCENARIOS) to covnav's "
                "scenarios/data (or an installed share/covnav/scenarios)");
  Scenario scenario = loadScenario(r.scenario_file, loopPredictorNames());
  r.scenario = scenario.name;
  r.recorded = scenario.crowd.kind == CrowdSource::Kind::kRecorded;
  // Deployment models (all5) for a synthetic crowd; for a recorded scene the models of its own
  // split, trained without it. all5 saw every scene's training part, the test scene's included:
  // never on a recorded scene, whatever the scenario file says.
  const std::string own_split = defaultModelSet(scenario);  // all5 unless the crowd is a split's
  r.model_set = scenario.model_set.empty() ? own_split : scenario.model_set;
  if (r.recorded && (r.model_set == "all5" || own_split == "all5" || r.model_set != own_split ||
                     own_split != o.scene))
    throw Error("demo: scene " + o.scene + " (" + r.scenario_file + ") replays " +
                scenario.crowd.file + " and asks for the " + r.model_set +
                " models; a recorded scene is predicted with the models of its own split "
                "(trained without it), never all5");
  if (!r.recorded && r.model_set != "all5")
    throw Error("demo: a synthetic crowd is predicted with the all5 models, not " + r.model_set +
                " (" + r.scenario_file + ")");
  if (o.first_episode + o.episodes > scenario.episodes.size())
    throw Error("demo: " + r.scenario_file + " has " + std::to_string(scenario.episodes.size()) +
                " episodes; episodes " + std::to_string(o.first_episode) + " .. " +
                std::to_string(o.first_episode + o.episodes - 1) + " do not all exist");
  return scenario;
}

/// The closed-loop options of the demo's one task (its predictor under the chance constraint,
/// replays recorded); sets r.models_dir.
ClosedLoopOptions demoLoopOptions(const DemoOptions& o, const Scenario& scenario, DemoReport& r) {
  EvaluationOptions eval;
  eval.scenario_files = {r.scenario_file};
  eval.models_dir = prediction::resolveModelsDir(o.models_dir);
  eval.data_root = r.recorded ? prediction::resolveDataRoot(o.data_root) : std::string();
  eval.planner = o.planner;
  eval.seed = o.seed;
  eval.replays = true;  // record the traces the pictures and replays are drawn from
  eval.out_dir = o.out_dir;
  r.models_dir = eval.models_dir;
  EvaluationTask task;
  task.predictor = o.predictor;
  task.risk_model = "chance";
  task.delta = o.planner.delta;
  ClosedLoopOptions loop = taskLoopOptions(eval, scenario, task);
  loop.model_set = r.model_set;
  return loop;
}

/// Runs the demo's episodes into r, writing each one's picture and replay; returns their JSON
/// lines.
std::string runDemoEpisodes(const DemoOptions& o, const Scenario& scenario,
                            const ClosedLoopRunner& runner, const DemoProgress& progress,
                            DemoReport& r) {
  std::ostringstream jsonl;
  for (std::size_t i = 0; i < o.episodes; ++i) {
    const std::size_t index = o.first_episode + i;
    EpisodeResult e = runner.run(index);
    const std::string stem =
        (fs::path(o.out_dir) / (scenario.name + "_ep" + std::to_string(index))).string();
    if (!e.trace.steps.empty()) {
      writeEpisodeSvg(stem + ".svg", scenario, e);
      writeReplayHtml(stem + ".html", scenario, e);
      r.svg_files.push_back(stem + ".svg");
      r.html_files.push_back(stem + ".html");
    }
    for (const auto& c : e.cycle_log) r.max_observed = std::max(r.max_observed, c.pedestrians);
    e.trace = {};
    jsonl << episodeToJson(e) << "\n";
    r.episodes.push_back(std::move(e));
    if (progress) progress(i + 1, o.episodes, r.episodes.back());
  }
  return jsonl.str();
}

}  // namespace

DemoReport runDemo(const DemoOptions& o, const DemoProgress& progress) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("demo: " + problem);
  const auto t0 = std::chrono::steady_clock::now();
  DemoReport r;
  r.options = o;
  r.predictor = o.predictor;
  r.resolved_predictor =
      o.predictor == "recommended" ? prediction::kRecommendedPredictor : o.predictor;
  const Scenario scenario = loadDemoScenario(o, r);
  const ClosedLoopRunner runner(scenario, demoLoopOptions(o, scenario, r));

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) throw Error("demo: cannot create the output folder " + o.out_dir + ": " + ec.message());
  const std::string jsonl = runDemoEpisodes(o, scenario, runner, progress, r);
  const std::vector<ResultRow> rows = aggregateEpisodes(r.episodes);
  if (rows.size() != 1)
    throw Error("demo: expected one result row for one scenario and predictor, got " +
                std::to_string(rows.size()));
  r.summary = rows.front();
  r.episodes_file = (fs::path(o.out_dir) / "episodes.jsonl").string();
  core::writeFileAtomic(r.episodes_file, jsonl);
  r.summary_file = (fs::path(o.out_dir) / "summary.json").string();
  core::writeFileAtomic(r.summary_file, resultsJson(rows) + "\n");
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string demoSummaryText(const DemoReport& r) {
  const ResultRow& s = r.summary;
  std::ostringstream os;
  os << "covnav demo: " << r.scenario << " (" << (r.recorded ? "recorded ETH/UCY" : "synthetic")
     << " crowd, up to " << r.max_observed << " pedestrians observed at once; " << r.scenario_file
     << ")\n"
     << "  predictor " << r.predictor
     << (r.resolved_predictor != r.predictor ? " = " + r.resolved_predictor : std::string())
     << ", models " << r.model_set << " (" << r.models_dir << "), delta " << r.options.planner.delta
     << " per plan, " << r.options.planner.iterations << " planner iterations per 0.4 s cycle\n\n";
  os << "  episode  status      time_s  min_clearance_m  promised_risk  (lower)  cycles  brk/esc\n";
  for (const auto& e : r.episodes) {
    char line[160];
    std::snprintf(line, sizeof line, "  %7zu  %-10s  %6s  %15s  %13s  %7s  %6d  %7d\n", e.episode,
                  episodeStatusName(e.status).c_str(), number(e.duration_s, 1).c_str(),
                  number(e.min_clearance_m, 2).c_str(), number(e.promised_risk, 4).c_str(),
                  number(e.promised_risk_estimate, 4).c_str(), e.cycles, e.fallback_cycles);
    os << line;
  }
  const auto n = s.episodes;
  os << "\n  success        " << s.successes << " / " << n << " (" << percent(s.success_rate)
     << ", 95 % CI " << percent(s.success_ci95[0]) << " .. " << percent(s.success_ci95[1]) << ")";
  if (std::isfinite(s.time_to_goal_s))
    os << ", mean time to goal " << number(s.time_to_goal_s, 1) << " s";
  os << "\n  realized risk  " << s.collisions << " / " << n << " episodes with a collision ("
     << percent(s.collision_rate) << ", 95 % CI " << percent(s.collision_ci95[0]) << " .. "
     << percent(s.collision_ci95[1]) << ")";
  if (s.collisions > 0)
    os << "; " << s.collisions_unobserved << " with pedestrians seen too late to stop for, "
       << s.collisions_walk_in << " walked into the standing robot (seen in time)";
  os << "\n  promised risk  per episode, mean " << number(s.mean_promised_risk, 4)
     << " (union bound over the executed plan segments; lower estimate "
     << number(s.mean_promised_risk_estimate, 4) << ")\n"
     << "  clearance      mean of the episodes' smallest clearance " << number(s.min_clearance_m, 2)
     << " m (distance between robot and pedestrian discs)\n"
     << "  latency        per cycle, thread CPU, p50 / p95 / max: prediction "
     << latency(s.latency_prediction) << ", planning " << latency(s.latency_planning)
     << ", whole cycle " << latency(s.latency_cycle) << " (" << s.cycles << " cycles)\n"
     << "  cycles         " << percent(s.fallback_rate) << " braking within delta (fallback), "
     << percent(s.infeasible_rate) << " over delta (infeasible: the least-risk escape)\n"
     << "  wall time      " << number(r.wall_s, 1) << " s\n\n";
  for (std::size_t i = 0; i < r.svg_files.size(); ++i)
    os << "  wrote " << r.svg_files[i] << " and " << r.html_files[i] << "\n";
  os << "  wrote " << r.episodes_file << " and " << r.summary_file << "\n";
  return os.str();
}

}  // namespace covnav::scenarios
