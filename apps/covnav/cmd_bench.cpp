// `covnav bench collision`: speed and accuracy of the exact disc probability and its bounds on a
// fixed seeded set of cases (scenarios::runCollisionBenchmark), as a short table and JSON.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/isa.h"
#include "covnav/scenarios/collision_bench.h"

namespace covnav::apps {

namespace {

struct BenchArgs {
  std::string json_out;
  double min_seconds = 1.0;
};

void printCollisionBench(const scenarios::CollisionBenchReport& r) {
  std::printf(
      "covnav bench collision: %zu cases, seed %llu (Mahalanobis distance 0..6, "
      "anisotropy 1..10, sigma_max 0.1..2 m, R 0.3..1.0 m)\n",
      r.cases, static_cast<unsigned long long>(r.seed));
  std::printf(
      "| method | evals/s (CPU) | evals/s (wall) | speed-up vs exact | worst error or "
      "margin | median bound/exact, P in [1e-4, 0.1] |\n|---|---:|---:|---:|---:|---:|\n");
  std::printf("| exact | %.3g | %.3g | 1 | max |exact - ref| %.2g | - |\n", r.exact.cpu_per_s,
              r.exact.wall_per_s, r.max_err_exact);
  for (const auto& b : r.bounds) {
    std::printf("| %s | %.3g | %.3g | %.1f | min bound - ref %.3g (min bound/ref %.6g) | %.3g |\n",
                b.name.c_str(), b.rate.cpu_per_s, b.rate.wall_per_s,
                b.rate.cpu_per_s / r.exact.cpu_per_s, b.min_margin, b.min_ratio,
                b.median_tightness);
  }
  std::printf("| reference | %.3g | %.3g | %.3f | - | - |\n", r.reference.cpu_per_s,
              r.reference.wall_per_s, r.reference.cpu_per_s / r.exact.cpu_per_s);
  for (const auto& f : r.batch) {
    const char* name = core::isaName(f.isa);
    std::printf("| exact batch (%s) | %.3g | %.3g | %.1f | max |exact - ref| %.2g | - |\n", name,
                f.exact.cpu_per_s, f.exact.wall_per_s, f.exact.cpu_per_s / r.exact.cpu_per_s,
                f.max_err);
    std::printf(
        "| exact batch, screened below %g (%s) | %.3g | %.3g | %.1f | %zu of %zu answered by a "
        "bound; max answer - ref %.2g | - |\n",
        r.screen_below, name, f.screened.cpu_per_s, f.screened.wall_per_s,
        f.screened.cpu_per_s / r.exact.cpu_per_s, f.screened_info.screened, r.cases,
        f.screened_max_overestimate);
    std::printf("| halfplane batch (%s) | %.3g | %.3g | %.1f | - | - |\n", name,
                f.halfplane.cpu_per_s, f.halfplane.wall_per_s,
                f.halfplane.cpu_per_s / r.exact.cpu_per_s);
    std::printf("| annulus batch (%s) | %.3g | %.3g | %.1f | - | - |\n", name, f.annulus.cpu_per_s,
                f.annulus.wall_per_s, f.annulus.cpu_per_s / r.exact.cpu_per_s);
  }
  std::printf(
      "\n%zu cases with reference P in [1e-4, 0.1]; exact used %.1f integrand "
      "evaluations per case on average. Rates are per second of this thread's CPU time "
      "(wall-clock rates depend on the machine's load). Targets: exact >= 1e6/s on one "
      "core, bounds >= 10x faster; batch: exact >= 4e6/s, batch bounds >= 10x the batch exact.\n",
      r.tightness_cases, r.mean_integrand_evaluations);
}

int runBenchCollision(const BenchArgs& args) {
  if (!(args.min_seconds > 0.0)) throw UsageError("--min-seconds must be > 0");
  const scenarios::CollisionBenchReport r = scenarios::runCollisionBenchmark(args.min_seconds);
  printCollisionBench(r);
  if (!args.json_out.empty()) {
    core::writeFileAtomic(args.json_out, scenarios::collisionBenchJson(r) + "\n");
    std::cerr << "wrote " << args.json_out << "\n";
  }
  return 0;
}

}  // namespace
CLI::App& benchSubcommand(CLI::App& root) {
  const auto found =
      root.get_subcommands([](const CLI::App* app) { return app->get_name() == "bench"; });
  if (!found.empty()) return *found.front();
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks that print their figures");
  bench->require_subcommand(1);
  return *bench;
}

void addBenchCollisionCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = benchSubcommand(root).add_subcommand(
      "collision",
      "Speed and accuracy of the exact collision probability and its bounds on 10,000 fixed "
      "seeded cases");
  addJsonFlag(cmd, &args->json_out, "write the figures as JSON to this file");
  cmd->add_option("--min-seconds", args->min_seconds,
                  "CPU time spent timing each method (default 1)")
      ->transform(numberIn(0.0, kMaxBenchSeconds));
  commands.push_back({cmd, [args] {
                        requireWritableFile("--json", args->json_out);
                        return runBenchCollision(*args);
                      }});
}

}  // namespace covnav::apps
