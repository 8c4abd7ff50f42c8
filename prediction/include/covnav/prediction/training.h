#pragma once

#include <string>
#include <vector>

namespace covnav::prediction {

/// Options of one training run (`covnav train MODEL`).
struct TrainOptions {
  std::string model;       ///< one of trainers() (goal, covnet, cv, sfm, ...)
  std::string split;       ///< eth|hotel|univ|zara1|zara2|all5
  std::string data_root;   ///< ETH/UCY root
  std::string models_dir;  ///< where models/<model>_<split>.pt is written
  int epochs = 0;          ///< 0 = the model's default
  unsigned seed = 1;
  bool resume = false;  ///< continue from models_dir/checkpoints/<model>_<split>.ckpt
  bool progress = true;
  int threads = 2;           ///< intra-op threads
  std::string goals = "gt";  ///< sfm only: the goals of the fit (gt, cv or transformer)
  /// covnet and covnet_cv only: the sigma floor in m written into the model file (0 = the
  /// default, 5 cm; docs/covariance_net.md says why). For comparing floors, not for shipping.
  double sigma_floor_m = 0.0;
  std::string command;  ///< the command line, stored in the model's metadata
  std::string validate() const;
};

struct TrainReport {
  std::string model_path;
  int epochs_run = 0;
  int best_epoch = 0;
  double best_val = 0.0;      ///< the validation metric at the best epoch
  std::string val_metric;     ///< what best_val measures
  double baseline_val = 0.0;  ///< the same metric for the model's reference (e.g. cv goal)
  double seconds = 0.0;
  bool resumed = false;
  std::string summary;  ///< one paragraph for the log and models/README.md
};

/// A model `covnav train` can produce, in the order the CLI lists them.
struct TrainerInfo {
  std::string model;        ///< the TrainOptions::model value
  std::string description;  ///< one line for --help
};
/// Every trainer of the library (one table; the CLI lists these).
const std::vector<TrainerInfo>& trainers();

/// Trains a model (a network, the Social Force Model fit, or the cv/linear covariance fit) on
/// <data_root>/<split>/train (all five train parts for all5), early-stopped on val, and writes it
/// atomically; the file that was there stays until the new one is complete. Deterministic for a
/// seed and thread count. Throws covnav::Error on bad options or data.
TrainReport trainModel(const TrainOptions& options);

/// Reads and checks the metadata of a covnav model file (format version, model name, and the
/// split unless `split` is empty) and returns it as JSON text. Throws covnav::Error naming the
/// file when it is missing, truncated, foreign or for another model or split.
std::string readModelMetadata(const std::string& path, const std::string& model,
                              const std::string& split = "");

/// Sets the intra-op threads of the networks (libtorch) for this process.
void setNetworkThreads(int threads);

}  // namespace covnav::prediction
