// covnav: risk-aware robot navigation through human crowds. The command-line entry point.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "covnav/core/error.h"

int main(int argc, char** argv) {
  using covnav::apps::CommandList;
  CLI::App app{
      "covnav: calibrated pedestrian prediction, chance-constrained collision risk and "
      "risk-bounded planning"};
  app.require_subcommand(1);
  CommandList commands;
  covnav::apps::addDemoCommand(app, commands);
  covnav::apps::addEvaluateCommand(app, commands);
  covnav::apps::addTrainCommand(app, commands);
  covnav::apps::addCalibrateCommand(app, commands);
  covnav::apps::addPredictCommand(app, commands);
  covnav::apps::addRiskCommand(app, commands);
  covnav::apps::addPredictorsCommand(app, commands);
  covnav::apps::addControllersCommand(app, commands);
  covnav::apps::addPlanCommand(app, commands);
  covnav::apps::addRunCommand(app, commands);
  covnav::apps::addReportCommand(app, commands);
  covnav::apps::addScenariosCommand(app, commands);
  covnav::apps::addBenchCollisionCommand(app, commands);
  covnav::apps::addBenchPredictCommand(app, commands);
  covnav::apps::addBenchPlannerCommand(app, commands);
  covnav::apps::addBenchRiskBoundCommand(app, commands);
  if (const auto problem = covnav::apps::unknownSubcommandMessage(app, argc, argv);
      !problem.empty()) {
    std::cerr << problem << "\nRun with --help for more information.\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  for (auto& cmd : commands) {
    if (!cmd.app->parsed()) continue;
    try {
      return cmd.run();
    } catch (const covnav::apps::UsageError& e) {
      std::cerr << "covnav " << cmd.app->get_name() << ": " << e.what() << "\n"
                << "Run with --help for more information.\n";
      return 2;
    } catch (const covnav::Error& e) {
      std::cerr << "covnav " << cmd.app->get_name() << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "covnav " << cmd.app->get_name() << ": unexpected failure: " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}
