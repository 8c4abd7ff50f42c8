#pragma once

// The one LBFGS setting of the maximum-likelihood fits (cv/linear growth, SFM FP noise).

#include <ceres/ceres.h>

namespace covnav::prediction::detail {

/// Ceres' line-search solver with LBFGS directions, silent, 500 iterations, tolerances tight
/// enough that the fits stop on convergence (function 1e-12, gradient 1e-10, parameter 1e-12).
inline ceres::GradientProblemSolver::Options lbfgsOptions() {
  ceres::GradientProblemSolver::Options opts;
  opts.line_search_direction_type = ceres::LBFGS;
  opts.max_num_iterations = 500;
  opts.function_tolerance = 1e-12;
  opts.gradient_tolerance = 1e-10;
  opts.parameter_tolerance = 1e-12;
  opts.logging_type = ceres::SILENT;
  return opts;
}

}  // namespace covnav::prediction::detail
