#include "covnav/prediction/predictor_registry.h"

#include <algorithm>
#include <memory>

#include "builtin_predictors.h"
#include "nn_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"

namespace covnav::prediction {

std::vector<core::PredictedTrajectory> OraclePredictor::predict(const Observation&) const {
  throw Error("predictor '" + name() +
              "' is an oracle: it needs the true future, which only the evaluation harness gives");
}

PredictorContext makeDatasetContext(const std::string& split, const std::string& data_root,
                                    const std::string& models_dir, unsigned seed) {
  PredictorContext ctx;
  ctx.split = split;
  ctx.data_root = data_root;
  ctx.models_dir = models_dir;
  ctx.seed = seed;
  auto make_loader = [split, data_root](const std::string& part) {
    auto cache = std::make_shared<std::vector<Window>>();
    auto loaded = std::make_shared<bool>(false);
    return [=]() -> const std::vector<Window>& {
      if (!*loaded) {
        if (data_root.empty()) {
          throw Error("predictor needs the '" + split + "' " + part +
                      " data to fit its parameters, but no data directory was given");
        }
        *cache = detail::trainingWindows(data_root, split, part);
        *loaded = true;
      }
      return *cache;
    };
  };
  ctx.train_windows = make_loader("train");
  ctx.val_windows = make_loader("val");
  return ctx;
}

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
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw Error("unknown predictor '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Predictor> PredictorRegistry::create(const std::string& name,
                                                     const PredictorContext& ctx) const {
  return entry(name).factory(ctx);
}

std::vector<std::string> PredictorRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

}  // namespace covnav::prediction
