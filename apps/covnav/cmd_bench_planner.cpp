// `covnav bench planner`: the planner on seeded synthetic crowds at a deadline (one thread,
// prediction excluded); figures in docs/results.md.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/scenarios/planner_bench.h"

namespace covnav::apps {

namespace {

/// --risk-temporal into the planner's options; a bad name is a usage error.
void parseTemporalFlag(const std::string& name, planner::PlannerOptions* options) {
  try {
    options->risk.parseTemporal(name);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

void addBenchPlannerCommand(CLI::App& root, CommandList& commands) {
  auto opt = std::make_shared<scenarios::PlannerBenchOptions>();
  auto json = std::make_shared<std::string>();
  auto temporal = std::make_shared<std::string>("shared-draw");
  auto no_progress = std::make_shared<bool>(false);
  CLI::App* app = benchSubcommand(root).add_subcommand(
      "planner", "Planner on seeded synthetic crowds: first solution, solved rate, cost, overrun");
  app->add_option("--pedestrians", opt->pedestrians, "pedestrian counts (default 0 5 10 20 30 50)")
      ->transform(integerIn(0, 1000));
  app->add_option("--planners", opt->planners, "planners (default sst rrt kpiece)");
  app->add_option("--runs", opt->runs, "seeded scenes per count (default 10)")
      ->transform(integerIn(1, 100000));
  app->add_option("--deadline-ms", opt->planner.deadline_ms, "deadline (default 50)")
      ->transform(numberIn(0.001, 60000.0));
  app->add_option("--reference-ms", opt->reference_ms, "long reference run (default 2000)")
      ->transform(numberIn(0.001, 600000.0));
  app->add_option("--delta", opt->planner.delta, "risk bound (default 0.05)")
      ->transform(deltaRange());
  app->add_option(
      "--risk-temporal", *temporal,
      "how one agent's risk adds up over time: shared-draw (default, the planner's) or any");
  app->add_option("--ompl-log", opt->ompl_log_dir,
                  "also run OMPL's own benchmark of the search on each density's first scene and "
                  "write DIR/ompl_<N>_pedestrians.log (ompl_benchmark_statistics reads them)");
  app->add_flag("--cpu-time", opt->planner.cpu_time_budget,
                "deadlines on the planning thread's CPU clock (for a shared machine)");
  addJsonFlag(app, json.get(), "write the figures as JSON");
  app->add_flag("--no-progress", *no_progress, "no progress bar");
  commands.push_back({app, [opt, json, temporal, no_progress] {
                        requireWritableFile("--json", *json);
                        parseTemporalFlag(*temporal, &opt->planner);
                        const std::string problem = opt->validate();
                        if (!problem.empty()) throw UsageError(problem);
                        if (!opt->ompl_log_dir.empty()) {
                          std::error_code ec;
                          std::filesystem::create_directories(opt->ompl_log_dir, ec);
                          if (ec)
                            throw UsageError("--ompl-log: cannot create " + opt->ompl_log_dir);
                        }
                        const auto r = scenarios::runPlannerBenchmark(*opt, !*no_progress);
                        std::cout << "| planner | peds | refine | solved | first p50 ms | first "
                                     "p95 ms | cost | cost 2 s | overrun p99 ms | total p50 ms |\n"
                                     "|---|---|---|---|---|---|---|---|---|---|\n"
                                  << std::fixed << std::setprecision(2);
                        for (const auto& c : r.cases) {
                          std::cout << "| " << c.planner << " | " << c.pedestrians << " | "
                                    << (c.refine ? "yes" : "no") << " | " << c.solved_rate << " | "
                                    << c.first_solution_p50_ms << " | " << c.first_solution_p95_ms
                                    << " | " << c.mean_cost << " | " << c.mean_cost_2s << " | "
                                    << c.overrun_p99_ms << " | " << c.total_p50_ms << " |\n";
                        }
                        std::cout << "deadlines on the "
                                  << (opt->planner.cpu_time_budget ? "thread CPU" : "wall")
                                  << " clock; reference (2 s SST + refinement) solved "
                                  << r.reference_solved << " of " << r.reference_runs
                                  << " scenes; peak RSS " << r.peak_rss_mb << " MB (planning added "
                                  << r.planningPeakGrowthMb() << " MB to the peak)\n";
                        for (const auto& log : r.ompl_logs)
                          std::cout << "OMPL benchmark log: " << log
                                    << " (ompl_benchmark_statistics " << log << " -d out.db)\n";
                        if (!json->empty())
                          core::writeFileAtomic(*json, scenarios::plannerBenchJson(r) + "\n");
                        return 0;
                      }});
}

}  // namespace covnav::apps

namespace covnav::apps {

void addBenchRiskBoundCommand(CLI::App& root, CommandList& commands) {
  auto opt = std::make_shared<scenarios::RiskTightnessOptions>();
  auto temporal = std::make_shared<std::string>("any");
  auto no_progress = std::make_shared<bool>(false);
  CLI::App* app = benchSubcommand(root).add_subcommand(
      "risk-bound",
      "How loose the planner's continuous-time risk bound is: bound vs Monte Carlo per plan");
  app->add_option("--pedestrians", opt->pedestrians, "pedestrian counts (default 5 10 20)")
      ->transform(integerIn(1, 1000));
  app->add_option("--scenes", opt->scenes, "seeded scenes per count (default 10)")
      ->transform(integerIn(1, 10000));
  app->add_option("--samples", opt->samples, "Monte Carlo crowds per plan (default 20000)")
      ->transform(integerIn(100, 10000000));
  app->add_option("--iterations", opt->planner.iterations,
                  "planner iterations per plan (default 3000)")
      ->transform(integerIn(1, 10000000));
  app->add_option("--delta", opt->planner.delta, "risk bound (default 0.2)")
      ->transform(deltaRange());
  app->add_option("--risk-temporal", *temporal,
                  "how one agent's risk adds up over time: any (default) or shared-draw");
  app->add_option("--risk-weight", opt->planner.risk_weight, "objective's risk weight (default 1)")
      ->transform(numberIn(0.0, 1e9));
  app->add_flag("--no-progress", *no_progress, "no progress bar");
  commands.push_back({app, [opt, temporal, no_progress] {
                        parseTemporalFlag(*temporal, &opt->planner);
                        const std::string problem = opt->validate();
                        if (!problem.empty()) throw UsageError(problem);
                        const auto rows = scenarios::runRiskTightness(*opt, !*no_progress);
                        std::cout << "| peds | seed | trajectory | status | bound | estimate | "
                                     "MC independent | MC shared | bound / MC shared | bound / "
                                     "MC indep |\n|---|---|---|---|---|---|---|---|---|---|\n"
                                  << std::setprecision(4);
                        std::vector<double> ratio_shared, ratio_indep;
                        for (const auto& r : rows) {
                          auto ratio = [&](double mc) { return mc > 0.0 ? r.bound / mc : -1.0; };
                          // A ratio only for planned trajectories (the straight line's bound
                          // saturates at 1) where the Monte Carlo estimate has >= 20 hits.
                          const bool planned = r.trajectory == "planned";
                          if (planned && r.hits_shared >= 20)
                            ratio_shared.push_back(r.bound / r.mc_shared);
                          if (planned && r.hits_independent >= 20)
                            ratio_indep.push_back(r.bound / r.mc_independent);
                          std::cout << "| " << r.pedestrians << " | " << r.seed << " | "
                                    << r.trajectory << " | " << r.status << " | " << r.bound
                                    << " | " << r.estimate << " | " << r.mc_independent << " | "
                                    << r.mc_shared << " | " << ratio(r.mc_shared) << " | "
                                    << ratio(r.mc_independent) << " |\n";
                        }
                        auto summary = [](std::vector<double> v, const char* what) {
                          if (v.empty()) {
                            std::cout << what << ": no row with >= 20 Monte Carlo hits\n";
                            return;
                          }
                          std::sort(v.begin(), v.end());
                          std::cout << what << " (planned rows with >= 20 hits: " << v.size()
                                    << "): min " << v.front() << ", median " << v[v.size() / 2]
                                    << ", max " << v.back() << "\n";
                        };
                        summary(ratio_shared, "bound / MC, one shared draw per agent");
                        summary(ratio_indep, "bound / MC, independent steps");
                        return 0;
                      }});
}

}  // namespace covnav::apps
