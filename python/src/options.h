#pragma once

#include <pybind11/pybind11.h>

#include "covnav/navigation/navigation_loop.h"
#include "covnav/planner/risk_aware_planner.h"

namespace covnav::python {

namespace py = pybind11;

/// planner::PlannerOptions from keyword arguments named after its fields (nested ones flattened:
/// robot_radius_m, risk_model, proximity_weight_s, ...; docs/python.md lists them), defaults for
/// the rest, then PlannerOptions::validate(). Throws py::type_error for an unknown keyword (the
/// message lists the known ones), py::value_error for a value of the wrong type or one that
/// validate() refuses (its message).
planner::PlannerOptions plannerOptions(const py::kwargs& kwargs);

/// navigation::NavigationLoopOptions from keyword arguments: the loop's own fields (period_s,
/// presence_s, risk_budget, controller, ...) and every keyword of plannerOptions() for its
/// planner; then NavigationLoopOptions::validate().
navigation::NavigationLoopOptions loopOptions(const py::kwargs& kwargs);

/// The options as a dict of the same keywords (what plannerOptions() reads back).
py::dict plannerOptionsDict(const planner::PlannerOptions& options);
py::dict loopOptionsDict(const navigation::NavigationLoopOptions& options);

}  // namespace covnav::python
