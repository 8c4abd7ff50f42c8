#pragma once

#include <string>
#include <vector>

namespace covnav::scenarios {

/// Configuration of runPredictBenchmark() (`covnav bench predict`).
struct PredictBenchOptions {
  std::string predictor = "covnet";  ///< a registered predictor
  std::string models_dir;            ///< resolved by prediction::resolveModelsDir
  std::string split = "all5";        ///< the split whose models are loaded
  int repeats = 200;                 ///< timed calls per scene size, at least
  double min_seconds = 0.0;          ///< and at least this long per scene size
  unsigned seed = 1;                 ///< of the synthetic scenes and the predictor
  bool stages = true;                ///< also time the predictor's stages (Predictor::stages())
  /// The scene's square grows with the agents (20 per 15 x 15 m) instead of 15 x 15 m.
  bool fixed_density = false;
  std::vector<int> agents = {1, 5, 10, 20, 50};
  /// An online predictor's timed call is one whole cycle: predict(), then reveal() of every
  /// agent's outcome (a truth drawn once per scene around the prediction's top mean, 1.5 sigma per
  /// axis), so the cost of learning from outcomes is in the time. No effect on other predictors.
  bool reveal = false;
  /// More registered predictors timed in the same run, call by call in turn with `predictor`
  /// (and its stages), so that a change of the machine's load affects all alike.
  std::vector<std::string> compare;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Single-thread latency of one full scene prediction per scene size, milliseconds.
struct PredictBenchReport {
  PredictBenchOptions options;
  std::string models_dir;  ///< the folder the models were loaded from
  std::vector<double> p50_ms, p95_ms, cpu_p50_ms, cpu_p95_ms;  ///< per scene size, nearest rank
  /// The predictor's stages in pipeline order, and each one's wall p50 per scene size; a stage
  /// without its own call is the remainder (the whole's p50 minus the timed stages' p50).
  std::vector<std::string> stage_names;
  std::vector<std::vector<double>> stage_p50_ms;
  std::string stages_note;  ///< what each stage is ("" without stages)
  /// options.compare's predictors: wall and thread-CPU p50 per scene size, [predictor][size].
  std::vector<std::vector<double>> compare_p50_ms, compare_cpu_p50_ms;
  std::size_t calls_per_size = 0;
};

/// Times predict() on seeded synthetic scenes of each size (prediction::syntheticObservation:
/// walkers at 0.8-1.6 m/s with 8 observed steps, dt 0.4 s, 12 steps) on one thread, after 10
/// warm-up calls, the stages alternating call by call so that a change of the machine's load
/// affects all; every output is checked (count, steps, finite). Throws covnav::Error.
PredictBenchReport runPredictBenchmark(const PredictBenchOptions& options, bool progress = true);

/// The report as JSON (the keys of docs/results.md's inference-speed figures).
std::string predictBenchJson(const PredictBenchReport& report);

}  // namespace covnav::scenarios
