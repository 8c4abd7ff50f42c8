// `covnav train sfm --split SPLIT --goals gt|cv|transformer`: fits the Social Force Model, the
// growth covariance around its mean and the forward-propagation noise on the split's train part,
// scores the SFM predictors on its val part and writes models/sfm_<goals>_<split>.json.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "covnav/core/error.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/social_force_fit.h"
#include "covnav/prediction/social_force_model.h"
#include "covnav/prediction/social_force_predictor.h"
#include "covnav/prediction/splits.h"

namespace covnav::apps {

namespace {

namespace pred = covnav::prediction;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string trainingCommand(const TrainArgs& args) {
  std::string s = "covnav train sfm --split " + args.split + " --goals " + args.goals;
  if (!args.data.empty()) s += " --data " + args.data;
  if (!args.models.empty()) s += " --models " + args.models;
  if (args.epochs > 0) s += " --epochs " + std::to_string(args.epochs);
  return s;
}

/// Scores one SFM predictor built from the in-memory model on the val windows.
pred::SfmValidationRow validate(const std::string& label, const pred::SocialForceModel& model,
                                pred::SfmCovariance covariance, const pred::PredictorConfig& config,
                                const std::vector<pred::Window>& val, bool progress) {
  std::unique_ptr<pred::Predictor> p;
  if (model.goals == "gt") {
    p = std::make_unique<pred::SocialForceOracle>(label, model, covariance);
  } else {
    p = std::make_unique<pred::SocialForcePredictor>(
        label, model, covariance, pred::createGoalPredictor(model.goals, config));
  }
  pred::EvaluationOptions eo;
  eo.progress = progress;
  eo.label = label + " on " + config.model_set + " val";
  pred::MetricsOptions mo;
  mo.bootstrap_replicates = 10;  // point estimates only
  const auto r = pred::computeMetrics(pred::scoreWindows(*p, val, eo), mo);
  return {label, r.ade, r.fde, r.nll, r.ppei1, r.ppei3};
}

}  // namespace

int runTrainSfm(const TrainArgs& args) {
  if (args.resume) {
    std::cerr << "covnav train sfm: --resume has no effect (the fit keeps no checkpoints; it "
                 "takes minutes and is rerun from the start)\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const bool progress = !args.no_progress;
  const std::string root = dataRootFromFlag(args.data);
  const std::string models = pred::resolveModelsDir(args.models);
  pred::PredictorConfig config;
  config.models_dir = models;
  config.model_set = args.split;
  config.options.seed = args.seed;
  std::unique_ptr<pred::GoalPredictor> goals;
  if (args.goals != "gt") goals = pred::createGoalPredictor(args.goals, config);
  const auto train = pred::trainingWindows(root, args.split, "train");
  const auto val = pred::trainingWindows(root, args.split, "val");
  std::cerr << "sfm " << args.split << " (goals " << args.goals << "): " << train.size()
            << " train windows, " << val.size() << " val windows\n";

  pred::SocialForceFitOptions fo;
  fo.progress = progress;
  if (args.epochs > 0) fo.max_iterations = args.epochs;
  const auto fit = pred::fitSocialForce(train, goals.get(), fo);
  const auto& p = fit.params;
  const auto& r = fit.report;
  for (std::size_t i = 0; i < r.start_costs.size(); ++i) {
    std::fprintf(stderr, "sfm fit: start %zu final cost %.6f%s\n", i, r.start_costs[i],
                 static_cast<int>(i) == r.best_start ? " (best)" : "");
  }
  std::fprintf(stderr,
               "sfm fit: %zu of %zu windows, %zu targets, %d iterations (%s), %.1f s: tau %.4f s, "
               "A %.4f m/s^2, B %.4f m, lambda %.4f; train ADE/FDE %.3f/%.3f m -> %.3f/%.3f m\n",
               r.windows_used, r.windows_available, r.targets, r.iterations,
               r.converged ? "converged" : "not converged", r.seconds, p.relaxation_time_s,
               p.repulsion_mps2, p.repulsion_range_m, p.anisotropy, r.ade_initial_m,
               r.fde_initial_m, r.ade_fitted_m, r.fde_fitted_m);

  pred::SocialForceModel model;
  model.goals = args.goals;
  model.split = args.split;
  model.training_command = trainingCommand(args);
  model.params = fit.params;
  model.fit = fit.report;
  const auto growth_start = std::chrono::steady_clock::now();
  model.growth = pred::fitSocialForceGrowth(fit.params, train, goals.get(), fo.growth_max_windows,
                                            &model.growth_fit);
  std::fprintf(stderr, "growth fit: %zu samples, NLL %.4f, %.1f s\n", model.growth_fit.samples,
               model.growth_fit.mean_nll, secondsSince(growth_start));
  const auto noise = pred::fitFpNoise(fit.params, train, goals.get(), fo.noise_max_windows);
  model.fp_noise = noise.plain;
  model.fp_q_noise = noise.with_q;
  model.fp_fit = noise.report;
  std::fprintf(stderr,
               "fp noise fit: %zu targets, %.1f s: obs noise %.4f m, accel psd %.4f/%.4f m^2/s^3 "
               "long/lat; NLL FP+Q %.4f, plain FP %.4f (plain FP's own ML obs noise %.4f m, NLL "
               "%.4f)\n",
               noise.report.targets, noise.report.seconds, noise.with_q.obs_noise_m,
               noise.with_q.accel_psd_long, noise.with_q.accel_psd_lat, noise.report.mean_nll_q,
               noise.report.mean_nll_plain, noise.report.plain_ml_obs_noise_m,
               noise.report.mean_nll_plain_ml);

  const std::string prefix = "sfm_" + args.goals;
  model.validation.push_back(
      validate(prefix, model, pred::SfmCovariance::kGrowth, config, val, progress));
  model.validation.push_back(validate(
      prefix + "_fp", model, pred::SfmCovariance::kForwardPropagation, config, val, progress));
  model.validation.push_back(validate(
      prefix + "_fp_q", model, pred::SfmCovariance::kForwardPropagationQ, config, val, progress));
  for (const auto& v : model.validation) {
    std::fprintf(stderr,
                 "val %-16s ADE %.3f m  FDE %.3f m  NLL %.3f  PPEI1 %.1f %%  PPEI3 %.1f %%\n",
                 v.predictor.c_str(), v.ade_m, v.fde_m, v.nll, 100 * v.ppei1, 100 * v.ppei3);
  }
  const std::string path = pred::socialForceModelPath(models, args.goals, args.split);
  pred::saveSocialForceModel(model, path);
  std::printf("wrote %s (%.1f s in all)\n", path.c_str(), secondsSince(start));
  return 0;
}

}  // namespace covnav::apps
