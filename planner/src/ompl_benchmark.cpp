// OMPL's own benchmark (ompl::tools::Benchmark) of the planner's search, for
// ompl_benchmark_statistics.
#include <ompl/control/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>

#include "budget_clock.h"
#include "covnav/core/error.h"
#include "covnav/planner/risk_aware_planner.h"
#include "ompl_adapters.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace covnav::planner {

std::string OmplBenchmarkRequest::validate() const {
  if (algorithms.empty()) return "no algorithms";
  for (const auto& a : algorithms)
    if (std::string m = RiskAwarePlanner::unknownAlgorithm(a); !m.empty()) return m;
  if (!(time_limit_s > 0.0 && time_limit_s <= 600.0)) return "time limit must be in (0, 600] s";
  if (runs < 1 || runs > 100000) return "runs must be in [1, 100000]";
  return {};
}

void writeOmplBenchmarkLog(const RobotState& start, const PlanGoal& goal,
                           const std::vector<core::PredictedTrajectory>& predictions,
                           const PlanningWorld& world, const PlannerOptions& options_in,
                           const OmplBenchmarkRequest& request, const std::string& path) {
  const std::string problem_text = options_in.validate();
  if (!problem_text.empty()) throw Error("planner options: " + problem_text);
  const std::string request_text = request.validate();
  if (!request_text.empty()) throw Error("OMPL benchmark: " + request_text);
  PlannerOptions options = options_in;
  options.risk.robot_radius_m = options.robot.radius_m;
  detail::initOmplOnce(options.seed);
  const CrowdRisk crowd(predictions, options.risk);
  const detail::BudgetClock clock(false);
  const detail::Problem problem(options, world, crowd, goal, start.t_s, clock);
  if (!(problem.t_end > start.t_s + 0.5 * options.propagation_step_s))
    throw Error("OMPL benchmark: the predictions end before the plan's start plus one step");

  const oc::SpaceInformationPtr si = detail::makeSpaceInformation(problem);
  oc::SimpleSetup setup(si);
  detail::FullState start_full;
  start_full.robot = start;
  {
    const ob::ProblemDefinitionPtr pdef = detail::makeProblemDefinition(si, problem, start_full);
    setup.setStartState(ob::ScopedState<>(si->getStateSpace(), pdef->getStartState(0)));
    setup.setGoal(pdef->getGoal());
    setup.setOptimizationObjective(pdef->getOptimizationObjective());
  }
  ompl::tools::Benchmark bench(setup, request.experiment);
  for (const auto& name : request.algorithms)
    bench.addPlanner(detail::makePlanner(name, si, options));
  ompl::tools::Benchmark::Request r(request.time_limit_s, 4096.0,
                                    static_cast<unsigned>(request.runs), 0.05,
                                    /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                    /*simplify=*/false);
  bench.benchmark(r);
  if (!bench.saveResultsToFile(path.c_str())) throw Error("OMPL benchmark: cannot write " + path);
}

}  // namespace covnav::planner
