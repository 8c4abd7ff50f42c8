#pragma once

#include <string>
#include <vector>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// A fitted cv or linear model file (models/cv_<set>.json, models/linear_<set>.json): the
/// covariance growth fitted offline by maximum likelihood on the set's train part
/// (`covnav train cv|linear --split SET`), so the predictor is built from the file alone.
struct KinematicModel {
  static constexpr int kFormatVersion = 1;
  KinematicMean mean = KinematicMean::kConstantVelocity;
  std::string split = "all5";  ///< the model set it was fitted on
  double dt_s = 0.4;
  std::string training_command;
  KinematicOptions options;  ///< options.mean == mean
  GrowthFitReport fit;
  std::string validate() const;
};

/// "cv" or "linear".
std::string kinematicModelName(KinematicMean mean);
/// <models_dir>/<cv|linear>_<set>.json
std::string kinematicModelPath(const std::string& models_dir, KinematicMean mean,
                               const std::string& model_set);

/// Fits the growth of `mean` on the windows (fitGrowthParams) and returns the model to save.
KinematicModel fitKinematicModel(KinematicMean mean, const std::string& model_set,
                                 const std::vector<Window>& train_windows);

/// Writes the model atomically (a temporary file, then a rename). Throws covnav::Error naming
/// the file on failure or an invalid model.
void saveKinematicModel(const KinematicModel& model, const std::string& path);
/// Reads and checks a model file (format, version, kind, set, values). Throws covnav::Error
/// naming the file and saying how to regenerate it when it is missing or wrong.
KinematicModel loadKinematicModel(const std::string& path, KinematicMean expected_mean,
                                  const std::string& expected_set);

}  // namespace covnav::prediction
