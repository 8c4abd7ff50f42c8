// covnav.NavigationLoop and covnav.NavigationCycle: the robot side of the loop, one cycle per call.
#include <pybind11/stl.h>

#include <mutex>
#include <sstream>

#include "arrays.h"
#include "bindings.h"
#include "covnav/navigation/navigation_loop.h"
#include "options.h"
#include "planner_bindings.h"

namespace covnav::python {

namespace {

/// covnav.NavigationLoop: the loop, and a lock so that calls from several Python threads (which
/// run while a cycle has released the GIL) take turns instead of racing on its state. Each
/// locker releases the GIL first: a thread holding the lock may need the GIL to return.
struct PyLoop {
  std::unique_ptr<navigation::NavigationLoop> loop;
  std::mutex mutex;

  template <typename F>
  auto locked(F&& f) {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex);
    return f(*loop);
  }
};

std::unique_ptr<PyLoop> makeLoop(const planner::PlanningWorld& world, PyPredictor* predictor,
                                 const py::kwargs& kwargs) {
  navigation::NavigationLoopOptions options = loopOptions(kwargs);
  auto l = std::make_unique<PyLoop>();
  auto* online =
      predictor ? dynamic_cast<prediction::OnlinePredictor*>(predictor->predictor.get()) : nullptr;
  if (online) {
    l->loop = std::make_unique<navigation::NavigationLoop>(world, online, std::move(options));
  } else {
    const prediction::Predictor* p = predictor ? predictor->predictor.get() : nullptr;
    l->loop = std::make_unique<navigation::NavigationLoop>(world, p, std::move(options));
  }
  return l;
}

using Loop = navigation::NavigationLoop;

void bindNavigationCycle(py::module_& m) {
  py::class_<navigation::NavigationCycle>(m, "NavigationCycle",
                                          "What one NavigationLoop.cycle() saw and decided.")
      .def_readonly("t_s", &navigation::NavigationCycle::t_s)
      .def_property_readonly(
          "predictions",
          [](const navigation::NavigationCycle& c) { return predictionsDict(c.predictions); })
      .def_property_readonly(
          "observed",
          [](const navigation::NavigationCycle& c) { return c.observation.agents.size(); },
          "How many agents the predictor saw.")
      .def_readonly("plan", &navigation::NavigationCycle::plan)
      .def_readonly("prediction_ms", &navigation::NavigationCycle::prediction_ms)
      .def_readonly("allocation", &navigation::NavigationCycle::allocation);
}

}  // namespace

void bindNavigation(py::module_& m) {
  bindNavigationCycle(m);
  py::class_<PyLoop>(
      m, "NavigationLoop",
      "The robot side of the navigation loop (navigation::NavigationLoop, docs/embedding.md): "
      "tracks in, predictions, a risk-bounded plan, a command out, at the caller's rate. "
      "NavigationLoopOptions and the planner's options as keyword arguments (docs/python.md). "
      "predictor None plans against the static map only. Calls from several threads take turns.")
      .def(py::init(&makeLoop), py::arg("world"), py::arg("predictor") = nullptr,
           py::keep_alive<1, 2>(), py::keep_alive<1, 3>())
      .def_property_readonly("options",
                             [](PyLoop& l) { return loopOptionsDict(l.loop->options()); })
      .def(
          "cycle",
          [](PyLoop& self, const py::object& tracks, const py::object& robot,
             const py::object& goal, const py::object& goal_tolerance) {
            const std::vector<core::AgentTrack> agents = toTracks(tracks);
            const planner::RobotState state = toRobotState(robot, "robot");
            const planner::PlanGoal g = toGoal(goal, goal_tolerance);
            return self.locked([&](Loop& loop) { return loop.cycle(agents, state, g); });
          },
          py::arg("tracks"), py::arg("robot"), py::arg("goal"), py::kw_only(),
          py::arg("goal_tolerance") = 0.3,
          "One cycle at robot's time: tracks as for Predictor.predict (samples at or before "
          "that time), robot (t_s, x_m, y_m, theta_rad, v_mps), goal (x_m, y_m). Cycles come in "
          "time order. The GIL is released while it predicts and plans.")
      .def(
          "watch",
          [](PyLoop& self, const py::object& tracks, double t_s) {
            const std::vector<core::AgentTrack> agents = toTracks(tracks);
            self.locked([&](Loop& loop) { loop.watch(agents, t_s); });
          },
          py::arg("tracks"), py::arg("t_s"),
          "Before the first cycle: what the robot watched of the place at t_s. An online "
          "predictor learns from those predictions' outcomes once their horizon has passed "
          "(NavigationLoop::watch); a no-op for another. Watches come in time order.")
      .def_property_readonly(
          "watched_steps",
          [](PyLoop& self) { return self.locked([](Loop& loop) { return loop.watchedSteps(); }); })
      .def(
          "command_at",
          [](PyLoop& self, const planner::PlanResult& plan, double t_s) {
            const navigation::VelocityCommand c = self.loop->commandAt(plan, t_s);
            return py::make_tuple(c.v_mps, c.omega_rps);
          },
          py::arg("plan"), py::arg("t_s"),
          "The velocity command (v_mps, omega_rps) of plan at time t_s (braking past its end).")
      .def(
          "control_at",
          [](PyLoop& self, const planner::PlanResult& plan, double t_s, const py::object& state) {
            const planner::RobotControl u =
                self.loop->controlAt(plan, t_s, toRobotState(state, "state"));
            return py::make_tuple(u.u0, u.u1);
          },
          py::arg("plan"), py::arg("t_s"), py::arg("state"),
          "The control (a, omega) or (ax, ay) of plan at t_s from state (t_s, x_m, y_m, "
          "theta_rad, v_mps): full braking before its start or after its end.")
      .def(
          "settle",
          [](PyLoop& self, double t_s, double extra_bound) {
            return self.locked([&](Loop& loop) { return loop.settle(t_s, extra_bound); });
          },
          py::arg("t_s"), py::arg("extra_bound") = 0.0,
          "Charges what the robot executed of the last plan up to t_s to the promise; returns "
          "the charge. Call it at the end of a drive.")
      .def_property_readonly(
          "promised",
          [](PyLoop& self) { return self.locked([](Loop& loop) { return loop.promised(); }); },
          "The drive's promise so far: the sum of the charged bounds.")
      .def_property_readonly("revealed_predictions", [](PyLoop& self) {
        return self.locked([](Loop& loop) { return loop.revealedPredictions(); });
      });
}

}  // namespace covnav::python
