// `covnav predictors`: every registered predictor with its description, model files and oracle
// mark (prediction::PredictorRegistry), so that a predictor name is never a guess; `covnav
// controllers`: the same for who drives (navigation::controllerInfos).
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.h"
#include "covnav/navigation/controller.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::apps {

namespace {

int runPredictors(bool names_only) {
  const auto& registry = prediction::PredictorRegistry::instance();
  for (const auto& name : registry.names()) {
    if (names_only) {
      std::cout << name << "\n";
      continue;
    }
    const auto& e = registry.entry(name);
    std::string files;
    for (const auto& f : registry.modelFiles(name)) files += (files.empty() ? "" : ", ") + f;
    std::cout << name << (e.oracle ? "  [oracle: evaluation only, needs the true future]" : "")
              << "\n    " << e.description
              << "\n    model files: " << (files.empty() ? "none" : files) << "\n";
  }
  if (!names_only) {
    std::cout << "\n<set> is the model set: all5 (deployment) or a split name "
                 "(eth, hotel, univ, zara1, zara2); files are read from --models "
                 "(default: $COVNAV_MODELS, the installed share/covnav/models, or models/).\n";
  }
  return 0;
}

int runControllers(bool names_only) {
  for (const auto& c : navigation::controllerInfos()) {
    if (names_only) {
      std::cout << c.name << "\n";
      continue;
    }
    std::cout << c.name << "\n    " << c.about << "\n";
    for (const auto& p : c.params)
      std::cout << "    " << p.name << ": " << p.value << " (in [" << p.lo << ", " << p.hi
                << "])\n";
  }
  if (!names_only)
    std::cout << "\n`covnav run --controller NAME` (default planner); parameters in a scenario "
                 "file's `controller: {name: NAME, <parameter>: value}` (docs/controllers.md).\n";
  return 0;
}

}  // namespace

void addControllersCommand(CLI::App& root, CommandList& commands) {
  auto names_only = std::make_shared<bool>(false);
  CLI::App* cmd =
      root.add_subcommand("controllers",
                          "List the controllers covnav run can drive with: the planner and the "
                          "controllers people run instead, with their parameters");
  cmd->add_flag("--names", *names_only, "print the names only, one per line");
  commands.push_back({cmd, [names_only] { return runControllers(*names_only); }});
}

void addPredictorsCommand(CLI::App& root, CommandList& commands) {
  auto names_only = std::make_shared<bool>(false);
  CLI::App* cmd = root.add_subcommand(
      "predictors", "List every registered predictor: description, model files, oracle mark");
  cmd->add_flag("--names", *names_only, "print the names only, one per line");
  commands.push_back({cmd, [names_only] { return runPredictors(*names_only); }});
}

}  // namespace covnav::apps
