#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "covnav/planner/risk_aware_planner.h"

namespace covnav::python {

namespace py = pybind11;

/// A robot state from (t_s, x_m, y_m, theta_rad, v_mps), a row of PlanResult.trajectory; the
/// double integrator's (vx, vy) follow from heading and speed.
planner::RobotState toRobotState(const py::handle& value, const std::string& what);
/// The goal disc from (x_m, y_m) and a tolerance > 0 m.
planner::PlanGoal toGoal(const py::handle& goal, const py::handle& tolerance);

}  // namespace covnav::python
