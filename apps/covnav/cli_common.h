#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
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
/// `covnav predictors`: the registered predictors (apps/covnav/cmd_predictors.cpp).
void addPredictorsCommand(CLI::App& root, CommandList& commands);
void addControllersCommand(CLI::App& root, CommandList& commands);

/// The error for a mistyped subcommand: "" when argv names known subcommands all the way down
/// (or stops at an option), else "unknown command 'evalute'; did you mean 'evaluate'?".
std::string unknownSubcommandMessage(const CLI::App& root, int argc, const char* const* argv);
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
  int threads = 2;           ///< intra-op threads of the network trainers
  double sigma_floor = 0.0;  ///< covnet, covnet_cv: sigma floor in m (0 = the default 5 cm)
};

/// The flags most commands share, one definition each (name, meaning and default), so that
/// every command spells and documents them alike.
/// --data DIR: the ETH/UCY folder (default: $COVNAV_DATA, else ../shared/data/eth_ucy beside the
/// repository; dataRootFromFlag resolves it).
CLI::Option* addDataFlag(CLI::App* app, std::string* value);
/// --models DIR: the trained models' folder (default: $COVNAV_MODELS, the installed
/// share/covnav/models, or the repository's models/); `use` says what the command does with it:
/// "read", "read and written", "written".
CLI::Option* addModelsFlag(CLI::App* app, std::string* value, const std::string& use = "read");
/// --out PATH: what the command writes there and its default, e.g. "results folder (default
/// out/closed_loop)".
CLI::Option* addOutFlag(CLI::App* app, std::string* value, const std::string& what);
/// --json FILE: the same for the command's JSON file.
CLI::Option* addJsonFlag(CLI::App* app, std::string* value, const std::string& what);

/// The ETH/UCY folder for a --data value (prediction::resolveDataRoot); its error names the flag.
std::string dataRootFromFlag(const std::string& data_flag);

/// dataRootFromFlag for a scenario that replays an ETH/UCY file: the error also names the
/// scenario and the replayed file.
std::string replayDataRootFromFlag(const std::string& data_flag, const std::string& scenario_file,
                                   const std::string& replayed_file);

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

/// The range of every seed option of every subcommand (seeds are 32-bit in the libraries).
constexpr std::int64_t kSeedMax = 4294967295;

/// The one range check of the CLI's count, seed and duration options: the value is parsed by
/// core::parseInteger (decimal only; empty, signs on unsigned counts and overflow rejected) and
/// must lie in [lo, hi]; the canonical text is handed on to the option. The range shows in
/// --help. Use with `->transform(...)`; each value of a repeatable option is checked.
CLI::Validator integerIn(std::int64_t lo, std::int64_t hi);

/// The same for real-valued options (core::parseFiniteNumber; nan/inf/empty rejected); with
/// `open` the ends are excluded, (lo, hi).
CLI::Validator numberIn(double lo, double hi, bool open = false);

/// A risk bound delta, in (0, 1): numberIn(0, 1, true).
CLI::Validator deltaRange();

/// The --help footer of every command that takes a predictor name.
inline constexpr const char* kPredictorsFooter =
    "Predictor names: `covnav predictors` lists every registered predictor with its model files.";

/// The longest a benchmark may be asked to time one case (`--min-seconds`), in s.
constexpr double kMaxBenchSeconds = 3600.0;

/// integerIn(0, kSeedMax): the seed check shared by every subcommand.
CLI::Validator seedRange();

/// Fails with UsageError naming `flag` unless `path` can be written as a file (not a folder,
/// its nearest existing parent a writable folder): run before the work starts.
void requireWritableFile(const std::string& flag, const std::string& path);

/// The same for an output folder (existing and writable, or creatable).
void requireWritableFolder(const std::string& flag, const std::string& path);

/// Throws UsageError unless `option` was given only together with the option it depends on
/// (`requires` true): "--samples has no effect without --method mc".
void requireCombination(const CLI::Option* option, bool needed_is_set, const std::string& needed);

}  // namespace covnav::apps
