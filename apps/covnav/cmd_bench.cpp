// `covnav bench collision`: speed and accuracy of the exact disc probability and its bounds on a
// fixed seeded set of cases, as JSON and a short table.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.h"
#include "covnav/collision/batch_risk.h"
#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/cpu_clock.h"

namespace covnav::apps {

namespace {

namespace col = covnav::collision;

struct BenchArgs {
  std::string json_out;
  double min_seconds = 1.0;
};

using Case = col::DiscCase;

constexpr std::uint64_t kSeed = 20240605;
constexpr int kCases = 10000;

/// The fixed benchmark set: collision::typicalDiscCases(kCases, kSeed).
std::vector<Case> benchCases() { return col::typicalDiscCases(kCases, kSeed); }

double threadCpuSeconds() { return 1e-3 * core::threadCpuMs(); }

struct Rate {
  double cpu_per_s = 0.0;   ///< evaluations per second of this thread's CPU time
  double wall_per_s = 0.0;  ///< evaluations per second of wall-clock time
};

/// Evaluates f over all cases, repeating until min_seconds of CPU time have passed.
Rate measure(const std::vector<Case>& cases, const std::function<double(const Case&)>& f,
             double min_seconds) {
  volatile double sink = 0.0;
  std::size_t evals = 0;
  const double cpu0 = threadCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  double cpu = 0.0;
  do {
    double s = 0.0;
    for (const auto& c : cases) s += f(c);
    sink = sink + s;
    evals += cases.size();
    cpu = threadCpuSeconds() - cpu0;
  } while (cpu < min_seconds);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return {static_cast<double>(evals) / cpu, static_cast<double>(evals) / wall};
}

/// Runs `batch` (one call over all cases) until min_seconds of CPU time have passed.
Rate measureBatch(std::size_t cases, const std::function<void()>& batch, double min_seconds) {
  std::size_t evals = 0;
  const double cpu0 = threadCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  double cpu = 0.0;
  do {
    batch();
    evals += cases;
    cpu = threadCpuSeconds() - cpu0;
  } while (cpu < min_seconds);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return {static_cast<double>(evals) / cpu, static_cast<double>(evals) / wall};
}

/// The batch API's figures: exact (screening off, then screened by both bounds at
/// kScreenBelow) and the two bounds, on one instruction set.
struct BatchFigures {
  Rate exact, screened, halfplane, annulus;
  double max_err = 0.0, screened_max_overestimate = 0.0;
  col::BatchInfo info, screened_info;
};
constexpr double kScreenBelow = 1e-4;

BatchFigures batchFigures(const std::vector<Case>& cases, const std::vector<double>& ref,
                          core::Isa isa, double min_seconds) {
  col::GaussianBatch g;
  col::DiscBatch d;
  for (const auto& c : cases) {
    g.add(c.g);
    d.add(c.p, c.radius);
  }
  std::vector<double> out(cases.size());
  BatchFigures f;
  col::BatchRiskOptions exact;
  exact.isa = isa;
  col::BatchRiskOptions screened = exact;
  screened.screening = col::BatchRiskOptions::Screening::kBoth;
  screened.screen_below = kScreenBelow;
  col::discProbabilityBatch(g, d, out.data(), exact, &f.info);
  for (std::size_t i = 0; i < cases.size(); ++i)
    f.max_err = std::max(f.max_err, std::abs(out[i] - ref[i]));
  col::discProbabilityBatch(g, d, out.data(), screened, &f.screened_info);
  for (std::size_t i = 0; i < cases.size(); ++i)
    f.screened_max_overestimate = std::max(f.screened_max_overestimate, out[i] - ref[i]);
  f.exact = measureBatch(
      cases.size(), [&] { col::discProbabilityBatch(g, d, out.data(), exact); }, min_seconds);
  f.screened = measureBatch(
      cases.size(), [&] { col::discProbabilityBatch(g, d, out.data(), screened); }, min_seconds);
  f.halfplane = measureBatch(
      cases.size(), [&] { col::halfPlaneBoundBatch(g, d, out.data(), isa); }, min_seconds);
  f.annulus = measureBatch(
      cases.size(), [&] { col::annulusBoundBatch(g, d, out.data(), isa); }, min_seconds);
  return f;
}

nlohmann::json batchJson(const BatchFigures& f) {
  return {{"exact_evals_per_s", f.exact.cpu_per_s},
          {"exact_screened_evals_per_s", f.screened.cpu_per_s},
          {"bound_evals_per_s",
           {{"halfplane", f.halfplane.cpu_per_s}, {"annulus", f.annulus.cpu_per_s}}},
          {"wall_clock_exact_evals_per_s", f.exact.wall_per_s},
          {"max_abs_err_exact", f.max_err},
          {"screened_max_overestimate", f.screened_max_overestimate},
          {"paths",
           {{"vector", f.info.vector}, {"scalar", f.info.scalar}, {"trivial", f.info.trivial}}},
          {"screened_paths",
           {{"screened", f.screened_info.screened},
            {"vector", f.screened_info.vector},
            {"scalar", f.screened_info.scalar},
            {"trivial", f.screened_info.trivial}}}};
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int runBenchCollision(const BenchArgs& args) {
  if (!(args.min_seconds > 0.0)) throw UsageError("--min-seconds must be > 0");
  const auto cases = benchCases();
  std::cerr << "bench collision: " << cases.size() << " cases (seed " << kSeed
            << "), reference quadrature first...\n";
  std::vector<double> ref(cases.size()), exact(cases.size());
  std::map<std::string, int> paths;
  long evaluations = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    ref[i] = col::discProbabilityReference(c.g, c.p, c.radius);
    col::DiscProbabilityInfo info;
    exact[i] = col::discProbability(c.g, c.p, c.radius, &info);
    evaluations += info.evaluations;
    using Path = col::DiscProbabilityInfo::Path;
    paths[info.path == Path::kTrapezoid  ? "trapezoid"
          : info.path == Path::kAdaptive ? "adaptive"
          : info.path == Path::kFlat     ? "flat"
                                         : "trivial"]++;
  }
  double max_err = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i)
    max_err = std::max(max_err, std::abs(exact[i] - ref[i]));

  struct BoundInfo {
    std::string name;
    std::function<double(const Case&)> f;
    double min_margin = 1.0;
    double min_ratio = 1e300;  ///< over cases with reference P > 1e-12
    std::vector<double> tightness;
    Rate rate;
  };
  std::vector<BoundInfo> bounds = {
      {"halfplane",
       [](const Case& c) { return col::halfPlaneBound(c.g, c.p, c.radius); },
       1.0,
       1e300,
       {},
       {}},
      {"annulus",
       [](const Case& c) { return col::annulusBound(c.g, c.p, c.radius); },
       1.0,
       1e300,
       {},
       {}}};
  std::size_t in_range = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const bool tight_case = ref[i] >= 1e-4 && ref[i] <= 0.1;
    in_range += tight_case;
    for (auto& b : bounds) {
      const double v = b.f(cases[i]);
      b.min_margin = std::min(b.min_margin, v - ref[i]);
      if (ref[i] > 1e-12) b.min_ratio = std::min(b.min_ratio, v / ref[i]);
      if (tight_case) b.tightness.push_back(v / ref[i]);
    }
  }
  std::cerr << "timing (at least " << args.min_seconds << " s of CPU time each)...\n";
  const Rate exact_rate = measure(
      cases, [](const Case& c) { return col::discProbability(c.g, c.p, c.radius); },
      args.min_seconds);
  for (auto& b : bounds) b.rate = measure(cases, b.f, args.min_seconds);
  const Rate ref_rate = measure(
      cases, [](const Case& c) { return col::discProbabilityReference(c.g, c.p, c.radius); },
      0.2 * args.min_seconds);
  // The batch API on the active instruction set first, then every other one the CPU has.
  const core::Isa isa = core::activeIsa();
  std::vector<core::Isa> isas = {isa};
  const auto all = core::supportedIsas();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (*it != isa) isas.push_back(*it);
  }
  std::vector<BatchFigures> batch;
  for (core::Isa i : isas) batch.push_back(batchFigures(cases, ref, i, args.min_seconds));

  std::printf(
      "covnav bench collision: %zu cases, seed %llu (Mahalanobis distance 0..6, "
      "anisotropy 1..10, sigma_max 0.1..2 m, R 0.3..1.0 m)\n",
      cases.size(), static_cast<unsigned long long>(kSeed));
  std::printf(
      "| method | evals/s (CPU) | evals/s (wall) | speed-up vs exact | worst error or "
      "margin | median bound/exact, P in [1e-4, 0.1] |\n|---|---:|---:|---:|---:|---:|\n");
  std::printf("| exact | %.3g | %.3g | 1 | max |exact - ref| %.2g | - |\n", exact_rate.cpu_per_s,
              exact_rate.wall_per_s, max_err);
  for (const auto& b : bounds) {
    std::printf("| %s | %.3g | %.3g | %.1f | min bound - ref %.3g (min bound/ref %.6g) | %.3g |\n",
                b.name.c_str(), b.rate.cpu_per_s, b.rate.wall_per_s,
                b.rate.cpu_per_s / exact_rate.cpu_per_s, b.min_margin, b.min_ratio,
                median(b.tightness));
  }
  std::printf("| reference | %.3g | %.3g | %.3f | - | - |\n", ref_rate.cpu_per_s,
              ref_rate.wall_per_s, ref_rate.cpu_per_s / exact_rate.cpu_per_s);
  for (std::size_t k = 0; k < isas.size(); ++k) {
    const BatchFigures& f = batch[k];
    const char* name = core::isaName(isas[k]);
    std::printf("| exact batch (%s) | %.3g | %.3g | %.1f | max |exact - ref| %.2g | - |\n", name,
                f.exact.cpu_per_s, f.exact.wall_per_s, f.exact.cpu_per_s / exact_rate.cpu_per_s,
                f.max_err);
    std::printf(
        "| exact batch, screened below %g (%s) | %.3g | %.3g | %.1f | %zu of %zu answered by a "
        "bound; max answer - ref %.2g | - |\n",
        kScreenBelow, name, f.screened.cpu_per_s, f.screened.wall_per_s,
        f.screened.cpu_per_s / exact_rate.cpu_per_s, f.screened_info.screened, cases.size(),
        f.screened_max_overestimate);
    std::printf("| halfplane batch (%s) | %.3g | %.3g | %.1f | - | - |\n", name,
                f.halfplane.cpu_per_s, f.halfplane.wall_per_s,
                f.halfplane.cpu_per_s / exact_rate.cpu_per_s);
    std::printf("| annulus batch (%s) | %.3g | %.3g | %.1f | - | - |\n", name, f.annulus.cpu_per_s,
                f.annulus.wall_per_s, f.annulus.cpu_per_s / exact_rate.cpu_per_s);
  }
  std::printf(
      "\n%zu cases with reference P in [1e-4, 0.1]; exact used %.1f integrand "
      "evaluations per case on average. Rates are per second of this thread's CPU time "
      "(wall-clock rates depend on the machine's load). Targets: exact >= 1e6/s on one "
      "core, bounds >= 10x faster; batch: exact >= 4e6/s, batch bounds >= 10x the batch exact.\n",
      in_range, static_cast<double>(evaluations) / cases.size());

  if (!args.json_out.empty()) {
    nlohmann::json j;
    j["exact_evals_per_s"] = exact_rate.cpu_per_s;
    j["bound_evals_per_s"] = nlohmann::json::object();
    j["min_margin_bounds"] = nlohmann::json::object();
    j["median_tightness"] = nlohmann::json::object();
    j["min_ratio_bounds"] = nlohmann::json::object();
    for (const auto& b : bounds) {
      j["bound_evals_per_s"][b.name] = b.rate.cpu_per_s;
      j["min_margin_bounds"][b.name] = b.min_margin;
      j["median_tightness"][b.name] = median(b.tightness);
      j["min_ratio_bounds"][b.name] = b.min_ratio;
    }
    j["max_abs_err_exact"] = max_err;
    j["wall_clock_evals_per_s"] = {{"exact", exact_rate.wall_per_s},
                                   {"halfplane", bounds[0].rate.wall_per_s},
                                   {"annulus", bounds[1].rate.wall_per_s},
                                   {"reference", ref_rate.wall_per_s}};
    j["reference_evals_per_s"] = ref_rate.cpu_per_s;
    j["isa"] = core::isaName(isa);
    j["exact_batch_evals_per_s"] = batch[0].exact.cpu_per_s;
    j["exact_batch_screened_evals_per_s"] = batch[0].screened.cpu_per_s;
    j["screen_below"] = kScreenBelow;
    j["bound_batch_evals_per_s"] = batchJson(batch[0])["bound_evals_per_s"];
    j["batch"] = nlohmann::json::object();
    for (std::size_t k = 0; k < isas.size(); ++k)
      j["batch"][core::isaName(isas[k])] = batchJson(batch[k]);
    j["cases"] = cases.size();
    j["seed"] = kSeed;
    j["tightness_cases"] = in_range;
    j["exact_paths"] = paths;
    j["exact_mean_integrand_evaluations"] = static_cast<double>(evaluations) / cases.size();
    j["timing"] = "evaluations per second of single-thread CPU time (CLOCK_THREAD_CPUTIME_ID)";
    j["case_distribution"] =
        "Mahalanobis distance U[0,6], sigma_max/sigma_min U[1,10], sigma_max log-U[0.1,2] m, "
        "orientation U[0,pi), R U[0.3,1.0] m";
    core::writeFileAtomic(args.json_out, j.dump(2) + "\n");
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
  cmd->add_option("--json", args->json_out, "write the figures as JSON to this file");
  cmd->add_option("--min-seconds", args->min_seconds,
                  "CPU time spent timing each method (default 1)")
      ->transform(numberIn(0.0, kMaxBenchSeconds));
  commands.push_back({cmd, [args] {
                        requireWritableFile("--json", args->json_out);
                        return runBenchCollision(*args);
                      }});
}

}  // namespace covnav::apps
