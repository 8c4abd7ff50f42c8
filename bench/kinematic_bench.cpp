// Timing of the kinematic baselines and the metrics on a synthetic crowd (no dataset needed).
#include <benchmark/benchmark.h>

#include <random>

#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/metrics.h"
#include "covnav/prediction/synthetic_walkers.h"

namespace {

/// prediction::syntheticObservation: agents walking in a 15 x 15 m square, 8 observed steps.
covnav::prediction::Observation makeCrowd(int agents) {
  covnav::prediction::SyntheticWalkersOptions o;
  o.agents = agents;
  o.seed = 7;
  return covnav::prediction::syntheticObservation(o, 2.8);
}

void BM_PredictCv(benchmark::State& state) {
  covnav::prediction::KinematicPredictor p({});
  const auto obs = makeCrowd(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(p.predict(obs));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PredictCv)->Arg(1)->Arg(20)->Arg(50);

void BM_Metrics(benchmark::State& state) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<covnav::prediction::SampleScores> s(static_cast<std::size_t>(state.range(0)));
  for (auto& x : s) {
    for (int k = 0; k < 12; ++k) {
      x.displacement_m.push_back(std::abs(n(rng)));
      x.mahalanobis.push_back(std::abs(n(rng)));
      x.nll.push_back(n(rng));
      x.nll_top.push_back(x.nll.back());
      x.sqrt_det_m2.push_back(1.0);
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(covnav::prediction::computeMetrics(s));
}
BENCHMARK(BM_Metrics)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
