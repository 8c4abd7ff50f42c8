#pragma once

// Where the networks' model files live in a models folder, and which base predictor each
// CovarianceNet variant is trained around; no torch headers.

#include <string>

namespace covnav::prediction::detail {

/// models_dir/goal_<split>.pt
std::string goalModelPath(const std::string& models_dir, const std::string& split);
/// models_dir/<variant>_<split>.pt (variant covnet or covnet_cv).
std::string covnetModelPath(const std::string& models_dir, const std::string& variant,
                            const std::string& split);
/// The registered predictor a CovarianceNet variant is trained around: sfm_goal (covnet,
/// covnet_mix) or cv (covnet_cv); loading checks a file's config.base against it.
std::string covnetVariantBase(const std::string& variant);

}  // namespace covnav::prediction::detail
