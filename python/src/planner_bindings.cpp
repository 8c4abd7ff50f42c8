// covnav.PlanningWorld, covnav.Planner, covnav.PlanResult, the disc probability and its bounds.
#include <pybind11/stl.h>

#include <cmath>
#include <mutex>
#include <sstream>

#include "arrays.h"
#include "bindings.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/risk_aware_planner.h"
#include "options.h"
#include "planner_bindings.h"

namespace covnav::python {

namespace {

/// covnav.Planner: one RiskAwarePlanner, planning under its options; plan() calls on one
/// instance from several threads take turns.
struct PyPlanner {
  planner::PlannerOptions options;
  planner::RiskAwarePlanner planner;
  std::mutex mutex;
};

py::dict entries(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::dict>(value)) throw py::value_error(what + ": expected a dict");
  return value.cast<py::dict>();
}

/// The value of `key` in d (required unless a default is given); unknown keys are refused.
struct Keys {
  py::dict d;
  std::string what;
  std::vector<std::string> known;
  py::object get(const std::string& key) const {
    if (!d.contains(key)) throw py::value_error(what + ": missing '" + key + "'");
    return d[key.c_str()];
  }
  bool has(const std::string& key) const { return d.contains(key); }
  void refuseUnknown() const {
    for (const auto& item : d) {
      const std::string key = py::str(item.first);
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw py::value_error(what + ": unknown key '" + key + "' (known: " + list + ")");
      }
    }
  }
};

/// One obstacle as in a scenario file's map.obstacles: a dict with exactly one of the keys
/// circle {center, radius}, box {center, half_extents, yaw = 0}, polygon {vertices},
/// segment {a, b, thickness = 0}.
core::Obstacle toObstacle(const py::handle& value, const std::string& what) {
  const py::dict d = entries(value, what);
  if (d.size() != 1) {
    throw py::value_error(what +
                          ": expected exactly one of the keys circle, box, polygon, segment");
  }
  const auto item = *d.begin();
  const std::string kind = py::str(item.first);
  const std::string w = what + "." + kind;
  if (kind == "circle") {
    const Keys k{entries(item.second, w), w, {"center", "radius"}};
    k.refuseUnknown();
    return core::CircleObstacle{toPoint(k.get("center"), w + ".center"),
                                toFiniteNumber(k.get("radius"), w + ".radius")};
  }
  if (kind == "box") {
    const Keys k{entries(item.second, w), w, {"center", "half_extents", "yaw"}};
    k.refuseUnknown();
    return core::BoxObstacle{toPoint(k.get("center"), w + ".center"),
                             toPoint(k.get("half_extents"), w + ".half_extents"),
                             k.has("yaw") ? toFiniteNumber(k.get("yaw"), w + ".yaw") : 0.0};
  }
  if (kind == "polygon") {
    const Keys k{entries(item.second, w), w, {"vertices"}};
    k.refuseUnknown();
    const DoubleArray v = finiteArray(k.get("vertices"), {-1, 2}, w + ".vertices", "(n, 2)");
    core::PolygonObstacle p;
    for (py::ssize_t i = 0; i < v.shape(0); ++i) p.vertices_m.emplace_back(v.at(i, 0), v.at(i, 1));
    return p;
  }
  if (kind == "segment") {
    const Keys k{entries(item.second, w), w, {"a", "b", "thickness"}};
    k.refuseUnknown();
    return core::SegmentObstacle{
        toPoint(k.get("a"), w + ".a"), toPoint(k.get("b"), w + ".b"),
        k.has("thickness") ? toFiniteNumber(k.get("thickness"), w + ".thickness") : 0.0};
  }
  throw py::value_error(what + ": unknown obstacle '" + kind +
                        "' (known: circle, box, polygon, segment)");
}

std::unique_ptr<planner::PlanningWorld> makeWorld(const py::object& bounds,
                                                  const py::object& obstacles,
                                                  double field_resolution_m) {
  const DoubleArray b =
      finiteArray(bounds, {2, 2}, "bounds", "(2, 2): [[x_min, y_min], [x_max, y_max]] in m");
  const Eigen::Vector2d lo(b.at(0, 0), b.at(0, 1)), hi(b.at(1, 0), b.at(1, 1));
  std::vector<core::Obstacle> list;
  if (!obstacles.is_none()) {
    std::size_t i = 0;
    for (const auto& o : obstacles) {
      list.push_back(toObstacle(o, "obstacles[" + std::to_string(i++) + "]"));
      if (const std::string p = core::validateObstacle(list.back()); !p.empty()) {
        throw py::value_error("obstacles[" + std::to_string(i - 1) + "]: " + p);
      }
    }
  }
  if (const std::string p = planner::PlanningWorld::boundsProblem(lo, hi, field_resolution_m);
      !p.empty()) {
    throw py::value_error("bounds: " + p);
  }
  return std::make_unique<planner::PlanningWorld>(lo, hi, std::move(list), field_resolution_m);
}

py::array statesArray(const std::vector<planner::RobotState>& states) {
  DoubleArray a = newArray({static_cast<py::ssize_t>(states.size()), 5});
  double* o = a.mutable_data();
  for (const auto& s : states) {
    *o++ = s.t_s;
    *o++ = s.x_m;
    *o++ = s.y_m;
    *o++ = s.theta_rad;
    *o++ = s.v_mps;
  }
  return a;
}

py::array controlsArray(const std::vector<planner::RobotControl>& controls) {
  DoubleArray a = newArray({static_cast<py::ssize_t>(controls.size()), 2});
  double* o = a.mutable_data();
  for (const auto& u : controls) {
    *o++ = u.u0;
    *o++ = u.u1;
  }
  return a;
}

py::array vectorArray(const std::vector<double>& values) {
  DoubleArray a = newArray({static_cast<py::ssize_t>(values.size())});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

/// The disc probability or a bound (`method`: the Python function's name), vectorised with NumPy
/// broadcasting over the leading axes of mean (..., 2), cov (..., 2, 2), point (..., 2) and
/// radius (...).
py::object discVectorised(const std::string& method, const py::object& mean, const py::object& cov,
                          const py::object& point, const py::object& radius) {
  const DoubleArray mu = toDoubleArray(mean, "mean");
  const DoubleArray sigma = toDoubleArray(cov, "cov");
  const DoubleArray p = toDoubleArray(point, "point");
  const DoubleArray r = toDoubleArray(radius, "radius");
  if (mu.ndim() < 1 || mu.shape(mu.ndim() - 1) != 2)
    throw py::value_error("mean: expected shape (..., 2)");
  if (sigma.ndim() < 2 || sigma.shape(sigma.ndim() - 1) != 2 || sigma.shape(sigma.ndim() - 2) != 2)
    throw py::value_error("cov: expected shape (..., 2, 2)");
  if (p.ndim() < 1 || p.shape(p.ndim() - 1) != 2)
    throw py::value_error("point: expected shape (..., 2)");
  py::module_ np = py::module_::import("numpy");
  const py::tuple mu_s = py::tuple(mu.attr("shape"));
  const py::tuple sigma_s = py::tuple(sigma.attr("shape"));
  const py::tuple p_s = py::tuple(p.attr("shape"));
  const py::tuple batch = np.attr("broadcast_shapes")(
      mu_s[py::slice(0, mu.ndim() - 1, 1)], sigma_s[py::slice(0, sigma.ndim() - 2, 1)],
      p_s[py::slice(0, p.ndim() - 1, 1)], r.attr("shape"));
  auto flat = [&](const DoubleArray& a, const py::tuple& tail, const char* what) {
    const DoubleArray b = DoubleArray::ensure(
        np.attr("ascontiguousarray")(np.attr("broadcast_to")(a, py::tuple(batch + tail))));
    requireFinite(b, what);
    return b;
  };
  const DoubleArray mu_b = flat(mu, py::make_tuple(2), "mean");
  const DoubleArray sigma_b = flat(sigma, py::make_tuple(2, 2), "cov");
  const DoubleArray p_b = flat(p, py::make_tuple(2), "point");
  const DoubleArray r_b = flat(r, py::tuple(), "radius");
  const py::ssize_t n = r_b.size();
  DoubleArray out = DoubleArray::ensure(np.attr("empty")(batch));
  for (py::ssize_t i = 0; i < n; ++i) {
    const double* m = mu_b.data() + 2 * i;
    const double* s = sigma_b.data() + 4 * i;
    const double* q = p_b.data() + 2 * i;
    Eigen::Matrix2d c;
    c << s[0], s[1], s[2], s[3];
    try {
      const core::Gaussian2 g({m[0], m[1]}, c);
      const Eigen::Vector2d at(q[0], q[1]);
      const double R = r_b.data()[i];
      out.mutable_data()[i] = method == "disc_probability"   ? collision::discProbability(g, at, R)
                              : method == "half_plane_bound" ? collision::halfPlaneBound(g, at, R)
                                                             : collision::annulusBound(g, at, R);
    } catch (const covnav::Error& e) {
      throw py::value_error(std::string(e.what()) + " (element " + std::to_string(i) +
                            " of the broadcast arrays, flat index)");
    }
  }
  if (out.ndim() == 0) return py::float_(out.data()[0]);
  return std::move(out);
}

}  // namespace

planner::RobotState toRobotState(const py::handle& value, const std::string& what) {
  const DoubleArray a = finiteArray(value, {5}, what, "(5,): t_s, x_m, y_m, theta_rad, v_mps");
  const double* d = a.data();
  planner::RobotState s;
  s.t_s = d[0];
  s.x_m = d[1];
  s.y_m = d[2];
  s.theta_rad = d[3];
  s.v_mps = d[4];
  s.vx_mps = s.v_mps * std::cos(s.theta_rad);
  s.vy_mps = s.v_mps * std::sin(s.theta_rad);
  return s;
}

planner::PlanGoal toGoal(const py::handle& goal, const py::handle& tolerance) {
  planner::PlanGoal g{toPoint(goal, "goal"), toFiniteNumber(tolerance, "goal_tolerance")};
  if (!(g.tolerance_m > 0.0)) throw py::value_error("goal_tolerance: expected a distance > 0 m");
  return g;
}

namespace {

/// covnav.disc_probability, half_plane_bound, annulus_bound and restart_random_seed.
void bindPlannerFunctions(py::module_& m) {
  // The exact value and the two bounds: one signature, one vectorised loop.
  const std::vector<std::pair<const char*, const char*>> disc_functions = {
      {"disc_probability",
       "P(|x - point| <= radius) for x ~ N(mean, cov) (collision::discProbability, absolute "
       "error below 1e-9). mean (..., 2) m, cov (..., 2, 2) m^2, point (..., 2) m, radius (...) "
       "m, broadcast against each other; returns an array of the broadcast shape (a float for "
       "scalars)."},
      {"half_plane_bound",
       "The linearized half-plane upper bound of disc_probability (collision::halfPlaneBound); "
       "the same arguments."},
      {"annulus_bound",
       "The Mahalanobis annulus upper bound of disc_probability (collision::annulusBound); the "
       "same arguments."},
  };
  for (const auto& [name, doc] : disc_functions) {
    const std::string method = name;
    m.def(
        name,
        [method](const py::object& mean, const py::object& cov, const py::object& point,
                 const py::object& radius) {
          return discVectorised(method, mean, cov, point, radius);
        },
        py::arg("mean"), py::arg("cov"), py::arg("point"), py::arg("radius"), doc);
  }
  m.def("restart_random_seed", &planner::restartRandomSeed, py::arg("seed"),
        "Restarts OMPL's process-wide stream of seeds (planner::restartRandomSeed): the plans "
        "that follow, under an iteration budget, replay those after any restart with this seed. "
        "Not while another thread plans.");
}

/// covnav.PlanningWorld: bounds and obstacles, immutable.
void bindPlanningWorld(py::module_& m) {
  py::class_<planner::PlanningWorld>(
      m, "PlanningWorld",
      "The static map: bounds [[x_min, y_min], [x_max, y_max]] (m) and obstacles, each a dict "
      "as in a scenario file: {'circle': {'center': [x, y], 'radius': r}}, {'box': {'center', "
      "'half_extents', 'yaw'}}, {'polygon': {'vertices': [[x, y], ...]}}, {'segment': {'a', "
      "'b', 'thickness'}}. Immutable.")
      .def(py::init(&makeWorld), py::arg("bounds"), py::arg("obstacles") = py::none(),
           py::arg("field_resolution_m") = planner::PlanningWorld::kFieldResolutionM)
      .def_property_readonly("bounds", [](const planner::PlanningWorld& w) {
        DoubleArray a = newArray({2, 2});
        auto b = a.mutable_unchecked<2>();
        b(0, 0) = w.lo().x();
        b(0, 1) = w.lo().y();
        b(1, 0) = w.hi().x();
        b(1, 1) = w.hi().y();
        return a;
      });
}

/// covnav.PlanResult: read-only views of a planner::PlanResult, arrays as copies.
void bindPlanResult(py::module_& m) {
  py::class_<planner::PlanResult>(
      m, "PlanResult",
      "One plan (planner::PlanResult). trajectory (M, 5): t_s, x_m, y_m, theta_rad, v_mps at "
      "every propagation step from the start; controls (M - 1, 2): (a, omega) (unicycle) or "
      "(ax, ay), controls[i] held from trajectory[i] to trajectory[i + 1]; risk_per_step (M - 1,).")
      .def_property_readonly("status",
                             [](const planner::PlanResult& r) { return planStatusName(r.status); })
      .def_readonly("message", &planner::PlanResult::message)
      .def_readonly("delta", &planner::PlanResult::delta)
      .def_property_readonly("safe", &planner::PlanResult::safe)
      .def_property_readonly("trajectory",
                             [](const planner::PlanResult& r) { return statesArray(r.trajectory); })
      .def_property_readonly(
          "trajectory_before_refinement",
          [](const planner::PlanResult& r) { return statesArray(r.trajectory_before_refinement); })
      .def_property_readonly("controls",
                             [](const planner::PlanResult& r) { return controlsArray(r.controls); })
      .def_readonly("risk_joint", &planner::PlanResult::risk_joint)
      .def_property_readonly(
          "risk_per_step",
          [](const planner::PlanResult& r) { return vectorArray(r.risk_per_step); })
      .def_readonly("risk_estimate", &planner::PlanResult::risk_estimate)
      .def_readonly("risk_model", &planner::PlanResult::risk_model)
      .def_readonly("risk_temporal", &planner::PlanResult::risk_temporal)
      .def_readonly("cost_before_refinement", &planner::PlanResult::cost_before_refinement)
      .def_readonly("cost_after", &planner::PlanResult::cost_after)
      .def_readonly("refined", &planner::PlanResult::refined)
      .def_readonly("iterations", &planner::PlanResult::iterations)
      .def_property_readonly("timings",
                             [](const planner::PlanResult& r) {
                               py::dict d;
                               d["setup_ms"] = r.timings.setup_ms;
                               d["search_ms"] = r.timings.search_ms;
                               d["first_solution_ms"] = r.timings.first_solution_ms;
                               d["refine_ms"] = r.timings.refine_ms;
                               d["total_ms"] = r.timings.total_ms;
                               d["wall_total_ms"] = r.timings.wall_total_ms;
                               return d;
                             })
      .def("to_json", &planner::planResultToJson,
           "The result as JSON, as `covnav plan` writes plan.json.")
      .def("__repr__", [](const planner::PlanResult& r) {
        std::ostringstream os;
        os << "PlanResult(status='" << planStatusName(r.status)
           << "', states=" << r.trajectory.size() << ", risk_joint=" << r.risk_joint << ")";
        return os.str();
      });
}

/// covnav.Planner: a RiskAwarePlanner under keyword options; plan() releases the GIL.
void bindPlannerClass(py::module_& m) {
  py::class_<PyPlanner>(m, "Planner",
                        "The risk-aware planner (planner::RiskAwarePlanner) under PlannerOptions "
                        "given as keyword arguments (docs/python.md).")
      .def(py::init([](const py::kwargs& kwargs) {
        auto p = std::make_unique<PyPlanner>();
        p->options = plannerOptions(kwargs);
        return p;
      }))
      .def_property_readonly("options",
                             [](const PyPlanner& p) { return plannerOptionsDict(p.options); })
      .def(
          "plan",
          [](PyPlanner& self, const py::object& start, const py::object& goal,
             const py::object& predictions, const planner::PlanningWorld& world,
             const py::object& goal_tolerance) {
            const planner::RobotState s = toRobotState(start, "start");
            const planner::PlanGoal g = toGoal(goal, goal_tolerance);
            const std::vector<core::PredictedTrajectory> preds = toPredictions(predictions);
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(self.mutex);
            return self.planner.plan(s, g, preds, world, self.options);
          },
          py::arg("start"), py::arg("goal"), py::arg("predictions"), py::arg("world"),
          py::kw_only(), py::arg("goal_tolerance") = 0.3,
          "Plans from start (t_s, x_m, y_m, theta_rad, v_mps; t_s on the predictions' clock) to "
          "the disc of goal_tolerance m around goal (x_m, y_m) among predictions ({agent id: "
          "Prediction}, a list of them, or None) in world. Every planning outcome is a status; "
          "raises ValueError for invalid input. The GIL is released while it plans.");
}

}  // namespace

void bindPlanner(py::module_& m) {
  bindPlannerFunctions(m);
  bindPlanningWorld(m);
  // PlanResult before Planner: plan()'s signature names the type it returns.
  bindPlanResult(m);
  bindPlannerClass(m);
}

}  // namespace covnav::python
