#pragma once

// Private torch helpers shared by the networks: tensors from SampleSets, augmentation, the model
// file format and the training loop. Only the networks' .cpp files include this header.

#include <torch/torch.h>

#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "covnav/core/error.h"
#include "covnav/prediction/training.h"
#include "model_file_checks.h"  // kModelFormatVersion
#include "networks/eigen_nn.h"
#include "networks/nn_data.h"

namespace covnav::prediction::detail {

/// A SampleSet as tensors (float32, CPU). Shapes: obs [B,T,2], obs_mask [B,T], nb [B,K,T,2],
/// nb_mask [B,K,T], fut [B,P,2] (undefined when absent), base [B,P,2] (undefined when absent),
/// shift [B].
struct Batch {
  torch::Tensor obs, obs_mask, nb, nb_mask, fut, base, shift;
  int64_t size() const { return obs.size(0); }
};

Batch toBatch(const SampleSet& s);
/// Rows `idx` of a batch.
Batch slice(const Batch& b, const torch::Tensor& idx);
/// Rotates every coordinate of a batch about the agent's origin by its own angle [B] (rad).
Batch rotate(const Batch& b, const torch::Tensor& angles);
/// Randomly shortens histories for robustness to new arrivals: with probability p a sample keeps
/// only its last k observed slots, k uniform in [2, T-1].
Batch truncateHistories(const Batch& b, double p, torch::Generator& gen);

/// Backward-difference velocities [B,T,2] and accelerations [B,T,2] (per second) from positions
/// [B,T,2] and mask [B,T]; zero where an operand is missing. Uses observed slots only.
std::pair<torch::Tensor, torch::Tensor> differences(const torch::Tensor& pos,
                                                    const torch::Tensor& mask, double dt);

/// The module's parameters and buffers (recursively, by their dotted names) as float matrices,
/// for the Eigen inference path: 2-D tensors as they are, 1-D tensors as column vectors. Throws
/// covnav::Error on a tensor of another rank.
NamedWeights namedWeights(const torch::nn::Module& module);

/// Writes module parameters and buffers plus metadata to `path` atomically (temporary + rename).
void saveModelFile(const std::string& path, const nlohmann::json& meta, torch::nn::Module& module);
/// Reads and checks the metadata of a model file: format version, model name, and the split
/// when `split` is not empty. Throws covnav::Error naming the file on any problem (missing,
/// truncated, foreign, mismatched).
nlohmann::json readModelMeta(const std::string& path, const std::string& model,
                             const std::string& split);
/// Loads the parameters of `path` into `module` (after readModelMeta); throws covnav::Error naming
/// the file when a tensor is missing or has the wrong shape.
void loadModelWeights(const std::string& path, torch::nn::Module& module);

/// The "config" object of a model file's metadata (readModelMeta) as Config, after checking that
/// it holds every key of `required` (values that no default may stand for, such as a sigma
/// floor); throws covnav::Error "PATH: bad WHAT metadata: ...". With loadNetwork and eigenTwin,
/// the one way a network predictor loads its file.
template <class Config>
Config modelConfig(const nlohmann::json& meta, const std::string& path, const std::string& what,
                   std::initializer_list<const char*> required = {}) {
  try {
    const auto& c = meta.at("config");
    for (const char* key : required)
      if (!c.contains(key)) throw Error(std::string("config lacks ") + key);
    return c.get<Config>();
  } catch (const std::exception& e) {
    throw Error(path + ": bad " + what + " metadata: " + e.what());
  }
}

/// The network Net built from cfg, with the parameters of `path` (loadModelWeights), in
/// evaluation mode.
template <class Net, class Config>
Net loadNetwork(const std::string& path, const Config& cfg) {
  Net net(cfg);
  loadModelWeights(path, *net);
  net->eval();
  return net;
}

/// The Eigen inference twin of a loaded network (Twin(namedWeights(module), options)); its
/// errors name the file.
template <class Twin, class Options>
Twin eigenTwin(const std::string& path, const torch::nn::Module& module, const Options& options) {
  try {
    return Twin(namedWeights(module), options);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

struct TrainLoopConfig {
  int epochs = 40;
  int batch_size = 128;
  double lr = 1e-3;
  double weight_decay = 0.0;
  int patience = 8;     ///< early stop after this many epochs without val improvement
  int lr_patience = 3;  ///< halve the learning rate after this many
  unsigned seed = 1;
  bool resume = false;
  bool progress = true;
  std::string checkpoint_path;
  std::string label;
};

struct TrainLoopResult {
  int epochs_run = 0;
  int best_epoch = -1;
  double best_val = 0.0;
  double seconds = 0.0;
  bool early_stopped = false;
  bool resumed = false;
};

/// The shared training loop: shuffled mini-batches (seeded per epoch, so a resumed run follows
/// the same sequence), Adam, validation after every epoch, learning-rate halving and early
/// stopping on the validation metric (lower is better), an atomic checkpoint after every epoch
/// (model, best model, optimizer, loop state) and, at the end, the best weights in `module`.
/// `batch_loss(batch, generator, epoch)` returns the scalar training loss of one batch (epoch is
/// 0-based, for schedules);
/// `validate()` returns the validation metric with the module in eval mode.
TrainLoopResult runTrainLoop(
    torch::nn::Module& module, const Batch& train,
    const std::function<torch::Tensor(const Batch&, torch::Generator&, int)>& batch_loss,
    const std::function<double()>& validate, const TrainLoopConfig& config);

/// The same loop over `samples` items of the trainer's own (scenes, groups of scenes):
/// `batch_loss(indices, generator, epoch)` gets the indices of one mini-batch of items.
TrainLoopResult runTrainLoop(
    torch::nn::Module& module, int64_t samples,
    const std::function<torch::Tensor(const torch::Tensor&, torch::Generator&, int)>& batch_loss,
    const std::function<double()>& validate, const TrainLoopConfig& config);

/// The loop settings every trainer takes from the command line: seed, resume, progress, the
/// checkpoint models_dir/checkpoints/<stem>_<split>.ckpt and the label "<stem> <split>".
TrainLoopConfig trainLoopConfigFor(const TrainOptions& options, const std::string& stem);

/// What every trained network's file records, whatever the network: format version, model name,
/// split, dt, lengths, normalization, architecture, seed, command, sample counts, best epoch and
/// training time. Trainers add their own validation figures.
nlohmann::json trainedModelMetadata(const std::string& model, const TrainOptions& options,
                                    double dt_s, int obs_len, int pred_len, double pos_scale_m,
                                    const nlohmann::json& config, std::size_t train_samples,
                                    std::size_t val_samples, const TrainLoopResult& result);

/// The report fields every trainer fills the same way (the summary and baseline are its own).
TrainReport trainReportFor(const std::string& model_path, const TrainLoopResult& result,
                           const std::string& val_metric);

}  // namespace covnav::prediction::detail
