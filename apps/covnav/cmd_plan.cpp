// `covnav plan`: plans once from a scenario's state at a time and writes the picture and JSON.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/planner/plan_types.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/scenarios/plan_once.h"
#include "covnav/scenarios/scenario.h"
#include "covnav/scenarios/svg_png.h"

namespace covnav::apps {

namespace {

struct PlanArgs {
  std::string scenario;
  double time_s = -1.0;
  std::size_t episode = 0;
  std::string predictor, model_set, data, models, out = "out/plan", json, risk_model, risk_temporal;
  double delta = -1.0;
  std::size_t iterations = 0;
  double deadline_ms = -1.0;
  bool no_refine = false;
  bool cpu_time = false;
};

int runPlan(const PlanArgs& a) {
  namespace fs = std::filesystem;
  if (!a.predictor.empty()) requireRegisteredPredictor(a.predictor);
  requireWritableFile("--json", a.json);
  requireWritableFolder("--out", a.out);
  std::error_code ec;
  const auto names = prediction::PredictorRegistry::instance().names();
  scenarios::Scenario s = scenarios::loadScenario(a.scenario, names);
  if (a.delta > 0.0) s.planner.delta = a.delta;
  if (a.iterations > 0) s.planner.iterations = a.iterations;
  if (a.deadline_ms > 0.0) {
    // A deadline on the command line replaces the file's iteration budget (else it would be
    // ignored: an iteration budget > 0 wins in the planner).
    s.planner.deadline_ms = a.deadline_ms;
    s.planner.iterations = 0;
  }
  if (a.cpu_time && s.planner.iterations > 0)
    throw UsageError("--cpu-time has no effect: " + a.scenario +
                     " plans under an iteration budget (planner.iterations); give --deadline-ms");
  if (a.no_refine) s.planner.refine = false;
  if (a.cpu_time) s.planner.cpu_time_budget = true;
  if (!a.risk_model.empty()) {
    try {
      s.planner.risk.parseModel(a.risk_model);
    } catch (const covnav::Error& e) {
      throw UsageError(std::string("--risk-model: ") + e.what());
    }
  }
  if (!a.risk_temporal.empty()) {
    try {
      s.planner.risk.parseTemporal(a.risk_temporal);
    } catch (const covnav::Error& e) {
      throw UsageError(std::string("--risk-temporal: ") + e.what());
    }
  }
  scenarios::PlanOnceOptions o;
  o.episode = a.episode;
  o.time_s = a.time_s;
  o.predictor = a.predictor;
  o.model_set = a.model_set;
  o.models_dir = prediction::resolveModelsDir(a.models);
  if (s.crowd.kind == scenarios::CrowdSource::Kind::kRecorded) {
    o.data_root = replayDataRootFromFlag(a.data, a.scenario, s.crowd.file);
  }
  const scenarios::PlanOnceReport r = scenarios::planOnce(s, o);
  fs::create_directories(a.out, ec);
  if (ec) throw covnav::Error("cannot create the output folder " + a.out + ": " + ec.message());
  const std::string svg = (fs::path(a.out) / "plan.svg").string();
  scenarios::writePlanSvg(svg, s, r);
  const std::string json_text = planner::planResultToJson(r.result);
  const std::string json_path = a.json.empty() ? (fs::path(a.out) / "plan.json").string() : a.json;
  core::writeFileAtomic(json_path, json_text + "\n");
  // A PNG beside the SVG where a converter exists.
  std::string png_note;
  const std::string png = (fs::path(a.out) / "plan.png").string();
  if (scenarios::convertSvgToPng(svg, png)) png_note = ", " + png;
  std::cout << "covnav plan: " << s.name << " episode " << a.episode << " at t = " << r.start.t_s
            << " s: " << r.observation.agents.size() << " pedestrians ("
            << (a.predictor.empty() ? s.predictor : a.predictor) << ", " << r.prediction_ms
            << " ms)\n  " << planner::planStatusName(r.result.status) << ": " << r.result.message
            << "\n  risk bound " << r.result.risk_joint << ", estimate " << r.result.risk_estimate
            << ", cost " << r.result.cost_before_refinement << " -> " << r.result.cost_after << ", "
            << r.result.timings.total_ms << " ms\n  wrote " << svg << ", " << json_path << png_note
            << "\n";
  return r.result.safe() ? 0 : 3;
}

}  // namespace

void addPlanCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* app = root.add_subcommand(
      "plan", "Plan once from a scenario's state at a time; writes plan.svg and plan.json");
  app->add_option("--scenario", args->scenario, "scenario YAML file (docs/scenarios.md)")
      ->required();
  app->add_option("--time", args->time_s, "plan start time in s (default: the episode's)")
      ->transform(numberIn(0.0, 1e9));
  app->add_option("--episode", args->episode, "episode index of the scenario (default 0)")
      ->transform(integerIn(0, 1000000));
  app->add_option("--predictor", args->predictor, "predictor name (default: the scenario's)");
  app->add_option("--model-set", args->model_set,
                  "model set (default: the scene's split, all5 for synthetic crowds)");
  addDataFlag(app, &args->data);
  addModelsFlag(app, &args->models);
  addOutFlag(app, &args->out, "output folder (default out/plan)");
  addJsonFlag(app, &args->json, "PlanResult JSON file (default OUT/plan.json)");
  app->add_option("--delta", args->delta, "risk bound in (0, 1) (default: the scenario's)")
      ->transform(deltaRange());
  app->add_option("--risk-model", args->risk_model,
                  "chance, margin:M (metres) or set:A (miscoverage A per agent and grid instant)");
  app->add_option("--risk-temporal", args->risk_temporal,
                  "how one agent's risk adds up over time: any (Boole, sound for any "
                  "correlation) or shared-draw (the chain bound under one persistent error per "
                  "agent: tighter, slower); default: the scenario's (the planner's default, "
                  "shared-draw, when it names none)");
  CLI::Option* iterations =
      app->add_option("--iterations", args->iterations,
                      "planner iteration budget (deterministic; default: the scenario's budget)")
          ->transform(integerIn(1, 100000000));
  CLI::Option* deadline =
      app->add_option("--deadline-ms", args->deadline_ms,
                      "wall-clock budget in ms (replaces the scenario's iteration budget)")
          ->transform(numberIn(0.001, 3.6e6));
  app->add_flag("--no-refine", args->no_refine, "skip the Ceres refinement");
  CLI::Option* cpu_time =
      app->add_flag("--cpu-time", args->cpu_time,
                    "count the deadline in the planning thread's CPU time (a shared machine)");
  app->footer(kPredictorsFooter);
  commands.push_back({app, [args, iterations, deadline, cpu_time] {
                        requireCombination(deadline, iterations->count() == 0,
                                           "a deadline budget (not with --iterations)");
                        requireCombination(cpu_time, iterations->count() == 0,
                                           "a deadline budget (not with --iterations)");
                        return runPlan(*args);
                      }});
}

}  // namespace covnav::apps
