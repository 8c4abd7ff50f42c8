#include <nlohmann/json.hpp>

#include "covnav/planner/plan_types.h"

namespace covnav::planner {

std::string planResultToJson(const PlanResult& r) {
  using nlohmann::json;
  auto states = [](const std::vector<RobotState>& traj) {
    json out = json::array();
    for (const RobotState& s : traj) {
      out.push_back({{"t_s", s.t_s},
                     {"x_m", s.x_m},
                     {"y_m", s.y_m},
                     {"theta_rad", s.theta_rad},
                     {"v_mps", s.v_mps},
                     {"vx_mps", s.vx_mps},
                     {"vy_mps", s.vy_mps}});
    }
    return out;
  };
  json controls = json::array();
  for (const RobotControl& u : r.controls) controls.push_back({u.u0, u.u1});
  json j = {{"status", planStatusName(r.status)},
            {"message", r.message},
            {"delta", r.delta},
            {"trajectory", states(r.trajectory)},
            {"controls", controls},
            {"risk_joint", r.risk_joint},
            {"risk_per_step", r.risk_per_step},
            {"risk_model", r.risk_model},
            {"risk_temporal", r.risk_temporal},
            {"risk_estimate", r.risk_estimate},
            {"cost_before_refinement", r.cost_before_refinement},
            {"cost_after", r.cost_after},
            {"refined", r.refined},
            {"trajectory_before_refinement", states(r.trajectory_before_refinement)},
            {"iterations", r.iterations},
            {"timings",
             {{"setup_ms", r.timings.setup_ms},
              {"search_ms", r.timings.search_ms},
              {"first_solution_ms", r.timings.first_solution_ms},
              {"refine_ms", r.timings.refine_ms},
              {"total_ms", r.timings.total_ms},
              {"wall_total_ms", r.timings.wall_total_ms}}}};
  return j.dump(2);
}

}  // namespace covnav::planner
