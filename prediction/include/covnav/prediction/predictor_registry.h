#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "covnav/prediction/predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// What a predictor factory may use: the split it is made for, where data and trained models
/// live, and lazy access to the split's training and validation windows (for predictors whose
/// parameters are fitted, such as the cv process noise).
struct PredictorContext {
  std::string split = "eth";  ///< eth, hotel, univ, zara1, zara2 or all5
  std::string data_root;      ///< may be empty when no dataset is available
  std::string models_dir;     ///< folder of trained model files
  unsigned seed = 0;
  /// The split's training windows; loaded on first use from data_root. Throws covnav::Error when
  /// there is no data.
  std::function<const std::vector<Window>&()> train_windows;
  std::function<const std::vector<Window>&()> val_windows;
};

/// Builds a context that loads <data_root>/<split>/{train,val} on demand (all five train parts
/// for split all5) and caches them.
PredictorContext makeDatasetContext(const std::string& split, const std::string& data_root,
                                    const std::string& models_dir, unsigned seed = 0);

/// Creates predictors by name. Built-in predictors are registered when the registry is first
/// used; later modules add theirs with add().
class PredictorRegistry final {
 public:
  using Factory = std::function<std::unique_ptr<Predictor>(const PredictorContext&)>;
  struct Entry {
    std::string name;
    std::string description;
    bool oracle = false;
    Factory factory;
  };

  /// The process-wide registry.
  static PredictorRegistry& instance();

  /// Registers a predictor; throws covnav::Error on a duplicate name.
  void add(Entry entry);
  /// Throws covnav::Error listing the known names when `name` is unknown.
  std::unique_ptr<Predictor> create(const std::string& name, const PredictorContext& ctx) const;
  const Entry& entry(const std::string& name) const;
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  PredictorRegistry();
  std::vector<Entry> entries_;
};

}  // namespace covnav::prediction
