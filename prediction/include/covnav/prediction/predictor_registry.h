#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "covnav/prediction/predictor.h"

namespace covnav::prediction {

/// Per-predictor deployment options (docs/predictors.md). Every field has a default that gives
/// the predictor as it is evaluated in docs/results.md.
struct PredictorOptions {
  /// Seed of predictors that draw random samples: social_lstm_sampled's rollouts (0 = 12345);
  /// covnet_k draws from a fixed seed. Predictions are reproducible for a seed.
  unsigned seed = 0;
  /// Which implementation runs a trained network: "eigen", "libtorch", or "" for
  /// $COVNAV_NN_BACKEND if set, else eigen.
  std::string network_backend;
  /// covnet_k: prior samples of the latent code averaged per prediction; social_lstm_sampled:
  /// sampled rollouts (0 = the default, 20 for both).
  int samples = 0;
  /// <base>_conf and <base>_aci: the target miscoverage alpha in (0, 1) (0 = the model file's,
  /// 1 - 98.89 %). A conformal set needs alpha >= 1 / (n + 1) for n calibration scores.
  double alpha = 0.0;
  /// Empty when every field is valid, else what is wrong.
  std::string validate() const;
};

/// Everything a predictor factory may use: model files and options, never a dataset. A factory
/// reads only <models_dir>/<model>_<model_set>.{json,pt} and prints nothing.
struct PredictorConfig {
  std::string models_dir;          ///< folder of trained model files (see resolveModelsDir)
  std::string model_set = "all5";  ///< all5 (deployment) or eth|hotel|univ|zara1|zara2
  PredictorOptions options;
  /// Empty when valid (a known model set, valid options), else what is wrong.
  std::string validate() const;
};

/// Creates predictors by name. Built-in predictors are registered when the registry is first
/// used; later modules add theirs with add().
class PredictorRegistry final {
 public:
  using Factory = std::function<std::unique_ptr<Predictor>(const PredictorConfig&)>;
  struct Entry {
    std::string name;
    std::string description;
    bool oracle = false;  ///< the predictor is an OraclePredictor (checked by the tests)
    Factory factory;
    /// The model files the factory itself reads, as names in the models folder with `<set>`
    /// for the model set ("covnet_<set>.pt"); checked against the files a factory opens by
    /// PredictorRegistry tests.
    std::vector<std::string> model_files = {};
    /// A registered predictor this one is built around (its files are needed too), or "".
    std::string base = {};
  };

  /// The process-wide registry.
  static PredictorRegistry& instance();

  /// Registers a predictor; throws covnav::Error on a duplicate name.
  void add(Entry entry);
  /// Validates the config and builds the predictor. Throws covnav::Error listing the known names
  /// when `name` is unknown, and naming the file when a model file is missing or invalid.
  std::unique_ptr<Predictor> create(const std::string& name, const PredictorConfig& config) const;
  /// Throws covnav::Error listing the known names when `name` is unknown.
  const Entry& entry(const std::string& name) const;
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;
  /// Every model file `name` needs: its own, then its base's (recursively), without repeats.
  std::vector<std::string> modelFiles(const std::string& name) const;

 private:
  PredictorRegistry();
  std::vector<Entry> entries_;
};

/// The deployment entry point: builds the registered predictor `name` from the model files of
/// `model_set` in `models_dir` ("" = resolveModelsDir(""), which finds an installed package's
/// share/covnav/models). Example (docs/predictors.md):
///
///     auto predictor = covnav::prediction::makePredictor("covnet", "", "all5");
///     std::vector<covnav::core::PredictedTrajectory> out = predictor->predict(observation);
///
/// Throws covnav::Error on an unknown name, a bad model set or options, or a missing or invalid
/// model file (naming it).
std::unique_ptr<Predictor> makePredictor(const std::string& name,
                                         const std::string& models_dir = "",
                                         const std::string& model_set = "all5",
                                         const PredictorOptions& options = {});

}  // namespace covnav::prediction
