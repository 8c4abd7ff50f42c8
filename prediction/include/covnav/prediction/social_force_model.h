#pragma once

#include <string>
#include <vector>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/social_force.h"
#include "covnav/prediction/social_force_fit.h"
#include "covnav/prediction/social_force_fp.h"

namespace covnav::prediction {

/// One validation figure written by the trainer (the SFM predictors on the split's val part).
struct SfmValidationRow {
  std::string predictor;
  double ade_m = 0.0, fde_m = 0.0, nll = 0.0, ppei1 = 0.0, ppei3 = 0.0;  ///< PPEI in [0, 1]
};

/// Everything a fitted SFM file (models/sfm_<goals>_<split>.json) holds: the SFM parameters,
/// the growth covariance around its mean and the FP noise, all fitted on the split's train
/// part with the same goals, plus the metadata checked on load.
struct SocialForceModel {
  static constexpr int kFormatVersion = 1;
  std::string goals = "gt";  ///< goal source of the fit: gt, cv or transformer
  std::string split = "eth";
  double dt_s = 0.4;
  int obs_len = 8;
  int pred_len = 12;
  std::string training_command;
  SocialForceParams params;
  GrowthParams growth;
  FpNoise fp_noise;    ///< plain FP (its process-noise PSDs are 0)
  FpNoise fp_q_noise;  ///< FP + Q
  SocialForceFitReport fit;
  GrowthFitReport growth_fit;
  FpNoiseFitReport fp_fit;
  std::vector<SfmValidationRow> validation;

  /// Empty when every field is valid, else what is wrong.
  std::string validate() const;
};

/// <models_dir>/sfm_<goals>_<split>.json
std::string socialForceModelPath(const std::string& models_dir, const std::string& goals,
                                 const std::string& split);

/// Writes the model as JSON through a temporary file and a rename (a crash never leaves a
/// half-written file in place). Throws covnav::Error naming the file on failure.
void saveSocialForceModel(const SocialForceModel& model, const std::string& path);

/// Reads and checks a model file: format name and version, the expected split and goals (empty
/// = any), dt and the parameters. Throws covnav::Error naming the file and saying what to do
/// when it is missing, truncated, not JSON, of another format, version, split or goals, or holds
/// invalid values.
SocialForceModel loadSocialForceModel(const std::string& path, const std::string& expected_split,
                                      const std::string& expected_goals);

}  // namespace covnav::prediction
