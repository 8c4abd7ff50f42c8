// `covnav evaluate`: scores predictors on the ETH/UCY leave-one-out splits or on any file of the
// same format (scenarios::evaluatePredictors), prints the markdown tables and optionally writes
// JSON and per-horizon plots.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/splits.h"
#include "covnav/scenarios/predictor_evaluation.h"

namespace covnav::apps {

namespace {

namespace pred = covnav::prediction;

struct EvaluateArgs {
  std::vector<std::string> predictors;
  std::string split;
  std::string data;
  std::vector<std::string> test_files;
  std::string json_out;
  std::string plot_dir;
  std::string models;
  std::string dump_dir;  ///< --dump: prediction JSON Lines of every scored window
  int bootstrap = 1000;
  bool no_progress = false;
  bool risk_calibration = false;  ///< --risk-calibration
  double probe_radius = 0.6;
  int probes = 4;
  std::string part = "test";  ///< test, or the selection / calibration half of val
  std::vector<double> prior_strengths, forgettings;  ///< nested: the online rows' grid
  bool reveal_each_step = false;
};

int runEvaluate(const EvaluateArgs& args) {
  for (const auto& name : args.predictors) requireRegisteredPredictor(name);
  requireWritableFile("--json", args.json_out);
  requireWritableFolder("--plot", args.plot_dir);
  requireWritableFolder("--dump", args.dump_dir);
  scenarios::PredictorEvaluationOptions options;
  options.predictors = args.predictors;
  options.split = args.split;
  options.data_root = dataRootFromFlag(args.data);
  options.models_dir = pred::resolveModelsDir(args.models);
  options.test_files = args.test_files;
  options.dump_dir = args.dump_dir;
  options.bootstrap = args.bootstrap;
  options.progress = !args.no_progress;
  options.part = args.part;
  options.risk_calibration = args.risk_calibration;
  options.probe_radius_m = args.probe_radius;
  options.probes_per_step = args.probes;
  options.prior_strengths = args.prior_strengths;
  options.forgettings = args.forgettings;
  options.reveal_each_step = args.reveal_each_step;
  options.on_written = [](const std::string& path) { std::cerr << "wrote " << path << "\n"; };
  const auto evaluation = scenarios::evaluatePredictors(options);
  std::cout << scenarios::evaluationTables(evaluation);
  if (!args.json_out.empty()) {
    core::writeFileAtomic(args.json_out, scenarios::evaluationJson(evaluation));
    options.on_written(args.json_out);
  }
  if (!args.plot_dir.empty()) {
    scenarios::writeEvaluationPlots(evaluation, args.plot_dir, options.on_written);
  }
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "evaluate", "Score predictors on ETH/UCY (leave-one-scene-out) or on other files");
  cmd->add_option("--predictor", args->predictors, "predictor name (repeatable)")->required();
  std::vector<std::string> split_choices = covnav::prediction::splitNames();
  split_choices.push_back("all");
  cmd->add_option("--split", args->split, "eth|hotel|univ|zara1|zara2|all")
      ->required()
      ->check(CLI::IsMember(split_choices));
  addDataFlag(cmd, &args->data);
  cmd->add_option("--test-file", args->test_files,
                  "also evaluate on this file (repeatable), with the first split's models")
      ->check(CLI::ExistingFile);
  addJsonFlag(cmd, &args->json_out, "write the rows as JSON to this file");
  cmd->add_option("--plot", args->plot_dir,
                  "write per-horizon PPEI and Mahalanobis-distance plots (SVG) to this folder");
  addModelsFlag(cmd, &args->models);
  cmd->add_option("--dump", args->dump_dir,
                  "write every scored prediction with its truth as JSON Lines to "
                  "DIR/<predictor>_<split>.jsonl (schema: docs/predictors.md)");
  cmd->add_option("--bootstrap", args->bootstrap, "bootstrap replicates for the 95% intervals")
      ->transform(integerIn(10, 100000));
  cmd->add_flag("--no-progress", args->no_progress, "no progress bar on stderr");
  cmd->add_option("--part", args->part,
                  "test (default), or the selection or calibration half of the split's val part "
                  "(docs/calibration.md), or nested: each training scene's selection half scored "
                  "by predictors whose calibration was refitted without it (issue 28; the base "
                  "and its _gsm, _ogsm, _igsm only)")
      ->check(CLI::IsMember({"test", "selection", "calibration", "nested"}));
  cmd->add_flag("--risk-calibration", args->risk_calibration,
                "also bin the exact collision probability of probe discs against the truth "
                "(JSON risk_calibration, a table, and reliability_<split>.svg with --plot)");
  CLI::Option* radius =
      cmd->add_option("--probe-radius", args->probe_radius,
                      "with --risk-calibration: probe disc radius R in m (default 0.6)")
          ->transform(numberIn(0.01, 100.0));
  CLI::Option* probes =
      cmd->add_option("--probes", args->probes,
                      "with --risk-calibration: probe discs per prediction step (default 4)")
          ->transform(integerIn(1, 1000));
  CLI::Option* strengths =
      cmd->add_option(
             "--prior-strengths", args->prior_strengths,
             "with --part nested: the Dirichlet prior strengths the online rows choose from "
             "inside each fold (default: covnav calibrate ogsm's grid)")
          ->transform(numberIn(1e-6, 1e9));
  CLI::Option* forgettings =
      cmd->add_option(
             "--forgettings", args->forgettings,
             "with --part nested: the forgetting factors in (0, 1] they choose from (default: "
             "covnav calibrate ogsm's grid)")
          ->transform(numberIn(1e-6, 1.0));
  cmd->add_flag("--reveal-each-step", args->reveal_each_step,
                "online predictors also learn each step of a prediction once its own time has "
                "passed, not only whole windows once their horizon has (docs/calibration.md)");
  cmd->footer(kPredictorsFooter);
  commands.push_back({cmd, [args, radius, probes, strengths, forgettings] {
                        requireCombination(radius, args->risk_calibration, "--risk-calibration");
                        requireCombination(probes, args->risk_calibration, "--risk-calibration");
                        const bool nested = args->part == "nested";
                        requireCombination(strengths, nested, "--part nested");
                        requireCombination(forgettings, nested, "--part nested");
                        return runEvaluate(*args);
                      }});
}

}  // namespace covnav::apps
