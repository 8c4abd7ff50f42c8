// The C++ side of the Python binding's checks and overhead figures (tests/python,
// bench/python_overhead.py): the same calls the binding makes, from a tracks file, with the
// median wall time of the call itself.
//
// TRACKS is a `frame id x y` file or synthetic:N (covnav.synthetic_walkers(agents=N, t0_s=T0)),
// resampled at T0 as Predictor.predict does.
//   covnav_python_reference predict TRACKS T0 PREDICTOR REPEATS
//     prints `median_ms X` for predictor->predict(observation) at T0.
//   covnav_python_reference plan TRACKS T0 PREDICTOR ITERATIONS SEED XMIN YMIN XMAX YMAX
//                                START_T START_X START_Y START_THETA START_V GOAL_X GOAL_Y REPEATS
//     prints the first plan's PlanResult JSON (after planner::restartRandomSeed(SEED)), then
//     `median_ms X` of RiskAwarePlanner::plan over REPEATS calls.
//   covnav_python_reference risk MEAN_X MEAN_Y COV_XX COV_XY COV_YY POINT_X POINT_Y RADIUS
//     prints discProbability, halfPlaneBound and annulusBound, 17 significant digits each.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/resampling.h"
#include "covnav/prediction/synthetic_walkers.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename F>
double medianMs(int repeats, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return median(ms);
}

int usage() {
  std::cerr << "usage: covnav_python_reference predict TRACKS T0 PREDICTOR REPEATS\n"
               "       covnav_python_reference plan TRACKS T0 PREDICTOR ITERATIONS SEED XMIN YMIN "
               "XMAX YMAX START_T START_X START_Y START_THETA START_V GOAL_X GOAL_Y REPEATS\n"
               "       covnav_python_reference risk MEAN_X MEAN_Y COV_XX COV_XY COV_YY POINT_X "
               "POINT_Y RADIUS\n";
  return 2;
}

int run(const std::vector<std::string>& a) {
  using namespace covnav;
  if (a.size() == 9 && a[0] == "risk") {
    std::vector<double> x;
    for (std::size_t i = 1; i < a.size(); ++i) x.push_back(std::stod(a[i]));
    Eigen::Matrix2d cov;
    cov << x[2], x[3], x[3], x[4];
    const core::Gaussian2 g({x[0], x[1]}, cov);
    const Eigen::Vector2d p(x[5], x[6]);
    std::printf("%.17g %.17g %.17g\n", collision::discProbability(g, p, x[7]),
                collision::halfPlaneBound(g, p, x[7]), collision::annulusBound(g, p, x[7]));
    return 0;
  }
  if (a.size() < 5) return usage();
  // TRACKS: a `frame id x y` file, or synthetic:N for covnav.synthetic_walkers(agents=N).
  prediction::Observation obs;
  const std::string synthetic = "synthetic:";
  if (a[1].rfind(synthetic, 0) == 0) {
    prediction::SyntheticWalkersOptions walkers;
    walkers.agents = std::stoi(a[1].substr(synthetic.size()));
    obs = prediction::resampleObservation(
        prediction::syntheticObservation(walkers, std::stod(a[2])).agents, std::stod(a[2]));
  } else {
    const auto rec = prediction::readTrajectoryFile(a[1], {}, 1);
    obs = prediction::resampleObservation(rec.scene.agents, std::stod(a[2]));
  }
  const auto predictor = prediction::makePredictor(a[3], "", "all5");
  if (a[0] == "predict" && a.size() == 5) {
    const double ms = medianMs(std::stoi(a[4]), [&] { predictor->predict(obs); });
    std::cout << "agents " << obs.agents.size() << "\nmedian_ms " << ms << "\n";
    return 0;
  }
  if (a[0] != "plan" || a.size() != 18) return usage();
  const auto predictions = predictor->predict(obs);
  planner::PlannerOptions options;
  options.iterations = std::stoul(a[4]);
  options.seed = static_cast<std::uint32_t>(std::stoul(a[5]));
  const planner::PlanningWorld world({std::stod(a[6]), std::stod(a[7])},
                                     {std::stod(a[8]), std::stod(a[9])}, {});
  planner::RobotState start;
  start.t_s = std::stod(a[10]);
  start.x_m = std::stod(a[11]);
  start.y_m = std::stod(a[12]);
  start.theta_rad = std::stod(a[13]);
  start.v_mps = std::stod(a[14]);
  start.vx_mps = start.v_mps * std::cos(start.theta_rad);
  start.vy_mps = start.v_mps * std::sin(start.theta_rad);
  const planner::PlanGoal goal{{std::stod(a[15]), std::stod(a[16])}, 0.3};
  const planner::RiskAwarePlanner planner;
  planner::restartRandomSeed(options.seed);
  const auto first = planner.plan(start, goal, predictions, world, options);
  std::cout << planner::planResultToJson(first) << "\n";
  const double ms = medianMs(std::stoi(a[17]), [&] {
    planner::restartRandomSeed(options.seed);
    planner.plan(start, goal, predictions, world, options);
  });
  std::cout << "agents " << predictions.size() << "\nmedian_ms " << ms << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "covnav_python_reference: " << e.what() << "\n";
    return 1;
  }
}
