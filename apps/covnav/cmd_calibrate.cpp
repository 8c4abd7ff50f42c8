// `covnav calibrate METHOD --base BASE --split SET`: fits a post-hoc calibration (gsm, conf,
// aci) on the calibration half of SET's val part and writes models/<base>_<method>_<set>.json.
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/splits.h"

namespace covnav::apps {

namespace {

struct CalibrateArgs {
  prediction::CalibrateOptions options;
  std::string data, models;
  bool no_progress = false;
};

}  // namespace

void addCalibrateCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<CalibrateArgs>();
  auto command = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand(
      "calibrate",
      "Fit a post-hoc calibration of a predictor on the calibration half of a split's val part");
  auto& o = args->options;
  cmd->add_option("method", o.method,
                  "gsm (Gaussian scale mixture), conf (split conformal), aci (adaptive "
                  "conformal inference around <base>_gsm, which must exist) or ogsm (online "
                  "scale mixture around <base>_gsm)")
      ->required()
      ->check(CLI::IsMember(prediction::calibrationMethods()));
  cmd->add_option("--base", o.base, "registered base predictor (one Gaussian per step)")
      ->required();
  std::vector<std::string> sets = prediction::splitNames();
  sets.push_back("all5");
  cmd->add_option("--split", o.model_set, "eth|hotel|univ|zara1|zara2|all5")
      ->required()
      ->check(CLI::IsMember(sets));
  addDataFlag(cmd, &args->data);
  addModelsFlag(cmd, &args->models, "read and written");
  // Each method's own options, and the methods they act on.
  const std::vector<std::pair<CLI::Option*, std::vector<std::string>>> method_options = {
      {cmd->add_option("--scales", o.scales, "gsm: covariance multipliers of the components")
           ->transform(numberIn(1e-6, 1e6)),
       {"gsm"}},
      {cmd->add_option("--alpha", o.alpha, "conf, aci: target miscoverage (default 1 - 98.89 %)")
           ->transform(numberIn(1e-6, 0.5)),
       {"conf", "aci"}},
      {cmd->add_option("--gammas", o.gammas, "aci: candidate step sizes")
           ->transform(numberIn(1e-6, 0.5)),
       {"aci"}},
      {cmd->add_option("--prior-strengths", o.prior_strengths,
                       "ogsm: candidate Dirichlet prior strengths (pseudo-points)")
           ->transform(numberIn(1e-6, 1e9)),
       {"ogsm"}},
      {cmd->add_option("--forgettings", o.forgettings,
                       "ogsm: candidate forgetting factors in (0, 1]")
           ->transform(numberIn(1e-6, 1.0)),
       {"ogsm"}},
      {cmd->add_option("--held-out", o.held_out,
                       "ogsm: the unit each held-out walk holds out: scene (default: each "
                       "benchmark scene, as the nested selection does) or file (each val file)")
           ->check(CLI::IsMember({"file", "scene"})),
       {"ogsm"}},
      {cmd->add_flag("--reveal-each-step", o.reveal_each_step,
                     "ogsm: the held-out walks also reveal each step of a prediction once its own "
                     "time has passed, as `covnav evaluate --reveal-each-step` and the loop's "
                     "--reveal-each-step do"),
       {"ogsm"}},
      {cmd->add_option("--seed", o.seed, "conf: seed of the one-window-per-pedestrian choice")
           ->transform(seedRange()),
       {"conf"}}};
  cmd->add_flag("--no-progress", args->no_progress, "no progress bar on stderr");
  cmd->footer(kPredictorsFooter);
  recordCommandLine(cmd, "covnav calibrate", command);
  commands.push_back({cmd, [args, command, method_options]() -> int {
                        for (const auto& [option, methods] : method_options) {
                          std::string names;
                          for (const auto& m : methods) names += (names.empty() ? "" : " or ") + m;
                          requireCombination(option,
                                             std::find(methods.begin(), methods.end(),
                                                       args->options.method) != methods.end(),
                                             "the method " + names);
                        }
                        requireRegisteredPredictor(args->options.base);
                        requireWritableFolder("--models", args->models);
                        auto o = args->options;
                        o.data_root = dataRootFromFlag(args->data);
                        o.models_dir = prediction::resolveModelsDir(args->models);
                        o.progress = !args->no_progress;
                        o.command = *command;
                        const auto rep = prediction::calibrate(o);
                        std::cout << rep.summary << "\nwrote " << rep.model_path << "\n";
                        return 0;
                      }});
}

}  // namespace covnav::apps
