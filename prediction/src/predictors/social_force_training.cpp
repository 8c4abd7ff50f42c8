// The Social Force Model trainer (`covnav train sfm`): fits the SFM coefficients, the growth
// covariance around its mean and the forward-propagation noise on a split's train part, scores
// the SFM predictors on its val part and writes models/sfm_<goals>_<split>.json.
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "covnav/core/error.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/social_force_fit.h"
#include "covnav/prediction/social_force_model.h"
#include "covnav/prediction/social_force_predictor.h"
#include "covnav/prediction/splits.h"
#include "predictors/sfm_registration.h"

namespace covnav::prediction::detail {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Scores one SFM predictor built from the in-memory model on the val windows.
SfmValidationRow validateSfm(const std::string& label, const SocialForceModel& model,
                             SfmCovariance covariance, const PredictorConfig& config,
                             const std::vector<Window>& val, bool progress) {
  std::unique_ptr<Predictor> p;
  if (model.goals == "gt") {
    p = std::make_unique<SocialForceOracle>(label, model, covariance);
  } else {
    p = std::make_unique<SocialForcePredictor>(label, model, covariance,
                                               createGoalPredictor(model.goals, config));
  }
  EvaluationOptions eo;
  eo.progress = progress;
  eo.label = label + " on " + config.model_set + " val";
  MetricsOptions mo;
  mo.bootstrap_replicates = 10;  // point estimates only
  const auto r = computeMetrics(scoreWindows(*p, val, eo), mo);
  return {label, r.ade, r.fde, r.nll, r.ppei1, r.ppei3};
}

/// Prints each start's final cost and returns the fit's summary line (its windows, iterations,
/// parameters and train displacement errors), printed too.
std::string reportFit(const SocialForceFit& fit) {
  const auto& p = fit.params;
  const auto& r = fit.report;
  for (std::size_t i = 0; i < r.start_costs.size(); ++i) {
    std::fprintf(stderr, "sfm fit: start %zu final cost %.6f%s\n", i, r.start_costs[i],
                 static_cast<int>(i) == r.best_start ? " (best)" : "");
  }
  char fit_line[512];
  std::snprintf(fit_line, sizeof fit_line,
                "sfm fit: %zu of %zu windows, %zu targets, %d iterations (%s), %.1f s: tau %.4f "
                "s, A %.4f m/s^2, B %.4f m, lambda %.4f; train ADE/FDE %.3f/%.3f m -> %.3f/%.3f m",
                r.windows_used, r.windows_available, r.targets, r.iterations,
                r.converged ? "converged" : "not converged", r.seconds, p.relaxation_time_s,
                p.repulsion_mps2, p.repulsion_range_m, p.anisotropy, r.ade_initial_m,
                r.fde_initial_m, r.ade_fitted_m, r.fde_fitted_m);
  std::fprintf(stderr, "%s\n", fit_line);
  return fit_line;
}

/// Fits the growth covariance and the forward-propagation noise around the fitted SFM's mean
/// into model, printing a line for each.
void fitCovariances(const SocialForceFit& fit, const std::vector<Window>& train,
                    const GoalPredictor* goals, const SocialForceFitOptions& fo,
                    SocialForceModel& model) {
  const auto growth_start = std::chrono::steady_clock::now();
  model.growth =
      fitSocialForceGrowth(fit.params, train, goals, fo.growth_max_windows, &model.growth_fit);
  std::fprintf(stderr, "growth fit: %zu samples, NLL %.4f, %.1f s\n", model.growth_fit.samples,
               model.growth_fit.mean_nll, secondsSince(growth_start));
  const auto noise = fitFpNoise(fit.params, train, goals, fo.noise_max_windows);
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
}

/// The training summary: the fit line, then one line per validated predictor.
std::string trainingSummary(const std::string& fit_line, const SocialForceModel& model) {
  std::ostringstream summary;
  summary << fit_line;
  for (const auto& v : model.validation) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "val %-16s ADE %.3f m  FDE %.3f m  NLL %.3f  PPEI1 %.1f %%  PPEI3 %.1f %%",
                  v.predictor.c_str(), v.ade_m, v.fde_m, v.nll, 100 * v.ppei1, 100 * v.ppei3);
    summary << "\n" << line;
  }
  return summary.str();
}

}  // namespace

TrainReport trainSocialForce(const TrainOptions& o) {
  if (o.resume) {
    std::fprintf(stderr,
                 "train sfm: resuming has no effect (the fit keeps no checkpoints; it takes "
                 "minutes and is rerun from the start)\n");
  }
  const auto start = std::chrono::steady_clock::now();
  PredictorConfig config;
  config.models_dir = o.models_dir;
  config.model_set = o.split;
  config.options.seed = o.seed;
  std::unique_ptr<GoalPredictor> goals;
  if (o.goals != "gt") goals = createGoalPredictor(o.goals, config);
  const auto train = trainingWindows(o.data_root, o.split, "train");
  const auto val = trainingWindows(o.data_root, o.split, "val");
  std::fprintf(stderr, "sfm %s (goals %s): %zu train windows, %zu val windows\n", o.split.c_str(),
               o.goals.c_str(), train.size(), val.size());

  SocialForceFitOptions fo;
  fo.progress = o.progress;
  if (o.epochs > 0) fo.max_iterations = o.epochs;
  const auto fit = fitSocialForce(train, goals.get(), fo);
  const std::string fit_line = reportFit(fit);

  SocialForceModel model;
  model.goals = o.goals;
  model.split = o.split;
  model.training_command = o.command;
  model.params = fit.params;
  model.fit = fit.report;
  fitCovariances(fit, train, goals.get(), fo, model);

  const std::string prefix = "sfm_" + o.goals;
  model.validation.push_back(
      validateSfm(prefix, model, SfmCovariance::kGrowth, config, val, o.progress));
  model.validation.push_back(validateSfm(prefix + "_fp", model, SfmCovariance::kForwardPropagation,
                                         config, val, o.progress));
  model.validation.push_back(validateSfm(
      prefix + "_fp_q", model, SfmCovariance::kForwardPropagationQ, config, val, o.progress));
  TrainReport rep;
  rep.model_path = socialForceModelPath(o.models_dir, o.goals, o.split);
  saveSocialForceModel(model, rep.model_path);
  rep.epochs_run = fit.report.iterations;
  rep.best_val = model.validation.front().nll;
  rep.val_metric = "val NLL of " + prefix + " (nats per 2-D point)";
  rep.seconds = secondsSince(start);
  rep.summary = trainingSummary(fit_line, model);
  return rep;
}

}  // namespace covnav::prediction::detail
