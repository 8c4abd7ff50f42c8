#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/prediction/predictor.h"

namespace covnav::python {

namespace py = pybind11;

/// What covnav.Predictor holds: the predictor (an OnlinePredictor adapts as a NavigationLoop
/// reveals outcomes to it, so it is not const here).
struct PyPredictor {
  std::unique_ptr<prediction::Predictor> predictor;
};

/// Tracks from Python: an (N, 4) array of (agent id, t_s, x_m, y_m) rows, or a dict
/// {agent id: (n, 3) array of (t_s, x_m, y_m) rows}. Rows of one agent may come in any order
/// (sorted by time here); ids must be integers. Throws py::value_error for a bad array and
/// covnav::Error for a repeated time of one agent.
std::vector<core::AgentTrack> toTracks(const py::handle& tracks);

/// Predictions as Python receives them: {agent id: covnav.Prediction}, in the predictor's order.
py::dict predictionsDict(std::vector<core::PredictedTrajectory> predictions);
/// The inverse: a dict of covnav.Prediction values or any iterable of them.
std::vector<core::PredictedTrajectory> toPredictions(const py::handle& predictions);

void bindPrediction(py::module_& m);
void bindPlanner(py::module_& m);
void bindNavigation(py::module_& m);

}  // namespace covnav::python
