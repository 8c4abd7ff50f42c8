// Timing of the collision module: the exact disc probability and its bounds on pedestrian-like
// cases, and the FCL static world (nearest obstacle, disc collision, distance field) with
// hundreds of obstacles. `covnav bench collision` prints the accuracy figures as well.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/collision/distance_field.h"
#include "covnav/collision/static_world.h"

namespace {

namespace col = covnav::collision;
using covnav::core::Gaussian2;

using Case = col::DiscCase;

/// Pedestrian-like cases (collision::typicalDiscCases).
const std::vector<Case>& cases() {
  static const std::vector<Case> out = col::typicalDiscCases(4096, 7);
  return out;
}

template <double (*F)(const Gaussian2&, const Eigen::Vector2d&, double)>
void BM_Disc(benchmark::State& state) {
  const auto& cs = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = cs[i++ & 4095];
    benchmark::DoNotOptimize(F(c.g, c.p, c.radius));
  }
  state.SetItemsProcessed(state.iterations());
}

double exactFn(const Gaussian2& g, const Eigen::Vector2d& p, double r) {
  return col::discProbability(g, p, r);
}

BENCHMARK(BM_Disc<exactFn>)->Name("discProbability/exact");
BENCHMARK(BM_Disc<col::halfPlaneBound>)->Name("discProbability/halfplane");
BENCHMARK(BM_Disc<col::annulusBound>)->Name("discProbability/annulus");
BENCHMARK(BM_Disc<col::discProbabilityReference>)->Name("discProbability/reference");

/// A seeded world of n circles, boxes, walls and (non-convex) polygons in a square of side
/// 4 sqrt(n) m (about the same density for every n).
col::StaticWorld world(int n) {
  std::mt19937_64 rng(3);
  const double half = 2.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> pos(-half, half), size(0.2, 1.0), ang(0.0, M_PI);
  std::vector<covnav::core::Obstacle> obs;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d c(pos(rng), pos(rng));
    const double s = size(rng);
    switch (i % 4) {
      case 0:
        obs.push_back(covnav::core::CircleObstacle{c, s});
        break;
      case 1:
        obs.push_back(covnav::core::BoxObstacle{c, {s, 0.5 * s}, ang(rng)});
        break;
      case 2: {
        const double a = ang(rng);
        obs.push_back(covnav::core::SegmentObstacle{
            c, c + 3.0 * s * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.1});
        break;
      }
      default:
        obs.push_back(covnav::core::PolygonObstacle{
            {c, c + Eigen::Vector2d(2 * s, 0), c + Eigen::Vector2d(2 * s, s),
             c + Eigen::Vector2d(s, s), c + Eigen::Vector2d(s, 2 * s),
             c + Eigen::Vector2d(0, 2 * s)}});
    }
  }
  return col::StaticWorld(std::move(obs));
}

void BM_WorldNearest(benchmark::State& state) {
  const auto w = world(static_cast<int>(state.range(0)));
  const double half = 2.0 * std::sqrt(static_cast<double>(state.range(0)));
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> pos(-half, half);
  for (auto _ : state) benchmark::DoNotOptimize(w.signedDistance({pos(rng), pos(rng)}));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldNearest)->Arg(10)->Arg(100)->Arg(1000);

void BM_WorldCollision(benchmark::State& state) {
  const auto w = world(static_cast<int>(state.range(0)));
  const double half = 2.0 * std::sqrt(static_cast<double>(state.range(0)));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-half, half);
  for (auto _ : state) benchmark::DoNotOptimize(w.inCollision({pos(rng), pos(rng)}, 0.3));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldCollision)->Arg(10)->Arg(100)->Arg(1000);

void BM_DistanceField(benchmark::State& state) {
  const auto w = world(300);
  const auto field = col::DistanceField::fromWorld(w, {0.1, 1.0});
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> pos(-30.0, 30.0);
  Eigen::Vector2d grad;
  for (auto _ : state) benchmark::DoNotOptimize(field.value({pos(rng), pos(rng)}, &grad));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DistanceField);

}  // namespace

BENCHMARK_MAIN();
