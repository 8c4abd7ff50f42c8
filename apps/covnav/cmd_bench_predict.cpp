// `covnav bench predict`: the single-thread latency of one full scene prediction (batched over
// the agents) for synthetic scenes of 1 to 50 agents, as p50/p95 milliseconds, a short table and
// JSON; with the predictor's own stages (Predictor::stages(): CovarianceNet's goal network, Social
// Force Model and network) timed alone.

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/core/quantile.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "covnav/prediction/synthetic_walkers.h"
#include "covnav/prediction/training.h"

namespace covnav::apps {

namespace {

namespace pred = covnav::prediction;

struct BenchPredictArgs {
  std::string json_out;
  std::string models;
  std::string split = "all5";
  std::string predictor = "covnet";
  int repeats = 200;
  double min_seconds = 0.0;
  unsigned seed = 1;
  bool no_stages = false;
  bool fixed_density = false;  ///< the square grows with the agents (20 per 15 x 15 m)
  std::vector<int> agents = {1, 5, 10, 20, 50};
};

constexpr double kDtS = 0.4;
constexpr int kObsLen = 8;
constexpr int kHorizonSteps = 12;
constexpr double kAreaM = 15.0;
constexpr int kWarmupCalls = 10;

/// The side of the square of a scene of n agents: 15 m, or with `fixed_density` the side that
/// keeps 20 agents per 15 x 15 m (at least 15 m).
double sceneSideM(int n, bool fixed_density) {
  return fixed_density ? kAreaM * std::sqrt(std::max(1.0, n / 20.0)) : kAreaM;
}

/// N agents at t0 uniform in a 15 x 15 m square (so that most are each other's neighbours; with
/// `fixed_density` a square as large as keeps 20 agents per 225 m^2), walking at 0.8-1.6 m/s in
/// uniform directions, with full 8-step histories (slightly curved, 1 cm noise):
/// prediction::syntheticObservation, the same scene on every platform.
pred::Observation syntheticScene(int n, unsigned seed, bool fixed_density) {
  pred::SyntheticWalkersOptions o;
  o.agents = n;
  o.seed = seed * 1000003ULL + static_cast<unsigned>(n);
  o.area_m = sceneSideM(n, fixed_density);
  o.dt_s = kDtS;
  return pred::syntheticObservation(o, 100.0, kObsLen, kHorizonSteps);
}

double threadCpuSeconds() { return 1e-3 * core::threadCpuMs(); }

/// The q-quantile (nearest rank) of v; NaN (printed "nan") for an empty set.
double quantile(const std::vector<double>& v, double q) {
  return v.empty() ? std::nan("") : core::quantile(v, q, core::QuantileRule::kNearestRank);
}

/// One timed callable (the whole predictor or one of its stages) and its per-call wall and
/// thread-CPU times (ms).
struct Stage {
  std::string name;
  std::function<std::size_t(const pred::Observation&)> call;  ///< returns its output count
  std::function<void(const pred::Observation&)> prepare;      ///< once per scene; may be empty
  std::vector<double> wall_ms, cpu_ms;
};

void checkOutput(const std::vector<core::PredictedTrajectory>& out, const pred::Observation& obs,
                 const std::string& name) {
  if (out.size() != obs.agents.size()) throw Error(name + ": wrong number of predictions");
  for (const auto& t : out) {
    if (static_cast<int>(t.steps.size()) != obs.horizon_steps) throw Error(name + ": wrong steps");
    for (const auto& s : t.steps) {
      const auto& g = s.top();
      if (!g.mean().allFinite() || !g.cov().allFinite()) throw Error(name + ": non-finite output");
    }
  }
}

int runBenchPredict(const BenchPredictArgs& args) {
  if (args.split != "all5" && !pred::isSplitName(args.split)) {
    throw UsageError("unknown split '" + args.split + "'");
  }
  requireRegisteredPredictor(args.predictor);
  pred::setNetworkThreads(1);
  Eigen::setNbThreads(1);
  auto& registry = pred::PredictorRegistry::instance();
  const std::string models = pred::resolveModelsDir(args.models);
  pred::PredictorConfig config;
  config.models_dir = models;
  config.model_set = args.split;
  config.options.seed = args.seed;
  const auto predictor = registry.create(args.predictor, config);

  // The predictor's own stages, each timed alone; a stage without a call is the remainder,
  // p50 of the whole minus the other stages' p50 (medians).
  const std::vector<pred::PredictorStage> parts =
      args.no_stages ? std::vector<pred::PredictorStage>{} : predictor->stages();
  std::vector<Stage> stages;
  std::size_t remainder = parts.size();  // index into parts; parts.size() = none
  std::vector<std::size_t> timed;        // stages[k] times parts[timed[k]]
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].run) {
      remainder = i;
      continue;
    }
    timed.push_back(i);
    stages.push_back({parts[i].name, parts[i].run, parts[i].prepare, {}, {}});
  }
  stages.push_back({args.predictor,
                    [&predictor, &args](const pred::Observation& o) {
                      const auto out = predictor->predict(o);
                      checkOutput(out, o, args.predictor);
                      return out.size();
                    },
                    {},
                    {},
                    {}});
  Stage& full = stages.back();

  std::fprintf(stderr,
               "bench predict: %s (%s, models %s), one thread, %d repeats%s per scene size\n",
               args.predictor.c_str(), args.split.c_str(), models.c_str(), args.repeats,
               args.min_seconds > 0 ? " (or more, to fill --min-seconds)" : "");
  nlohmann::json j;
  j["agents"] = args.agents;
  j["fixed_density"] = args.fixed_density;
  std::vector<double> p50, p95, cpu50, cpu95;
  std::vector<std::vector<double>> stage_p50(stages.size());
  for (int n : args.agents) {
    const auto scene = syntheticScene(n, args.seed, args.fixed_density);
    for (auto& s : stages) {
      if (s.prepare) s.prepare(scene);
    }
    volatile std::size_t sink = 0;
    for (int w = 0; w < kWarmupCalls; ++w) {
      for (auto& s : stages) sink = sink + s.call(scene);
    }
    for (auto& s : stages) {
      s.wall_ms.clear();
      s.cpu_ms.clear();
    }
    // The stages alternate call by call, so that a change of the machine's load affects all.
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0;; ++r) {
      const double elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (r >= args.repeats && elapsed_s >= args.min_seconds) break;
      for (auto& s : stages) {
        const double c0 = threadCpuSeconds();
        const auto w0 = std::chrono::steady_clock::now();
        sink = sink + s.call(scene);
        const auto w1 = std::chrono::steady_clock::now();
        s.cpu_ms.push_back(1e3 * (threadCpuSeconds() - c0));
        s.wall_ms.push_back(1e3 * std::chrono::duration<double>(w1 - w0).count());
      }
    }
    p50.push_back(quantile(full.wall_ms, 0.5));
    p95.push_back(quantile(full.wall_ms, 0.95));
    cpu50.push_back(quantile(full.cpu_ms, 0.5));
    cpu95.push_back(quantile(full.cpu_ms, 0.95));
    for (std::size_t i = 0; i < stages.size(); ++i) {
      stage_p50[i].push_back(quantile(stages[i].wall_ms, 0.5));
    }
  }

  std::printf("covnav bench predict: %s, split %s, one thread, seed %u, %zu+ calls per size\n",
              args.predictor.c_str(), args.split.c_str(), args.seed, full.wall_ms.size());
  // The stage columns in pipeline order: parts[i]'s p50 per scene size.
  std::vector<std::vector<double>> part_ms(parts.size());
  std::string header, rule, note;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    header += " " + parts[i].name + " p50 ms |";
    rule += "---:|";
    std::string others;
    for (std::size_t t : timed) others += " - " + parts[t].name;
    note += (note.empty() ? "" : "; ") + parts[i].name + " = " + parts[i].description +
            (i == remainder ? " (p50" + others + ")" : "");
  }
  if (!note.empty()) note += "; medians of separately timed calls";
  std::printf("| agents | p50 ms | p95 ms | CPU p50 ms | CPU p95 ms |%s\n", header.c_str());
  std::printf("|---:|---:|---:|---:|---:|%s\n", rule.c_str());
  for (std::size_t i = 0; i < args.agents.size(); ++i) {
    std::printf("| %d | %.3f | %.3f | %.3f | %.3f |", args.agents[i], p50[i], p95[i], cpu50[i],
                cpu95[i]);
    double rest = p50[i];
    for (std::size_t k = 0; k < timed.size(); ++k) {
      part_ms[timed[k]].push_back(stage_p50[k][i]);
      rest -= stage_p50[k][i];
    }
    if (remainder < parts.size()) part_ms[remainder].push_back(rest);
    for (const auto& ms : part_ms) std::printf(" %.3f |", ms.back());
    std::printf("\n");
  }
  std::printf(
      "\nWall-clock and thread-CPU milliseconds per predict() call of a synthetic scene "
      "(agents in %s at 0.8-1.6 m/s, 8 observed steps, dt %.1f s, %d steps). "
      "Targets (issue 13, one thread, default build): p50 <= 1 ms at 20 agents, <= 5 ms at 100, "
      "time per agent flat from 10 to 100.%s\n",
      args.fixed_density ? "a square of 225 m^2 per 20 agents (at least 15 x 15 m)" : "15 x 15 m",
      kDtS, kHorizonSteps, note.empty() ? "" : (" Stages: " + note + ".").c_str());

  if (!args.json_out.empty()) {
    j["p50_ms"] = p50;
    j["p95_ms"] = p95;
    j["cpu_p50_ms"] = cpu50;
    j["cpu_p95_ms"] = cpu95;
    if (!parts.empty()) {
      for (std::size_t i = 0; i < parts.size(); ++i) j["stage_p50_ms"][parts[i].name] = part_ms[i];
      j["stages_note"] = note;
    }
    j["predictor"] = args.predictor;
    j["split"] = args.split;
    j["models"] = models;
    j["seed"] = args.seed;
    j["calls_per_size"] = full.wall_ms.size();
    j["threads"] = 1;
    j["scene"] =
        "uniform in 15 x 15 m, speed U[0.8,1.6] m/s, uniform heading, 8 observed steps, "
        "dt 0.4 s, 12 steps";
    j["timing"] =
        "wall clock (steady_clock) and thread CPU time (CLOCK_THREAD_CPUTIME_ID) per "
        "predict() call after 10 warm-up calls; p50/p95 nearest rank";
    core::writeFileAtomic(args.json_out, j.dump(2) + "\n");
    std::cerr << "wrote " << args.json_out << "\n";
  }
  return 0;
}

}  // namespace

void addBenchPredictCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<BenchPredictArgs>();
  CLI::App* cmd = benchSubcommand(root).add_subcommand(
      "predict",
      "Single-thread latency (p50/p95) of one full scene prediction for 1, 5, 10, 20 and 50 "
      "synthetic agents");
  cmd->add_option("--json", args->json_out, "write the figures as JSON to this file");
  cmd->add_option("--models", args->models,
                  "folder of trained models (default: $COVNAV_MODELS or the repository's models/)");
  cmd->add_option("--split", args->split, "the split whose models are loaded (default all5)");
  cmd->add_option("--predictor", args->predictor, "registered predictor to time (default covnet)");
  cmd->add_option("--repeats", args->repeats, "timed calls per scene size (default 200)")
      ->transform(integerIn(1, 1000000));
  cmd->add_option("--min-seconds", args->min_seconds,
                  "keep timing each scene size for at least this long (default 0)")
      ->transform(numberIn(0.0, kMaxBenchSeconds));
  cmd->add_option("--agents", args->agents, "scene sizes to time (default 1 5 10 20 50)")
      ->transform(integerIn(1, 1000));
  cmd->add_option("--seed", args->seed, "seed of the synthetic scenes (default 1)")
      ->transform(seedRange());
  cmd->add_flag("--fixed-density", args->fixed_density,
                "grow the scene's square with the agents (20 per 15 x 15 m) instead of 15 x 15 m "
                "for every size: the crowd density of a real scene, so per-agent costs show how "
                "the predictor scales rather than how the neighbour count grows");
  cmd->add_flag("--no-stages", args->no_stages,
                "time only the predictor, not its stages (Predictor::stages())");
  cmd->footer(kPredictorsFooter);
  commands.push_back({cmd, [args] {
                        requireWritableFile("--json", args->json_out);
                        return runBenchPredict(*args);
                      }});
}

}  // namespace covnav::apps
