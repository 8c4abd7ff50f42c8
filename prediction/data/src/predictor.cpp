#include "covnav/prediction/predictor.h"

#include "covnav/core/error.h"

namespace covnav::prediction {

std::vector<core::PredictedTrajectory> OraclePredictor::predict(const Observation&) const {
  throw Error("predictor '" + name() +
              "' is an oracle: it needs the true future, which only the evaluation harness gives");
}

}  // namespace covnav::prediction
