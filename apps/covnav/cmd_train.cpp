// `covnav train MODEL --split SPLIT`: fits or trains one model of one split and writes it under
// models/ (atomically: a temporary file, then a rename).
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "covnav/prediction/splits.h"
#include "covnav/prediction/training.h"

namespace covnav::apps {

namespace {

int runTrain(const TrainArgs& args, const std::string& command) {
  covnav::prediction::TrainOptions o;
  o.model = args.model;
  o.split = args.split;
  requireWritableFolder("--models", args.models);
  o.data_root = dataRootFromFlag(args.data);
  o.models_dir = covnav::prediction::resolveModelsDir(args.models);
  requireWritableFolder("--models", o.models_dir);
  o.epochs = args.epochs;
  o.seed = args.seed;
  o.resume = args.resume;
  o.progress = !args.no_progress;
  o.threads = args.threads;
  o.goals = args.goals;
  o.sigma_floor_m = args.sigma_floor;
  o.command = command;
  const auto rep = covnav::prediction::trainModel(o);
  std::cout << rep.summary << "\nwrote " << rep.model_path << "\n";
  return 0;
}

}  // namespace

void addTrainCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<TrainArgs>();
  auto command = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("train", "Train or fit a model of one split");
  std::vector<std::string> models;
  std::string help = "model to train:";
  for (const auto& t : covnav::prediction::trainers()) {
    models.push_back(t.model);
    help += " " + t.model + " (" + t.description + "),";
  }
  cmd->add_option("model", args->model, help)->required()->check(CLI::IsMember(models));
  std::vector<std::string> splits = covnav::prediction::splitNames();
  splits.push_back("all5");
  cmd->add_option("--split", args->split, "eth|hotel|univ|zara1|zara2|all5 (all five train parts)")
      ->required()
      ->check(CLI::IsMember(splits));
  addDataFlag(cmd, &args->data);
  addModelsFlag(cmd, &args->models, "written");
  CLI::Option* goals =
      cmd->add_option("--goals", args->goals, "sfm: goals used by the fit (gt|cv|transformer)")
          ->check(CLI::IsMember({"gt", "cv", "transformer"}));
  CLI::Option* floor =
      cmd->add_option("--sigma-floor", args->sigma_floor,
                      "covnet, covnet_cv: sigma floor in m written into the model (default 0.05; "
                      "for comparing floors, docs/covariance_net.md)")
          ->transform(numberIn(0.001, 1.0));
  cmd->add_option("--epochs", args->epochs, "epochs (0 = the model's default)")
      ->transform(integerIn(0, 100000));
  cmd->add_option("--seed", args->seed, "random seed")->transform(seedRange());
  cmd->add_flag("--resume", args->resume, "resume from the last checkpoint");
  cmd->add_flag("--no-progress", args->no_progress, "no progress bar on stderr");
  cmd->add_option("--threads", args->threads,
                  "networks: intra-op threads (results are reproducible for a seed and thread "
                  "count)")
      ->transform(integerIn(1, 64));
  recordCommandLine(cmd, "covnav train", command);
  commands.push_back({cmd, [args, command, goals, floor] {
                        requireCombination(goals, args->model == "sfm", "the sfm model");
                        requireCombination(floor,
                                           args->model == "covnet" || args->model == "covnet_cv",
                                           "the covnet or covnet_cv model");
                        return runTrain(*args, *command);
                      }});
}

}  // namespace covnav::apps
