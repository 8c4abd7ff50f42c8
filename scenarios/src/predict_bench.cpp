#include "covnav/scenarios/predict_bench.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/core/quantile.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "covnav/prediction/synthetic_walkers.h"
#include "covnav/prediction/training.h"

namespace covnav::scenarios {

namespace {

namespace pred = covnav::prediction;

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

/// The timed callables of one benchmark: the predictor's own stages, the whole predictor, then
/// the predictors it is compared with.
struct StagePlan {
  std::vector<Stage> stages;
  std::size_t remainder;  ///< index into parts of the stage without a call; parts.size() = none
  std::vector<std::size_t> timed;  ///< stages[k] times parts[timed[k]]
  std::size_t full = 0;            ///< stages[full] is the whole predictor
};

/// The whole predictor as a timed callable (its output checked). With `reveal` and an online
/// predictor one call is a cycle: predict(), then reveal() of each agent's outcome, the truths
/// drawn once per scene (prepare) around the first prediction's top means, 1.5 sigma per axis.
Stage wholeStage(const std::string& name, pred::Predictor& predictor, bool reveal, unsigned seed) {
  auto* online = reveal ? dynamic_cast<pred::OnlinePredictor*>(&predictor) : nullptr;
  auto truths = std::make_shared<std::vector<std::vector<Eigen::Vector2d>>>();
  Stage s{name,
          [&predictor, online, truths, name](const pred::Observation& obs) {
            const auto out = predictor.predict(obs);
            checkOutput(out, obs, name);
            if (online) {
              for (std::size_t i = 0; i < out.size() && i < truths->size(); ++i)
                online->reveal(out[i], (*truths)[i]);
            }
            return out.size();
          },
          {},
          {},
          {}};
  if (online) {
    s.prepare = [&predictor, online, truths, seed](const pred::Observation& obs) {
      std::mt19937 rng(seed);
      std::normal_distribution<double> z(0.0, 1.5);
      const auto out = predictor.predict(obs);
      truths->assign(out.size(), {});
      for (std::size_t i = 0; i < out.size(); ++i) {
        for (const auto& step : out[i].steps) {
          const auto& g = step.top();
          const Eigen::Matrix2d l = g.cov().llt().matrixL();
          (*truths)[i].push_back(g.mean() + l * Eigen::Vector2d(z(rng), z(rng)));
        }
        online->reveal(out[i], (*truths)[i]);
      }
    };
  }
  return s;
}

/// The predictor's own stages, each timed alone, and the whole predictor last (its output
/// checked); a stage without a call is the remainder, p50 of the whole minus the other stages'
/// p50 (medians).
StagePlan planStages(const std::vector<pred::PredictorStage>& parts,
                     const std::unique_ptr<pred::Predictor>& predictor,
                     const PredictBenchOptions& o) {
  StagePlan plan;
  plan.remainder = parts.size();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].run) {
      plan.remainder = i;
      continue;
    }
    plan.timed.push_back(i);
    plan.stages.push_back({parts[i].name, parts[i].run, parts[i].prepare, {}, {}});
  }
  plan.full = plan.stages.size();
  plan.stages.push_back(wholeStage(o.predictor, *predictor, o.reveal, o.seed));
  return plan;
}

/// Times every stage on one scene: prepared, warmed up, then o.repeats calls (or more, to fill
/// o.min_seconds) of each, alternating call by call so that a change of the machine's load
/// affects all.
void timeStages(std::vector<Stage>& stages, const pred::Observation& scene,
                const PredictBenchOptions& o) {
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
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0;; ++r) {
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r >= o.repeats && elapsed_s >= o.min_seconds) break;
    for (auto& s : stages) {
      const double c0 = threadCpuSeconds();
      const auto w0 = std::chrono::steady_clock::now();
      sink = sink + s.call(scene);
      const auto w1 = std::chrono::steady_clock::now();
      s.cpu_ms.push_back(1e3 * (threadCpuSeconds() - c0));
      s.wall_ms.push_back(1e3 * std::chrono::duration<double>(w1 - w0).count());
    }
  }
}

/// The stage columns in pipeline order (parts[i]'s p50 per scene size, the remainder by
/// difference) and the note that says what each stage is.
void stageColumns(const std::vector<pred::PredictorStage>& parts, const StagePlan& plan,
                  const std::vector<std::vector<double>>& stage_p50, std::size_t sizes,
                  PredictBenchReport& report) {
  report.stage_p50_ms.assign(parts.size(), {});
  std::string& note = report.stages_note;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    report.stage_names.push_back(parts[i].name);
    std::string others;
    for (std::size_t t : plan.timed) others += " - " + parts[t].name;
    note += (note.empty() ? "" : "; ") + parts[i].name + " = " + parts[i].description +
            (i == plan.remainder ? " (p50" + others + ")" : "");
  }
  if (!note.empty()) note += "; medians of separately timed calls";
  for (std::size_t i = 0; i < sizes; ++i) {
    double rest = report.p50_ms[i];
    for (std::size_t k = 0; k < plan.timed.size(); ++k) {
      report.stage_p50_ms[plan.timed[k]].push_back(stage_p50[k][i]);
      rest -= stage_p50[k][i];
    }
    if (plan.remainder < parts.size()) report.stage_p50_ms[plan.remainder].push_back(rest);
  }
}

}  // namespace

std::string PredictBenchOptions::validate() const {
  if (split != "all5" && !pred::isSplitName(split)) return "unknown split '" + split + "'";
  if (!pred::PredictorRegistry::instance().contains(predictor))
    return "unknown predictor '" + predictor + "'";
  if (repeats < 1) return "repeats must be >= 1";
  if (!(min_seconds >= 0.0)) return "min_seconds must be >= 0";
  if (agents.empty()) return "no scene size";
  for (const auto& c : compare) {
    if (!pred::PredictorRegistry::instance().contains(c))
      return "unknown predictor '" + c + "' to compare with";
  }
  for (int n : agents)
    if (n < 1) return "a scene size must be >= 1";
  return {};
}

PredictBenchReport runPredictBenchmark(const PredictBenchOptions& o, bool progress) {
  if (const std::string p = o.validate(); !p.empty()) throw Error("bench predict: " + p);
  pred::setNetworkThreads(1);
  Eigen::setNbThreads(1);
  auto& registry = pred::PredictorRegistry::instance();
  PredictBenchReport report;
  report.options = o;
  const std::string models = pred::resolveModelsDir(o.models_dir);
  report.models_dir = models;
  pred::PredictorConfig config;
  config.models_dir = models;
  config.model_set = o.split;
  config.options.seed = o.seed;
  const auto predictor = registry.create(o.predictor, config);

  const std::vector<pred::PredictorStage> parts =
      o.stages ? predictor->stages() : std::vector<pred::PredictorStage>{};
  StagePlan plan = planStages(parts, predictor, o);
  std::vector<std::unique_ptr<pred::Predictor>> others;
  for (const auto& name : o.compare) {
    others.push_back(registry.create(name, config));
    plan.stages.push_back(wholeStage(name, *others.back(), o.reveal, o.seed));
  }
  std::vector<Stage>& stages = plan.stages;
  const Stage& full = stages[plan.full];
  report.compare_p50_ms.assign(o.compare.size(), {});
  report.compare_cpu_p50_ms.assign(o.compare.size(), {});

  if (progress)
    std::fprintf(stderr,
                 "bench predict: %s (%s, models %s), one thread, %d repeats%s per scene size\n",
                 o.predictor.c_str(), o.split.c_str(), models.c_str(), o.repeats,
                 o.min_seconds > 0 ? " (or more, to fill --min-seconds)" : "");
  std::vector<std::vector<double>> stage_p50(stages.size());
  for (int n : o.agents) {
    const auto scene = syntheticScene(n, o.seed, o.fixed_density);
    timeStages(stages, scene, o);
    report.p50_ms.push_back(quantile(full.wall_ms, 0.5));
    report.p95_ms.push_back(quantile(full.wall_ms, 0.95));
    report.cpu_p50_ms.push_back(quantile(full.cpu_ms, 0.5));
    report.cpu_p95_ms.push_back(quantile(full.cpu_ms, 0.95));
    for (std::size_t i = 0; i < stages.size(); ++i) {
      stage_p50[i].push_back(quantile(stages[i].wall_ms, 0.5));
    }
    for (std::size_t c = 0; c < o.compare.size(); ++c) {
      const Stage& s = stages[plan.full + 1 + c];
      report.compare_p50_ms[c].push_back(quantile(s.wall_ms, 0.5));
      report.compare_cpu_p50_ms[c].push_back(quantile(s.cpu_ms, 0.5));
    }
  }
  report.calls_per_size = full.wall_ms.size();
  stageColumns(parts, plan, stage_p50, o.agents.size(), report);
  return report;
}

std::string predictBenchJson(const PredictBenchReport& r) {
  nlohmann::json j;
  j["agents"] = r.options.agents;
  j["fixed_density"] = r.options.fixed_density;
  j["p50_ms"] = r.p50_ms;
  j["p95_ms"] = r.p95_ms;
  j["cpu_p50_ms"] = r.cpu_p50_ms;
  j["cpu_p95_ms"] = r.cpu_p95_ms;
  if (!r.stage_names.empty()) {
    for (std::size_t i = 0; i < r.stage_names.size(); ++i)
      j["stage_p50_ms"][r.stage_names[i]] = r.stage_p50_ms[i];
    j["stages_note"] = r.stages_note;
  }
  j["predictor"] = r.options.predictor;
  j["reveal"] = r.options.reveal;
  for (std::size_t c = 0; c < r.options.compare.size() && c < r.compare_p50_ms.size(); ++c) {
    j["compare"][r.options.compare[c]] = {{"p50_ms", r.compare_p50_ms[c]},
                                          {"cpu_p50_ms", r.compare_cpu_p50_ms[c]}};
  }
  j["split"] = r.options.split;
  j["models"] = r.models_dir;
  j["seed"] = r.options.seed;
  j["calls_per_size"] = r.calls_per_size;
  j["threads"] = 1;
  j["scene"] =
      "uniform in 15 x 15 m, speed U[0.8,1.6] m/s, uniform heading, 8 observed steps, "
      "dt 0.4 s, 12 steps";
  j["timing"] =
      "wall clock (steady_clock) and thread CPU time (CLOCK_THREAD_CPUTIME_ID) per "
      "predict() call after 10 warm-up calls; p50/p95 nearest rank";
  return j.dump(2);
}

}  // namespace covnav::scenarios
