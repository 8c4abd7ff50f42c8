// `covnav bench predict`: the single-thread latency of one full scene prediction (batched over
// the agents) for synthetic scenes of 1 to 50 agents, as p50/p95 milliseconds, a short table and
// JSON; with the predictor's own stages (Predictor::stages(): CovarianceNet's goal network, Social
// Force Model and network) timed alone.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/scenarios/predict_bench.h"

namespace covnav::apps {

namespace {

struct BenchPredictArgs {
  scenarios::PredictBenchOptions options;
  std::string json_out;
  bool no_stages = false;
};

void printPredictBench(const scenarios::PredictBenchReport& r) {
  const scenarios::PredictBenchOptions& o = r.options;
  std::printf("covnav bench predict: %s, split %s, one thread, seed %u, %zu+ calls per size%s\n",
              o.predictor.c_str(), o.split.c_str(), o.seed, r.calls_per_size,
              o.reveal ? ", online predictors timed per cycle (predict + reveal)" : "");
  std::string header, rule;
  for (const auto& name : r.stage_names) {
    header += " " + name + " p50 ms |";
    rule += "---:|";
  }
  for (const auto& name : o.compare) {
    header += " " + name + " p50 ms | " + name + " CPU p50 ms |";
    rule += "---:|---:|";
  }
  std::printf("| agents | p50 ms | p95 ms | CPU p50 ms | CPU p95 ms |%s\n", header.c_str());
  std::printf("|---:|---:|---:|---:|---:|%s\n", rule.c_str());
  for (std::size_t i = 0; i < o.agents.size(); ++i) {
    std::printf("| %d | %.3f | %.3f | %.3f | %.3f |", o.agents[i], r.p50_ms[i], r.p95_ms[i],
                r.cpu_p50_ms[i], r.cpu_p95_ms[i]);
    for (const auto& ms : r.stage_p50_ms) std::printf(" %.3f |", ms[i]);
    for (std::size_t c = 0; c < r.compare_p50_ms.size(); ++c)
      std::printf(" %.3f | %.3f |", r.compare_p50_ms[c][i], r.compare_cpu_p50_ms[c][i]);
    std::printf("\n");
  }
  std::printf(
      "\nWall-clock and thread-CPU milliseconds per predict() call of a synthetic scene "
      "(agents in %s at 0.8-1.6 m/s, 8 observed steps, dt %.1f s, %d steps). "
      "Targets (issue 13, one thread, default build): p50 <= 1 ms at 20 agents, <= 5 ms at 100, "
      "time per agent flat from 10 to 100.%s\n",
      o.fixed_density ? "a square of 225 m^2 per 20 agents (at least 15 x 15 m)" : "15 x 15 m", 0.4,
      12, r.stages_note.empty() ? "" : (" Stages: " + r.stages_note + ".").c_str());
}

int runBenchPredict(BenchPredictArgs args) {
  requireRegisteredPredictor(args.options.predictor);
  for (const auto& c : args.options.compare) requireRegisteredPredictor(c);
  args.options.stages = !args.no_stages;
  if (const std::string p = args.options.validate(); !p.empty()) throw UsageError(p);
  const scenarios::PredictBenchReport r = scenarios::runPredictBenchmark(args.options);
  printPredictBench(r);
  if (!args.json_out.empty()) {
    core::writeFileAtomic(args.json_out, scenarios::predictBenchJson(r) + "\n");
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
  addJsonFlag(cmd, &args->json_out, "write the figures as JSON to this file");
  addModelsFlag(cmd, &args->options.models_dir);
  cmd->add_option("--split", args->options.split,
                  "the split whose models are loaded (default all5)");
  cmd->add_option("--predictor", args->options.predictor,
                  "registered predictor to time (default covnet)");
  cmd->add_option("--repeats", args->options.repeats, "timed calls per scene size (default 200)")
      ->transform(integerIn(1, 1000000));
  cmd->add_option("--min-seconds", args->options.min_seconds,
                  "keep timing each scene size for at least this long (default 0)")
      ->transform(numberIn(0.0, kMaxBenchSeconds));
  cmd->add_option("--agents", args->options.agents, "scene sizes to time (default 1 5 10 20 50)")
      ->transform(integerIn(1, 1000));
  cmd->add_option("--seed", args->options.seed, "seed of the synthetic scenes (default 1)")
      ->transform(seedRange());
  cmd->add_flag("--fixed-density", args->options.fixed_density,
                "grow the scene's square with the agents (20 per 15 x 15 m) instead of 15 x 15 m "
                "for every size: the crowd density of a real scene, so per-agent costs show how "
                "the predictor scales rather than how the neighbour count grows");
  cmd->add_flag("--no-stages", args->no_stages,
                "time only the predictor, not its stages (Predictor::stages())");
  cmd->add_flag("--reveal", args->options.reveal,
                "an online predictor's timed call is a whole cycle: predict(), then reveal() of "
                "every agent's outcome (truths drawn once per scene, 1.5 sigma around the top "
                "mean), so the cost of learning from outcomes is timed too");
  cmd->add_option("--compare", args->options.compare,
                  "more predictors timed in the same run, call by call in turn with --predictor "
                  "(their p50 columns follow; with --reveal the same cycle for online ones)")
      ->expected(1, -1);
  cmd->footer(kPredictorsFooter);
  commands.push_back({cmd, [args] {
                        requireWritableFile("--json", args->json_out);
                        return runBenchPredict(*args);
                      }});
}

}  // namespace covnav::apps
