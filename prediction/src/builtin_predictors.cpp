#include "builtin_predictors.h"

#include <cstdio>
#include <memory>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "networks.h"
#include "sfm_registration.h"

namespace covnav::prediction::detail {

namespace {
std::unique_ptr<Predictor> makeKinematic(KinematicMean mean, const PredictorContext& ctx) {
  KinematicOptions opts;
  opts.mean = mean;
  GrowthFitReport rep;
  opts.growth = fitGrowthParams(mean, ctx.train_windows(), &rep);
  const auto& g = opts.growth;
  std::fprintf(stderr,
               "%s %s: growth fit on %zu train samples, NLL %.4f, %s: obs %.4f/%.4f m, vel "
               "%.4f/%.4f m/s + %.4f/%.4f x speed, accel psd %.4f/%.4f m^2/s^3 (long/lat)\n",
               mean == KinematicMean::kConstantVelocity ? "cv" : "linear", ctx.split.c_str(),
               rep.samples, rep.mean_nll, rep.converged ? "converged" : "NOT converged",
               g.obs_noise_long_m, g.obs_noise_lat_m, g.vel_noise_long_mps, g.vel_noise_lat_mps,
               g.vel_noise_per_speed_long, g.vel_noise_per_speed_lat, g.accel_psd_long,
               g.accel_psd_lat);
  return std::make_unique<KinematicPredictor>(opts);
}
}  // namespace

void registerBuiltinPredictors(PredictorRegistry& registry) {
  registry.add({"cv",
                "constant velocity (last displacement), Kalman-style covariance growth fitted by "
                "maximum likelihood on the split's train data",
                false, [](const PredictorContext& ctx) {
                  return makeKinematic(KinematicMean::kConstantVelocity, ctx);
                }});
  registry.add({"linear",
                "least-squares line through the observed track ('Linear'), same covariance model "
                "fitted on train",
                false, [](const PredictorContext& ctx) {
                  return makeKinematic(KinematicMean::kLinearFit, ctx);
                }});
  registerSocialForcePredictors(registry);
  registerCovarianceNetPredictors(registry);
}

}  // namespace covnav::prediction::detail
