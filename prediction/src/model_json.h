#pragma once
// The JSON field lists of the structs that model files hold (private): one list per struct,
// nlohmann's _WITH_DEFAULT type macros, shared by every model file that stores the struct
// (json_fields.h reads sections whose fields are all required).

#include <nlohmann/json.hpp>
#include <string>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/social_force.h"
#include "covnav/prediction/social_force_fit.h"
#include "covnav/prediction/social_force_fp.h"
#include "covnav/prediction/social_force_model.h"
#include "json_fields.h"

namespace covnav::prediction {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GrowthParams, obs_noise_long_m, obs_noise_lat_m,
                                                vel_noise_long_mps, vel_noise_lat_mps,
                                                vel_noise_per_speed_long, vel_noise_per_speed_lat,
                                                accel_psd_long, accel_psd_lat)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GrowthFitReport, samples, mean_nll, iterations,
                                                converged, summary)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SocialForceParams, relaxation_time_s,
                                                repulsion_mps2, repulsion_range_m, anisotropy,
                                                agent_radius_m, obstacle_repulsion_mps2,
                                                obstacle_range_m, max_speed_factor, substeps,
                                                standing_speed_mps, goal_softening_m, cutoff_ranges)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FpNoise, obs_noise_m, accel_psd_long, accel_psd_lat)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SocialForceFitReport, windows_available,
                                                windows_used, targets, initial_cost, final_cost,
                                                ade_initial_m, fde_initial_m, ade_fitted_m,
                                                fde_fitted_m, start_costs, best_start, iterations,
                                                converged, seconds, summary)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FpNoiseFitReport, windows_used, targets, mean_nll_q,
                                                mean_nll_plain, plain_ml_obs_noise_m,
                                                mean_nll_plain_ml, iterations, converged, seconds,
                                                summary)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SfmValidationRow, predictor, ade_m, fde_m, nll,
                                                ppei1, ppei3)

}  // namespace covnav::prediction
