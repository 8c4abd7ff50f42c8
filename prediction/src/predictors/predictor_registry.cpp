#include "covnav/prediction/predictor_registry.h"

#include <algorithm>
#include <memory>

#include "covnav/core/closest_name.h"
#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/predictor_errors.h"
#include "predictors/builtin_predictors.h"

namespace covnav::prediction {

std::string PredictorOptions::validate() const {
  if (!network_backend.empty() && network_backend != "eigen" && network_backend != "libtorch") {
    return "network_backend '" + network_backend + "': expected eigen, libtorch or empty";
  }
  if (samples < 0) return "samples must be >= 0 (0 = the predictor's default)";
  if (!(alpha >= 0.0 && alpha < 1.0)) return "alpha must lie in [0, 1) (0 = the model's)";
  return {};
}

std::string PredictorConfig::validate() const {
  if (!isModelSetName(model_set)) {
    return "unknown model set '" + model_set +
           "' (expected all5, eth, hotel, univ, zara1 or zara2)";
  }
  return options.validate();
}

namespace {
std::string unknownMessage(const std::string& name, const std::vector<std::string>& known) {
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  const std::string nearest = core::closestName(name, known);
  return "unknown predictor " + core::quoteToken(name) +
         (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + " (known: " + list +
         "; `covnav predictors` describes them)";
}
}  // namespace

UnknownPredictorError::UnknownPredictorError(std::string name, std::vector<std::string> known)
    : Error(unknownMessage(name, known)), name_(std::move(name)), known_(std::move(known)) {}

PredictorRegistry& PredictorRegistry::instance() {
  static PredictorRegistry registry;
  return registry;
}

PredictorRegistry::PredictorRegistry() { detail::registerBuiltinPredictors(*this); }

void PredictorRegistry::add(Entry entry) {
  if (contains(entry.name)) throw Error("predictor '" + entry.name + "' is registered twice");
  entries_.push_back(std::move(entry));
}

bool PredictorRegistry::contains(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.name == name; });
}

const PredictorRegistry::Entry& PredictorRegistry::entry(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return e;
  }
  throw UnknownPredictorError(name, names());
}

std::unique_ptr<Predictor> PredictorRegistry::create(const std::string& name,
                                                     const PredictorConfig& config) const {
  const Entry& e = entry(name);
  if (auto p = config.validate(); !p.empty()) throw Error("predictor '" + name + "': " + p);
  PredictorConfig resolved = config;
  resolved.models_dir = resolveModelsDir(config.models_dir);
  return e.factory(resolved);
}

std::vector<std::string> PredictorRegistry::modelFiles(const std::string& name) const {
  std::vector<std::string> out;
  std::string current = name;
  for (std::size_t depth = 0; !current.empty() && depth < entries_.size(); ++depth) {
    const Entry& e = entry(current);
    for (const auto& f : e.model_files)
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    current = e.base;
  }
  return out;
}

std::vector<std::string> PredictorRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

std::unique_ptr<Predictor> makePredictor(const std::string& name, const std::string& models_dir,
                                         const std::string& model_set,
                                         const PredictorOptions& options) {
  PredictorConfig config;
  config.models_dir = models_dir;
  config.model_set = model_set;
  config.options = options;
  return PredictorRegistry::instance().create(name, config);
}

}  // namespace covnav::prediction
