#pragma once

#include "covnav/prediction/training.h"

namespace covnav::prediction {
class PredictorRegistry;
namespace detail {
/// The `sfm` trainer (prediction/src/predictors/social_force_training.cpp): fits the SFM
/// coefficients, the growth covariance and the forward-propagation noise toward options.goals on
/// the train part, scores sfm_<goals>, _fp and _fp_q on val, and writes sfm_<goals>_<split>.json.
TrainReport trainSocialForce(const TrainOptions& options);
/// Registers the Social Force Model predictors (sfm_gtgoal, sfm_cvgoal, sfm_fp_gtgoal,
/// sfm_fp_cvgoal, sfm_fp_q_cvgoal); called from registerBuiltinPredictors.
void registerSocialForcePredictors(PredictorRegistry& registry);
}  // namespace detail
}  // namespace covnav::prediction
