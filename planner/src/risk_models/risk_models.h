#pragma once

// What the risk models of this folder share for reading their specs (registry.cpp).

#include <string>

#include "covnav/core/error.h"

namespace covnav::planner::detail {

/// The number after `prefix` in spec ("margin:0.3" -> 0.3), NaN when the rest is not one whole
/// number.
double numberAfter(const std::string& spec, const std::string& prefix);

/// The error for a spec no model reads, listing the known ones.
Error unknownRiskModel(const std::string& spec);

}  // namespace covnav::planner::detail
