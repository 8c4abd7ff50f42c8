#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace covnav::apps {

/// A subcommand of the covnav CLI: its parser and the action run after a successful parse.
/// The action returns the process exit code; covnav::Error thrown from it exits 1 with the message.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};
using CommandList = std::vector<Command>;

void addEvaluateCommand(CLI::App& root, CommandList& commands);
void addTrainCommand(CLI::App& root, CommandList& commands);
/// `covnav calibrate`: post-hoc calibration files (apps/covnav/cmd_calibrate.cpp).
void addCalibrateCommand(CLI::App& root, CommandList& commands);
/// `covnav predict`: JSON Lines of every agent's predicted distribution for a tracks file.
void addPredictCommand(CLI::App& root, CommandList& commands);
void addRiskCommand(CLI::App& root, CommandList& commands);
/// `covnav plan`: plans once from a scenario (apps/covnav/cmd_plan.cpp).
void addPlanCommand(CLI::App& root, CommandList& commands);
/// `covnav run` and `covnav report`: the closed loop and its merged report; `covnav scenarios
/// generate`: closed-loop episode sets (apps/covnav/cmd_run.cpp).
void addRunCommand(CLI::App& root, CommandList& commands);
void addReportCommand(CLI::App& root, CommandList& commands);
void addScenariosCommand(CLI::App& root, CommandList& commands);
/// `covnav demo`: a few closed-loop episodes with pictures and replays (apps/covnav/cmd_demo.cpp).
void addDemoCommand(CLI::App& root, CommandList& commands);
/// `covnav bench collision`; benchSubcommand() finds or creates the `bench` group that other
/// benchmarks (`covnav bench predict`, ...) attach to.
void addBenchCollisionCommand(CLI::App& root, CommandList& commands);
CLI::App& benchSubcommand(CLI::App& root);
/// `covnav bench predict`: single-thread latency of one full scene prediction
/// (apps/covnav/cmd_bench_predict.cpp).
void addBenchPredictCommand(CLI::App& root, CommandList& commands);
/// `covnav bench planner` (apps/covnav/cmd_bench_planner.cpp).
void addBenchPlannerCommand(CLI::App& root, CommandList& commands);
/// `covnav bench risk-bound` (apps/covnav/cmd_bench_planner.cpp).
void addBenchRiskBoundCommand(CLI::App& root, CommandList& commands);

/// The options of `covnav train MODEL`, shared by every trainer.
struct TrainArgs {
  std::string model;         ///< goal, covnet, sfm, ...
  std::string split;         ///< eth|hotel|univ|zara1|zara2|all5
  std::string data;          ///< ETH/UCY root ("" = default)
  std::string models;        ///< output folder ("" = the repository's models/)
  std::string goals = "gt";  ///< sfm only: which goals the fit uses (gt|cv|transformer)
  int epochs = 0;            ///< 0 = the model's default
  unsigned seed = 1;
  bool resume = false;
  bool no_progress = false;
  int threads = 2;  ///< intra-op threads of the network trainers
};

/// The ETH/UCY folder for a --data value (prediction::resolveDataRoot); its error names the flag.
std::string dataRootFromFlag(const std::string& data_flag);

/// Thrown by an action for a bad option value found after parsing: exits 2 like a parse error.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// After parsing, `*out` holds the command line as typed after `covnav` (`prefix`, then every
/// option with its values), for the metadata of the files a command writes.
void recordCommandLine(CLI::App* cmd, const std::string& prefix, std::shared_ptr<std::string> out);

/// Throws UsageError with the registry's message (prediction::UnknownPredictorError) unless
/// `name` is a registered predictor.
void requireRegisteredPredictor(const std::string& name);

}  // namespace covnav::apps
