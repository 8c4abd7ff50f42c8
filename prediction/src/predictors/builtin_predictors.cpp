#include "predictors/builtin_predictors.h"

#include <memory>

#include "calibration/calibrated_predictors.h"
#include "covnav/prediction/kinematic_model.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "networks/learned_baselines.h"
#include "networks/networks.h"
#include "predictors/sfm_registration.h"

namespace covnav::prediction::detail {

namespace {
std::unique_ptr<Predictor> makeKinematic(KinematicMean mean, const PredictorConfig& config) {
  const KinematicModel model = loadKinematicModel(
      kinematicModelPath(config.models_dir, mean, config.model_set), mean, config.model_set);
  return std::make_unique<KinematicPredictor>(model.options);
}
}  // namespace

NetworkBackend networkBackendFor(const PredictorOptions& options) {
  if (options.network_backend == "eigen") return NetworkBackend::kEigen;
  if (options.network_backend == "libtorch") return NetworkBackend::kLibtorch;
  return defaultNetworkBackend();
}

void registerBuiltinPredictors(PredictorRegistry& registry) {
  registry.add({"cv",
                "constant velocity (last displacement), Kalman-style covariance growth fitted by "
                "maximum likelihood on the set's train data (models/cv_<set>.json)",
                false,
                [](const PredictorConfig& config) {
                  return makeKinematic(KinematicMean::kConstantVelocity, config);
                },
                {"cv_<set>.json"}});
  registry.add({"linear",
                "least-squares line through the observed track ('Linear'), same covariance model "
                "fitted on train (models/linear_<set>.json)",
                false,
                [](const PredictorConfig& config) {
                  return makeKinematic(KinematicMean::kLinearFit, config);
                },
                {"linear_<set>.json"}});
  registerSocialForcePredictors(registry);
  registerCovarianceNetPredictors(registry);
  registerCovNetMixPredictor(registry);
  registerCalibratedPredictors(registry);
  registerLearnedBaselinePredictors(registry);
}

}  // namespace covnav::prediction::detail
