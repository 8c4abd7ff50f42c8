#pragma once

namespace covnav::prediction {
class PredictorRegistry;
namespace detail {
/// Registers the Social Force Model predictors (sfm_gtgoal, sfm_cvgoal, sfm_fp_gtgoal,
/// sfm_fp_cvgoal, sfm_fp_q_cvgoal); called from registerBuiltinPredictors.
void registerSocialForcePredictors(PredictorRegistry& registry);
}  // namespace detail
}  // namespace covnav::prediction
