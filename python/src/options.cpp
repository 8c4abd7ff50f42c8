#include "options.h"

#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "arrays.h"
#include "covnav/core/error.h"

namespace covnav::python {

namespace {

/// One keyword: how it is read into and out of the options struct T.
template <typename T>
struct Field {
  const char* name;
  std::function<void(T&, const py::handle&)> set;
  std::function<py::object(const T&)> get;
};

/// A field of type V reached through `member` (a function returning a reference into T).
template <typename T, typename V, typename Member>
Field<T> field(const char* name, Member member) {
  return {name,
          [name, member](T& t, const py::handle& value) {
            V& target = member(t);
            if constexpr (std::is_same_v<V, bool>) {
              if (!py::isinstance<py::bool_>(value))
                throw py::value_error(std::string(name) + ": expected True or False");
              target = value.cast<bool>();
            } else if constexpr (std::is_same_v<V, std::string>) {
              if (!py::isinstance<py::str>(value))
                throw py::value_error(std::string(name) + ": expected a string");
              target = value.cast<std::string>();
            } else if constexpr (std::is_integral_v<V>) {
              if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
                throw py::value_error(std::string(name) + ": expected an integer");
              const long long x = value.cast<long long>();
              if (x < 0 && std::is_unsigned_v<V>)
                throw py::value_error(std::string(name) + ": expected an integer >= 0, got " +
                                      std::to_string(x));
              target = static_cast<V>(x);
            } else {
              // Non-finite numbers reach validate(), whose message names the bound.
              if (py::isinstance<py::bool_>(value) ||
                  !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                    py::hasattr(value, "__float__")) ||
                  py::isinstance<py::str>(value))
                throw py::value_error(std::string(name) + ": expected a number");
              target = value.cast<double>();
            }
          },
          [member](const T& t) { return py::cast(member(const_cast<T&>(t))); }};
}

/// A string keyword read by a C++ parser (which throws covnav::Error for a bad value) and
/// written back by its name function.
template <typename T>
Field<T> parsedField(const char* name, std::function<void(T&, const std::string&)> parse,
                     std::function<std::string(const T&)> name_of) {
  return {name,
          [name, parse](T& t, const py::handle& value) {
            if (!py::isinstance<py::str>(value))
              throw py::value_error(std::string(name) + ": expected a string");
            parse(t, value.cast<std::string>());
          },
          [name_of](const T& t) { return py::cast(name_of(t)); }};
}

#define COVNAV_FIELD(T, V, name, expr) field<T, V>(name, [](T& o) -> V& { return o.expr; })

std::vector<Field<planner::PlannerOptions>> plannerFields() {
  using O = planner::PlannerOptions;
  std::vector<Field<O>> f = {
      COVNAV_FIELD(O, double, "delta", delta),
      COVNAV_FIELD(O, double, "horizon_s", horizon_s),
      COVNAV_FIELD(O, std::string, "algorithm", algorithm),
      COVNAV_FIELD(O, double, "deadline_ms", deadline_ms),
      COVNAV_FIELD(O, bool, "cpu_time_budget", cpu_time_budget),
      COVNAV_FIELD(O, std::size_t, "iterations", iterations),
      COVNAV_FIELD(O, bool, "refine", refine),
      COVNAV_FIELD(O, double, "refine_fraction", refine_fraction),
      COVNAV_FIELD(O, int, "refine_iterations", refine_iterations),
      COVNAV_FIELD(O, double, "propagation_step_s", propagation_step_s),
      COVNAV_FIELD(O, double, "integration_step_s", integration_step_s),
      COVNAV_FIELD(O, unsigned, "min_control_steps", min_control_steps),
      COVNAV_FIELD(O, unsigned, "max_control_steps", max_control_steps),
      COVNAV_FIELD(O, double, "risk_weight", risk_weight),
      COVNAV_FIELD(O, double, "effort_weight", effort_weight),
      COVNAV_FIELD(O, double, "goal_bias", goal_bias),
      COVNAV_FIELD(O, double, "commitment_s", commitment_s),
      COVNAV_FIELD(O, double, "arc_candidates_s", arc_candidates_s),
      COVNAV_FIELD(O, bool, "geodesic_cost_to_go", geodesic_cost_to_go),
      COVNAV_FIELD(O, double, "commit_s", commit_s),
      COVNAV_FIELD(O, double, "executed_delta", executed_delta),
      COVNAV_FIELD(O, double, "executed_s", executed_s),
      COVNAV_FIELD(O, std::uint32_t, "seed", seed),
      COVNAV_FIELD(O, double, "robot_radius_m", robot.radius_m),
      COVNAV_FIELD(O, double, "max_speed_mps", robot.max_speed_mps),
      COVNAV_FIELD(O, double, "max_accel_mps2", robot.max_accel_mps2),
      COVNAV_FIELD(O, double, "max_yaw_rate_rps", robot.max_yaw_rate_rps),
      COVNAV_FIELD(O, double, "pedestrian_radius_m", risk.pedestrian_radius_m),
      COVNAV_FIELD(O, double, "max_pedestrian_speed_mps", risk.max_pedestrian_speed_mps),
      COVNAV_FIELD(O, double, "screen_probability", risk.screen_probability),
      COVNAV_FIELD(O, double, "proximity_weight_s", proximity.weight_s),
      COVNAV_FIELD(O, double, "proximity_range_m", proximity.range_m),
      COVNAV_FIELD(O, double, "appearance_weight_s", appearance.weight_s),
      COVNAV_FIELD(O, double, "appearance_pedestrian_speed_mps", appearance.pedestrian_speed_mps),
      COVNAV_FIELD(O, double, "appearance_reaction_s", appearance.reaction_s),
  };
  // The names the C++ parsers read: "unicycle" | "double_integrator", "chance" | "margin:M" |
  // "set:A", "any" | "shared-draw"; their errors become ValueError with the same message.
  f.push_back(parsedField<O>(
      "robot_kind", [](O& o, const std::string& v) { o.robot.kind = planner::parseRobotKind(v); },
      [](const O& o) { return planner::robotKindName(o.robot.kind); }));
  f.push_back(parsedField<O>(
      "risk_model", [](O& o, const std::string& v) { o.risk.parseModel(v); },
      [](const O& o) { return o.risk.modelName(); }));
  f.push_back(parsedField<O>(
      "risk_temporal", [](O& o, const std::string& v) { o.risk.parseTemporal(v); },
      [](const O& o) { return o.risk.temporalName(); }));
  return f;
}

std::vector<Field<navigation::NavigationLoopOptions>> loopFields() {
  using O = navigation::NavigationLoopOptions;
  std::vector<Field<O>> f = {
      COVNAV_FIELD(O, double, "period_s", period_s),
      COVNAV_FIELD(O, double, "prediction_dt_s", prediction_dt_s),
      COVNAV_FIELD(O, int, "history_steps", history_steps),
      COVNAV_FIELD(O, int, "horizon_steps", horizon_steps),
      COVNAV_FIELD(O, double, "presence_s", presence_s),
      COVNAV_FIELD(O, double, "risk_budget", risk_budget),
      COVNAV_FIELD(O, double, "budget_pace", budget_pace),
      COVNAV_FIELD(O, double, "budget_plan_delta", budget_plan_delta),
      COVNAV_FIELD(O, bool, "reveal_complete_only", reveal_complete_only),
      COVNAV_FIELD(O, bool, "reveal_each_step", reveal_each_step),
  };
  f.push_back(parsedField<O>(
      "controller", [](O& o, const std::string& v) { o.controller.name = v; },
      [](const O& o) { return o.controller.name; }));
  f.push_back({"controller_params",
               [](O& o, const py::handle& v) {
                 if (!py::isinstance<py::dict>(v))
                   throw py::value_error("controller_params: expected a dict of name: number");
                 o.controller.params.clear();
                 for (const auto& item : v.cast<py::dict>()) {
                   const std::string key = py::str(item.first);
                   o.controller.params[key] =
                       toFiniteNumber(item.second, "controller_params['" + key + "']");
                 }
               },
               [](const O& o) { return py::cast(o.controller.params); }});
  // The planner's keywords, for options.planner.
  for (auto& p : plannerFields()) {
    f.push_back({p.name, [set = p.set](O& o, const py::handle& v) { set(o.planner, v); },
                 [get = p.get](const O& o) { return get(o.planner); }});
  }
  return f;
}

#undef COVNAV_FIELD

template <typename T>
std::string knownNames(const std::vector<Field<T>>& fields) {
  std::string names;
  for (const auto& f : fields) names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

template <typename T>
T readOptions(const py::kwargs& kwargs, const std::vector<Field<T>>& fields) {
  T options;
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    const Field<T>* match = nullptr;
    for (const auto& f : fields) {
      if (key == f.name) match = &f;
    }
    if (!match) {
      throw py::type_error("unknown option '" + key + "' (known: " + knownNames(fields) + ")");
    }
    match->set(options, item.second);
  }
  if (const std::string problem = options.validate(); !problem.empty()) {
    throw py::value_error(problem);
  }
  return options;
}

template <typename T>
py::dict optionsDict(const T& options, const std::vector<Field<T>>& fields) {
  py::dict d;
  for (const auto& f : fields) d[f.name] = f.get(options);
  return d;
}

}  // namespace

planner::PlannerOptions plannerOptions(const py::kwargs& kwargs) {
  return readOptions(kwargs, plannerFields());
}

navigation::NavigationLoopOptions loopOptions(const py::kwargs& kwargs) {
  return readOptions(kwargs, loopFields());
}

py::dict plannerOptionsDict(const planner::PlannerOptions& options) {
  return optionsDict(options, plannerFields());
}

py::dict loopOptionsDict(const navigation::NavigationLoopOptions& options) {
  return optionsDict(options, loopFields());
}

}  // namespace covnav::python
