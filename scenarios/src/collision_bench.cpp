#include "covnav/scenarios/collision_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/core/isa.h"
#include "covnav/core/quantile.h"

namespace covnav::scenarios {

namespace {

namespace col = covnav::collision;

using Case = col::DiscCase;
using Rate = CollisionBenchRate;

constexpr std::uint64_t kSeed = 20240605;
constexpr int kCases = 10000;
constexpr double kScreenBelow = 1e-4;

double threadCpuSeconds() { return 1e-3 * core::threadCpuMs(); }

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

/// The batch API's figures on one instruction set.
CollisionBenchBatch batchFigures(const std::vector<Case>& cases, const std::vector<double>& ref,
                                 core::Isa isa, double min_seconds) {
  col::GaussianBatch g;
  col::DiscBatch d;
  for (const auto& c : cases) {
    g.add(c.g);
    d.add(c.p, c.radius);
  }
  std::vector<double> out(cases.size());
  CollisionBenchBatch f;
  f.isa = isa;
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

nlohmann::json batchJson(const CollisionBenchBatch& f) {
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

/// The median of v (the mean of the middle two for an even count); NaN for none.
double median(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : core::quantile(v, 0.5, core::QuantileRule::kLinear);
}

}  // namespace

CollisionBenchReport runCollisionBenchmark(double min_seconds, bool progress) {
  if (!(min_seconds > 0.0)) throw Error("bench collision: min_seconds must be > 0");
  CollisionBenchReport r;
  r.seed = kSeed;
  r.screen_below = kScreenBelow;
  const auto cases = col::typicalDiscCases(kCases, kSeed);
  r.cases = cases.size();
  if (progress)
    std::cerr << "bench collision: " << cases.size() << " cases (seed " << kSeed
              << "), reference quadrature first...\n";
  std::vector<double> ref(cases.size()), exact(cases.size());
  long evaluations = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    ref[i] = col::discProbabilityReference(c.g, c.p, c.radius);
    col::DiscProbabilityInfo info;
    exact[i] = col::discProbability(c.g, c.p, c.radius, &info);
    evaluations += info.evaluations;
    using Path = col::DiscProbabilityInfo::Path;
    r.exact_paths[info.path == Path::kTrapezoid  ? "trapezoid"
                  : info.path == Path::kAdaptive ? "adaptive"
                  : info.path == Path::kFlat     ? "flat"
                                                 : "trivial"]++;
  }
  for (std::size_t i = 0; i < cases.size(); ++i)
    r.max_err_exact = std::max(r.max_err_exact, std::abs(exact[i] - ref[i]));
  r.mean_integrand_evaluations =
      static_cast<double>(evaluations) / static_cast<double>(cases.size());

  const std::function<double(const Case&)> bound_of[] = {
      [](const Case& c) { return col::halfPlaneBound(c.g, c.p, c.radius); },
      [](const Case& c) { return col::annulusBound(c.g, c.p, c.radius); }};
  const char* bound_names[] = {"halfplane", "annulus"};
  std::vector<double> tightness[2];
  r.bounds.resize(2);
  for (int k = 0; k < 2; ++k) r.bounds[k].name = bound_names[k];
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const bool tight_case = ref[i] >= 1e-4 && ref[i] <= 0.1;
    r.tightness_cases += tight_case;
    for (int k = 0; k < 2; ++k) {
      CollisionBenchBound& b = r.bounds[k];
      const double v = bound_of[k](cases[i]);
      b.min_margin = std::min(b.min_margin, v - ref[i]);
      if (ref[i] > 1e-12) b.min_ratio = std::min(b.min_ratio, v / ref[i]);
      if (tight_case) tightness[k].push_back(v / ref[i]);
    }
  }
  for (int k = 0; k < 2; ++k) r.bounds[k].median_tightness = median(tightness[k]);
  if (progress) std::cerr << "timing (at least " << min_seconds << " s of CPU time each)...\n";
  r.exact = measure(
      cases, [](const Case& c) { return col::discProbability(c.g, c.p, c.radius); }, min_seconds);
  for (int k = 0; k < 2; ++k) r.bounds[k].rate = measure(cases, bound_of[k], min_seconds);
  r.reference = measure(
      cases, [](const Case& c) { return col::discProbabilityReference(c.g, c.p, c.radius); },
      0.2 * min_seconds);
  // The batch API on the active instruction set first, then every other one the CPU has.
  const core::Isa isa = core::activeIsa();
  std::vector<core::Isa> isas = {isa};
  const auto all = core::supportedIsas();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (*it != isa) isas.push_back(*it);
  }
  for (core::Isa i : isas) r.batch.push_back(batchFigures(cases, ref, i, min_seconds));
  return r;
}

std::string collisionBenchJson(const CollisionBenchReport& r) {
  nlohmann::json j;
  j["exact_evals_per_s"] = r.exact.cpu_per_s;
  j["bound_evals_per_s"] = nlohmann::json::object();
  j["min_margin_bounds"] = nlohmann::json::object();
  j["median_tightness"] = nlohmann::json::object();
  j["min_ratio_bounds"] = nlohmann::json::object();
  for (const auto& b : r.bounds) {
    j["bound_evals_per_s"][b.name] = b.rate.cpu_per_s;
    j["min_margin_bounds"][b.name] = b.min_margin;
    j["median_tightness"][b.name] = b.median_tightness;
    j["min_ratio_bounds"][b.name] = b.min_ratio;
  }
  j["max_abs_err_exact"] = r.max_err_exact;
  j["wall_clock_evals_per_s"] = {{"exact", r.exact.wall_per_s},
                                 {"halfplane", r.bounds[0].rate.wall_per_s},
                                 {"annulus", r.bounds[1].rate.wall_per_s},
                                 {"reference", r.reference.wall_per_s}};
  j["reference_evals_per_s"] = r.reference.cpu_per_s;
  j["isa"] = core::isaName(r.batch.front().isa);
  j["exact_batch_evals_per_s"] = r.batch.front().exact.cpu_per_s;
  j["exact_batch_screened_evals_per_s"] = r.batch.front().screened.cpu_per_s;
  j["screen_below"] = r.screen_below;
  j["bound_batch_evals_per_s"] = batchJson(r.batch.front())["bound_evals_per_s"];
  j["batch"] = nlohmann::json::object();
  for (const auto& b : r.batch) j["batch"][core::isaName(b.isa)] = batchJson(b);
  j["cases"] = r.cases;
  j["seed"] = r.seed;
  j["tightness_cases"] = r.tightness_cases;
  j["exact_paths"] = r.exact_paths;
  j["exact_mean_integrand_evaluations"] = r.mean_integrand_evaluations;
  j["timing"] = "evaluations per second of single-thread CPU time (CLOCK_THREAD_CPUTIME_ID)";
  j["case_distribution"] =
      "Mahalanobis distance U[0,6], sigma_max/sigma_min U[1,10], sigma_max log-U[0.1,2] m, "
      "orientation U[0,pi), R U[0.3,1.0] m";
  return j.dump(2);
}

}  // namespace covnav::scenarios
