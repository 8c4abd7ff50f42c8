#include "builtin_predictors.h"

#include <memory>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::prediction::detail {

namespace {
std::unique_ptr<Predictor> makeKinematic(KinematicMean mean, const PredictorContext& ctx) {
  KinematicOptions opts;
  opts.mean = mean;
  opts.growth = fitGrowthParams(mean, ctx.train_windows());
  return std::make_unique<KinematicPredictor>(opts);
}
}  // namespace

void registerBuiltinPredictors(PredictorRegistry& registry) {
  registry.add({"cv",
                "constant velocity (last displacement), Kalman-style covariance growth fitted by "
                "maximum likelihood on the split's train data",
                false,
                [](const PredictorContext& ctx) {
                  return makeKinematic(KinematicMean::kConstantVelocity, ctx);
                }});
  registry.add({"linear",
                "least-squares line through the observed track ('Linear'), same covariance model "
                "fitted on train",
                false, [](const PredictorContext& ctx) {
                  return makeKinematic(KinematicMean::kLinearFit, ctx);
                }});
}

}  // namespace covnav::prediction::detail
