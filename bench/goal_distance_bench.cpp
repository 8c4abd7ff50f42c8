// The planner's cost-to-go field (planner::GoalDistance): build time per goal on the
// shipped closed-loop episode sets' maps, mean and largest over every 10th episode's goal, wall
// time. Run: build/bin/bench_goal_distance
// scenarios/data/closed_loop/{eth,hotel,univ,zara1,zara2}.yaml
#include <algorithm>
#include <chrono>
#include <iostream>

#include "covnav/core/error.h"
#include "covnav/planner/goal_distance.h"
#include "covnav/planner/planning_world.h"
#include "covnav/scenarios/scenario.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_goal_distance SCENARIO.yaml...\n";
    return 2;
  }
  try {
    for (int i = 1; i < argc; ++i) {
      const auto s = covnav::scenarios::loadScenario(argv[i]);
      const covnav::planner::PlanningWorld world(s.lo_m, s.hi_m, s.obstacles);
      // The planner's clearance: the robot radius plus the static check's sub-step inflation.
      const double clearance = s.robot.radius_m + 0.5 * s.robot.max_speed_mps * 0.05;
      double worst = 0.0, sum = 0.0;
      int n = 0;
      for (std::size_t k = 0; k < s.episodes.size(); k += 10) {
        const auto t0 = std::chrono::steady_clock::now();
        const covnav::planner::GoalDistance d(world, s.episodes[k].goal_m, clearance);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        worst = std::max(worst, ms);
        sum += ms;
        ++n;
      }
      std::cout << argv[i] << ": build mean " << sum / n << " ms, max " << worst << " ms over " << n
                << " goals\n";
    }
  } catch (const covnav::Error& e) {
    std::cerr << "bench_goal_distance: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
