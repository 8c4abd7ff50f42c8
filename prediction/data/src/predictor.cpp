#include "covnav/prediction/predictor.h"

#include "covnav/core/error.h"

namespace covnav::prediction {

std::vector<core::PredictedTrajectory> OraclePredictor::predict(const Observation&) const {
  throw Error("predictor '" + name() +
              "' is an oracle: it needs the true future, which only the evaluation harness gives");
}

std::vector<std::vector<core::PredictedTrajectory>> Predictor::predictMany(
    const std::vector<Observation>& scenes) const {
  std::vector<std::vector<core::PredictedTrajectory>> out;
  out.reserve(scenes.size());
  for (const Observation& scene : scenes) out.push_back(predict(scene));
  return out;
}

}  // namespace covnav::prediction
