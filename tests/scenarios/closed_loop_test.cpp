// Tests of the closed loop: the loop predictors, the runner (a short episode, determinism,
// collision kinds, the sanity gates), results and episode sets.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "common/standing_predictor.h"
#include "common/test_data.h"
#include "covnav/collision/static_world.h"
#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/navigation/navigation_loop.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/scenarios/closed_loop/episode_set.h"
#include "covnav/scenarios/closed_loop/evaluation.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/closed_loop/results.h"
#include "covnav/scenarios/closed_loop/runner.h"
#include "covnav/scenarios/plan_once.h"
#include "covnav/scenarios/scenario.h"

#ifndef COVNAV_TEST_SOURCE_ROOT
#define COVNAV_TEST_SOURCE_ROOT "."
#endif

namespace covnav::scenarios {
namespace {

using navigation::NavigationCycle;
using navigation::NavigationLoop;
using navigation::NavigationLoopOptions;
using navigation::VelocityCommand;

namespace fs = std::filesystem;

std::string modelsDir() { return std::string(COVNAV_TEST_SOURCE_ROOT) + "/models"; }

// ---- loop predictors -----------------------------------------------------------------------

/// One walker `id` observed at 0.6 s (0, 0) and 1.0 s (0.4, 0); t0 1.0 s.
prediction::Observation oneWalker(int id) {
  prediction::Observation obs;
  obs.t0_s = 1.0;
  core::AgentTrack a;
  a.id = id;
  a.append(0.6, {0.0, 0.0});
  a.append(1.0, {0.4, 0.0});
  obs.agents = {a};
  return obs;
}

TEST(LoopPredictors, OracleFollowsTheRecordedFutureWithATinyCovariance) {
  const prediction::Observation obs = oneWalker(7);
  core::AgentTrack future;
  future.id = 7;
  future.append(1.667, {1.0, 0.5});  // another rate than the 0.4 s grid
  future.append(2.333, {1.6, 1.0});
  const FuturePredictor oracle(0.02);
  EXPECT_TRUE(isOracleLoopPredictor("oracle"));
  const auto p = oracle.predictWithFuture(obs, {future});
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].steps.size(), 12u);
  // Step 1 at t = 1.4: between (1.0; 0.4, 0) and (1.667; 1.0, 0.5).
  const double f = 0.4 / 0.667;
  EXPECT_NEAR(p[0].steps[0].mean().x(), 0.4 + f * 0.6, 1e-9);
  EXPECT_NEAR(p[0].steps[0].mean().y(), f * 0.5, 1e-9);
  // After the recording ends (2.333 s): constant velocity of its last segment.
  const Eigen::Vector2d v = Eigen::Vector2d(0.6, 0.5) / 0.666;
  EXPECT_NEAR(p[0].steps[11].mean().x(), 1.6 + (5.8 - 2.333) * v.x(), 1e-9);
  EXPECT_NEAR(p[0].steps[11].components()[0].gaussian.cov()(0, 0), 0.02 * 0.02, 1e-15);
  EXPECT_THROW(oracle.predict(obs), Error);
}

/// A base predictor for the transforms: two components per step k (0-based), means (k, 1) and
/// (k, 3).
class TwoHumpsPredictor final : public prediction::Predictor {
 public:
  std::string name() const override { return "humps"; }
  std::vector<core::PredictedTrajectory> predict(
      const prediction::Observation& obs) const override {
    const Eigen::Matrix2d c1 = Eigen::Vector2d(0.1, 0.2).asDiagonal();
    const Eigen::Matrix2d c2 = Eigen::Vector2d(0.3, 0.1).asDiagonal();
    return test::predictEachAgent(obs, [&](const core::AgentTrack&, int step) {
      const double k = step - 1;
      return core::GaussianMixture2(std::vector<core::GaussianMixture2::Component>{
          {0.25, core::Gaussian2({k, 1.0}, c1)}, {0.75, core::Gaussian2({k, 3.0}, c2)}});
    });
  }
};

TEST(LoopPredictors, TrueMeanMovesTheBaseOntoTheTruthAndSharpDropsItsSpread) {
  const prediction::Observation obs = oneWalker(3);
  core::AgentTrack future;
  future.id = 3;
  future.append(1.4, {1.0, 0.5});
  future.append(1.8, {1.5, 1.0});
  const auto truth = FuturePredictor().predictWithFuture(obs, {future});
  const TrueMeanPredictor truemean(std::make_unique<TwoHumpsPredictor>());
  EXPECT_EQ(truemean.name(), "truemean_humps");
  EXPECT_THROW(truemean.predict(obs), Error);  // an oracle
  const auto moved = truemean.predictWithFuture(obs, {future});
  const auto base = TwoHumpsPredictor().predict(obs);
  ASSERT_EQ(moved.size(), 1u);
  ASSERT_EQ(moved[0].steps.size(), base[0].steps.size());
  for (std::size_t k = 0; k < moved[0].steps.size(); ++k) {
    const auto& m = moved[0].steps[k];
    EXPECT_NEAR((m.mean() - truth[0].steps[k].mean()).norm(), 0.0, 1e-12) << k;
    // Moved as a whole: the same weights, covariances and spacing of the components.
    ASSERT_EQ(m.size(), 2u);
    for (std::size_t c = 0; c < 2; ++c) {
      const auto& b = base[0].steps[k].components()[c];
      EXPECT_EQ(m.components()[c].weight, b.weight);
      EXPECT_EQ(m.components()[c].gaussian.cov(), b.gaussian.cov());
    }
    EXPECT_NEAR((m.components()[1].gaussian.mean() - m.components()[0].gaussian.mean() -
                 Eigen::Vector2d(0.0, 2.0))
                    .norm(),
                0.0, 1e-12);
  }
  // truemean<S>_: the same move, every covariance scaled by S^2.
  const TrueMeanPredictor half(std::make_unique<TwoHumpsPredictor>(), 0.5);
  EXPECT_EQ(half.name(), "truemean0.5_humps");
  const auto h = half.predictWithFuture(obs, {future});
  for (std::size_t k = 0; k < h[0].steps.size(); ++k) {
    EXPECT_NEAR((h[0].steps[k].mean() - truth[0].steps[k].mean()).norm(), 0.0, 1e-12) << k;
    for (std::size_t c = 0; c < 2; ++c)
      EXPECT_NEAR((h[0].steps[k].components()[c].gaussian.cov() -
                   0.25 * base[0].steps[k].components()[c].gaussian.cov())
                      .norm(),
                  0.0, 1e-15);
  }
  EXPECT_THROW(TrueMeanPredictor(std::make_unique<TwoHumpsPredictor>(), 0.0), Error);
  EXPECT_THROW(TrueMeanPredictor(std::make_unique<TwoHumpsPredictor>(), 5.0), Error);
  const SharpPredictor sharp(std::make_unique<TwoHumpsPredictor>(), 0.05);
  EXPECT_EQ(sharp.name(), "sharp_humps");
  const auto s = sharp.predict(obs);
  ASSERT_EQ(s[0].steps.size(), base[0].steps.size());
  for (std::size_t k = 0; k < s[0].steps.size(); ++k) {
    ASSERT_EQ(s[0].steps[k].size(), 1u);
    EXPECT_NEAR((s[0].steps[k].mean() - Eigen::Vector2d(double(k), 2.5)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s[0].steps[k].top().cov() - 0.0025 * Eigen::Matrix2d::Identity()).norm(), 0.0,
                1e-15);
  }
  EXPECT_THROW(SharpPredictor(std::make_unique<TwoHumpsPredictor>(), 0.0), Error);
}

TEST(LoopPredictors, TransformNamesTakeAnOfflineBaseThatDoesNotSeeTheFuture) {
  EXPECT_EQ(loopPredictorsProblem({"truemean_cv", "sharp_covnet_gsm", "cv", "truemean0.5_cv"}), "");
  for (const char* bad : {"truemean9_cv", "truemeanx_cv", "truemean0_cv", "truemeannan_cv"})
    EXPECT_NE(loopPredictorsProblem({bad}).find("spread scale"), std::string::npos) << bad;
  EXPECT_NE(loopPredictorsProblem({"truemean0.5_"}), "");
  EXPECT_NE(
      test::errorOf([] { makeLoopPredictor("truemean9_cv", modelsDir(), "eth"); }).find("(0, 4]"),
      std::string::npos);
  EXPECT_TRUE(isOracleLoopPredictor("truemean0.25_cv"));
  EXPECT_EQ(makeLoopPredictor("truemean0.25_cv", modelsDir(), "eth")->name(), "truemean0.25_cv");
  EXPECT_NE(loopPredictorsProblem({"truemean_nope"}).find("unknown base"), std::string::npos);
  EXPECT_NE(loopPredictorsProblem({"sharp_sfm_gtgoal"}).find("future"), std::string::npos);
  EXPECT_NE(loopPredictorsProblem({"truemean_"}), "");
  EXPECT_TRUE(isOracleLoopPredictor("truemean_cv"));
  EXPECT_TRUE(readsTheReplayedFuture("truemean_cv"));
  EXPECT_FALSE(isOracleLoopPredictor("sharp_cv"));
  EXPECT_FALSE(readsTheReplayedFuture("sfm_gtgoal"));
  const auto t = makeLoopPredictor("truemean_cv", modelsDir(), "eth");
  ASSERT_NE(dynamic_cast<const TrueMeanPredictor*>(t.get()), nullptr);
  EXPECT_EQ(t->name(), "truemean_cv");
  EXPECT_NE(
      dynamic_cast<const SharpPredictor*>(makeLoopPredictor("sharp_cv", modelsDir(), "eth").get()),
      nullptr);
  EXPECT_NE(test::errorOf([] {
              makeLoopPredictor("truemean_cv_igsm", modelsDir(), "eth");
            }).find("online"),
            std::string::npos);
}

TEST(LoopPredictors, NamesAreTheRegistryPlusOracleAndNone) {
  const auto names = loopPredictorNames();
  for (const char* n : {"cv", "covnet", "sfm_fp", "oracle", "none"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  EXPECT_EQ(makeLoopPredictor("none", modelsDir(), "eth"), nullptr);
  EXPECT_NE(test::errorOf([] { makeLoopPredictor("nope", "", "eth"); }).find("oracle"),
            std::string::npos);
}

// ---- the runner ----------------------------------------------------------------------------

/// A 12 m x 10 m hall with a pillar, a synthetic crossing crowd, and episodes across it.
std::string hall(int pedestrians, const std::string& episodes, std::uint64_t seed = 5) {
  return "covnav_scenario: 1\nname: hall\nmap:\n  bounds: {min: [-6, -5], max: [6, 5]}\n"
         "  obstacles:\n    - circle: {center: [3.0, 3.0], radius: 0.5}\n"
         "episodes:\n" +
         episodes + "delta: 0.05\npredictor: {name: cv, model_set: all5}\n" +
         "crowd: {source: synthetic, pattern: crossing, pedestrians: " +
         std::to_string(pedestrians) + ", seed: " + std::to_string(seed) + ", duration: 120}\n";
}

/// Quadrant to quadrant across both streams, clear of the streams' entries at the map's edges.
const char* kEpisodes =
    "  - {start: [-3.5, -3.0], goal: [2.0, 2.5], time: 10.0}\n"
    "  - {start: [-3.0, 3.0], goal: [3.0, -3.0], time: 20.0}\n"
    "  - {start: [3.5, -3.0], goal: [-3.0, 2.5], time: 30.0}\n"
    "  - {start: [2.0, 3.0], goal: [-3.5, -3.0], time: 40.0}\n"
    "  - {start: [-3.0, -2.5], goal: [2.0, 3.5], time: 50.0}\n"
    "  - {start: [-3.5, 2.5], goal: [3.5, -2.5], time: 60.0}\n"
    "  - {start: [3.5, -2.5], goal: [-3.5, 3.0], time: 70.0}\n"
    "  - {start: [2.0, 3.5], goal: [-3.0, -3.0], time: 80.0}\n";

ClosedLoopOptions fastOptions(const Scenario& s, const std::string& predictor) {
  ClosedLoopOptions o = closedLoopOptionsFor(s);
  o.predictor = predictor;
  o.models_dir = modelsDir();
  o.planner.iterations = 200;
  o.planner.refine_iterations = 5;
  o.planner.cpu_time_budget = true;
  return o;
}

TEST(ClosedLoop, ShortEpisodeOnASyntheticScenario) {
  const Scenario s = parseScenario(hall(2, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv");
  o.record_trace = true;
  const ClosedLoopRunner runner(s, o);
  const EpisodeResult r = runner.run(0);
  EXPECT_EQ(r.status, EpisodeStatus::kSuccess) << r.message;
  const double straight = (s.episodes[0].goal_m - s.episodes[0].start_m).norm();
  EXPECT_NEAR(r.straight_line_m, straight, 1e-12);
  EXPECT_NEAR(r.time_limit_s, 3.0 * straight / 1.2, 1e-9);
  // The robot drove at least the straight line less the goal tolerance, within the speed limit.
  EXPECT_GE(r.path_length_m, straight - 0.3 - 1e-6);
  EXPECT_LE(r.path_length_m, 1.2 * r.duration_s + 1e-6);
  EXPECT_NEAR(r.time_to_goal_s, r.duration_s, 1e-9);
  // One cycle per 0.4 s.
  EXPECT_EQ(r.cycles, static_cast<int>(std::ceil(r.duration_s / 0.4 - 1e-9)));
  EXPECT_EQ(r.cycle_log.size(), static_cast<std::size_t>(r.cycles));
  EXPECT_TRUE(r.has_promise);
  EXPECT_LE(r.promised_risk_estimate, r.promised_risk + 1e-12);
  EXPECT_GT(r.min_clearance_m, 0.0);
  double bound = 0.0;
  for (const auto& c : r.cycle_log) {
    EXPECT_GE(c.planning_ms, 0.0);
    EXPECT_LE(c.iterations, 201u);
    bound += c.risk_bound;
  }
  EXPECT_NEAR(r.promised_risk, std::min(1.0, bound), 1e-12);
  // The trace: one frame per 0.1 s control step plus the first.
  EXPECT_NEAR(static_cast<double>(r.trace.steps.size()), r.duration_s / 0.1 + 1.0, 1.0);
  EXPECT_EQ(r.trace.cycles.size(), static_cast<std::size_t>(r.cycles));
  // The robot's states: the start, then one per control step, the last where the goal was
  // reached; their polyline is the driven path.
  ASSERT_EQ(r.robot.size(), r.trace.steps.size());
  EXPECT_NEAR(r.robot.front().x_m, s.episodes[0].start_m.x(), 1e-12);
  EXPECT_NEAR(r.robot.front().t_s, s.episodes[0].start_time_s, 1e-12);
  EXPECT_NEAR(r.robot.back().t_s, s.episodes[0].start_time_s + r.duration_s, 1e-9);
  const Eigen::Vector2d end(r.robot.back().x_m, r.robot.back().y_m);
  EXPECT_NEAR((end - s.episodes[0].goal_m).norm(), r.final_distance_m, 1e-9);
  // Inside the goal disc, at most one integration sub-step (0.05 s at 1.2 m/s) past its edge:
  // the goal is checked at the sub-steps.
  EXPECT_LE(r.final_distance_m, 0.3);
  EXPECT_GE(r.final_distance_m, 0.3 - 1.2 * 0.05);
  double polyline = 0.0;
  for (std::size_t i = 1; i < r.robot.size(); ++i) {
    EXPECT_GT(r.robot[i].t_s, r.robot[i - 1].t_s);
    EXPECT_LE(r.robot[i].v_mps, 1.2 + 1e-9);
    polyline +=
        std::hypot(r.robot[i].x_m - r.robot[i - 1].x_m, r.robot[i].y_m - r.robot[i - 1].y_m);
  }
  EXPECT_LE(polyline, r.path_length_m + 1e-9);  // chords of the driven arcs
  EXPECT_GE(polyline, r.path_length_m - 0.01);
  // Written compactly (millimetres) and read back.
  const EpisodeResult back = episodeFromJson(episodeToJson(r), "x:1");
  ASSERT_EQ(back.robot.size(), r.robot.size());
  EXPECT_NEAR(back.robot.back().x_m, r.robot.back().x_m, 5e-4);
  EXPECT_NEAR(back.final_distance_m, r.final_distance_m, 1e-12);
  EXPECT_THROW(runner.run(99), Error);
}

// The set model (risk model set:A) with a conformal predictor: the predictor is built at A (a
// level below what its 133 calibration pedestrians support is refused), and the promise is A per
// predicted agent and grid instant the executed span was checked at, not delta.
TEST(ClosedLoop, SetModelPromisesAlphaPerAgentAndInstant) {
  const Scenario s = parseScenario(hall(4, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv_conf");
  o.planner.risk.parseModel("set:0.02");
  const ClosedLoopRunner runner(s, o);
  const EpisodeResult r = runner.run(0);
  EXPECT_NE(r.status, EpisodeStatus::kError) << r.message;
  EXPECT_EQ(r.risk_model, "set:0.02");
  EXPECT_TRUE(r.has_promise);
  EXPECT_TRUE(std::isnan(r.delta));
  double bound = 0.0;
  int checked = 0;
  for (const auto& c : r.cycle_log) {
    bound += c.risk_bound;
    // Every predicted agent's set at one grid instant at least, per executed cycle.
    if (c.pedestrians > 0) {
      EXPECT_GE(c.risk_bound, 0.02 * c.pedestrians - 1e-12) << c.t_s;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_NEAR(r.promised_risk, std::min(1.0, bound), 1e-12);
  ClosedLoopOptions too_small = o;
  too_small.planner.risk.parseModel("set:0.001");
  EXPECT_THROW(ClosedLoopRunner(s, too_small), Error);
}

// One promise per drive: the loop allocates the budget over the cycles, each plan is made under its
// cycle's allocation, and the drive's promise (the executed bounds summed) stays within the budget
// while every cycle keeps its allocation. The episode records the budget as its delta and its
// risk model as "... per-drive"; the evaluation's tasks run each budget after the deltas.
TEST(ClosedLoop, ARiskBudgetPerDriveIsAllocatedOverTheDrive) {
  const Scenario s = parseScenario(hall(6, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv");
  o.risk_budget = 0.05;
  const ClosedLoopRunner runner(s, o);
  const EpisodeResult r = runner.run(0);
  EXPECT_NE(r.status, EpisodeStatus::kError) << r.message;
  EXPECT_EQ(r.risk_model, recordedRiskModel(o));
  EXPECT_NE(r.risk_model.find(" per-drive"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.delta, 0.05);
  EXPECT_DOUBLE_EQ(r.risk_budget, 0.05);
  double bound = 0.0;
  bool over = false;
  for (const auto& c : r.cycle_log) {
    ASSERT_TRUE(std::isfinite(c.allocation));
    EXPECT_LE(c.allocation, 0.05 - bound + 1e-12);  // never more than what is left
    over |= c.risk_bound > c.allocation * (1.0 + 1e-9);
    bound += c.risk_bound;
  }
  EXPECT_NEAR(r.promised_risk, std::min(1.0, bound), 1e-12);
  if (!over) EXPECT_LE(r.promised_risk, 0.05 * (1.0 + 1e-9));
  const EpisodeResult back = episodeFromJson(episodeToJson(r), "x:1");
  EXPECT_DOUBLE_EQ(back.risk_budget, 0.05);
  EXPECT_DOUBLE_EQ(back.cycle_log.front().allocation, r.cycle_log.front().allocation);
  // A delta per plan records no budget and no allocation.
  const EpisodeResult per_plan = ClosedLoopRunner(s, fastOptions(s, "cv")).run(0);
  EXPECT_TRUE(std::isnan(per_plan.risk_budget));
  EXPECT_TRUE(std::isnan(per_plan.cycle_log.front().allocation));
  ClosedLoopOptions bad = o;
  bad.risk_budget = 1.5;
  EXPECT_THROW(ClosedLoopRunner(s, bad), Error);
  // The scenario's pace reaches the loop, and a pace other than the default is a row of its own.
  Scenario paced = s;
  paced.risk_budget = 0.05;
  paced.budget_pace = 1.0;
  const ClosedLoopOptions po = closedLoopOptionsFor(paced);
  EXPECT_DOUBLE_EQ(po.budget_pace, 1.0);
  EXPECT_EQ(recordedRiskModel(po), recordedRiskModel(o) + " pace 1");
  // So does the budget's plan delta; one above 0 is named (the default, 0.3, too), 0 is not.
  Scenario factored = paced;
  factored.budget_pace = navigation::RiskBudget::kDefaultPace;
  factored.budget_plan_delta = 0.2;
  const ClosedLoopOptions fo = closedLoopOptionsFor(factored);
  EXPECT_DOUBLE_EQ(fo.budget_plan_delta, 0.2);
  const std::string fo_name = recordedRiskModel(fo);
  EXPECT_EQ(fo_name.substr(fo_name.size() - 19), " per-drive plan 0.2") << fo_name;
  factored.budget_plan_delta = 0.0;
  const std::string one_name = recordedRiskModel(closedLoopOptionsFor(factored));
  EXPECT_EQ(one_name.substr(one_name.size() - 10), " per-drive") << one_name;

  EvaluationOptions e;
  e.scenario_files = {"hall.yaml"};
  e.predictors = {"cv", "none"};
  e.deltas = {0.05};
  e.risk_budgets = {0.01, 0.05};
  e.episodes = 2;
  EXPECT_EQ(e.validate(), "");
  const auto tasks = evaluationTasks(e, {s});
  // cv: 2 episodes at delta 0.05, then at each budget; none: one run per episode.
  ASSERT_EQ(tasks.size(), 8u);
  EXPECT_FALSE(tasks[0].per_drive);
  EXPECT_TRUE(tasks[2].per_drive);
  EXPECT_DOUBLE_EQ(tasks[2].delta, 0.01);
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, s, tasks[4]).risk_budget, 0.05);
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, s, tasks[0]).risk_budget, 0.0);
  EXPECT_FALSE(tasks[6].per_drive);
  // A scenario that sets its own budget runs it, per drive, beside the deltas; the per-plan
  // tasks stay per plan.
  Scenario with_budget = s;
  with_budget.risk_budget = 0.02;
  e.risk_budgets.clear();
  const auto own = evaluationTasks(e, {with_budget});
  ASSERT_EQ(own.size(), 6u);  // cv: 2 at delta 0.05, 2 at the scenario's budget; none: 2
  EXPECT_TRUE(own[2].per_drive);
  EXPECT_DOUBLE_EQ(own[2].delta, 0.02);
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, with_budget, own[0]).risk_budget, 0.0);
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, with_budget, own[2]).risk_budget, 0.02);
  // The pace: the scenario's (the default, all that is left) unless the run gives one.
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, with_budget, own[2]).budget_pace,
                   navigation::RiskBudget::kDefaultPace);
  e.budget_pace = 1.0;
  EXPECT_DOUBLE_EQ(taskLoopOptions(e, with_budget, own[2]).budget_pace, 1.0);
  EXPECT_EQ(e.validate(), "");
  e.budget_pace = 101.0;
  EXPECT_NE(e.validate().find("pace"), std::string::npos);
  e.budget_pace = 0.0;
  e.risk_budgets = {1.0};
  EXPECT_NE(e.validate().find("risk budget"), std::string::npos);
}

// A controller drives the same loop: the same contacts, report columns and files, no promise;
// its rows stay apart from the planner's, and `covnav run` runs each controller once per
// predictor and episode.
TEST(ClosedLoop, AControllerDrivesTheSameLoopWithoutAPromise) {
  const Scenario s = parseScenario(hall(6, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv");
  o.controller.name = "mpc";
  const EpisodeResult r = ClosedLoopRunner(s, o).run(0);
  EXPECT_NE(r.status, EpisodeStatus::kError) << r.message;
  EXPECT_EQ(r.controller, "mpc");
  EXPECT_EQ(r.risk_model, "none");
  EXPECT_FALSE(r.has_promise);
  EXPECT_TRUE(std::isnan(r.delta));
  EXPECT_EQ(r.promised_risk, 0.0);
  ASSERT_FALSE(r.cycle_log.empty());
  EXPECT_EQ(r.cycle_log.front().status, "solved");
  EXPECT_GE(r.cycle_log.front().planning_ms, 0.0);
  const EpisodeResult back = episodeFromJson(episodeToJson(r), "x:1");
  EXPECT_EQ(back.controller, "mpc");
  EpisodeResult planner_row = ClosedLoopRunner(s, fastOptions(s, "cv")).run(0);
  EXPECT_EQ(planner_row.controller, "planner");
  EXPECT_NE(episodeKey(planner_row), episodeKey(r));
  const auto rows = aggregateEpisodes({r, planner_row});
  ASSERT_EQ(rows.size(), 2u);
  const std::string md = resultsMarkdown(rows);
  EXPECT_NE(md.find("| mpc (cv) |"), std::string::npos) << md;

  EvaluationOptions e;
  e.scenario_files = {"hall.yaml"};
  e.predictors = {"cv"};
  e.controllers = {"planner", "orca"};
  e.risk_models = {"chance", "margin:0.3"};
  e.episodes = 2;
  EXPECT_EQ(e.validate(), "");
  const auto tasks = evaluationTasks(e, {s});
  ASSERT_EQ(tasks.size(), 6u);  // orca: 2; the planner: 2 per risk model
  EXPECT_EQ(tasks[0].controller, "orca");
  EXPECT_EQ(tasks[0].risk_model, "none");
  EXPECT_TRUE(std::isnan(tasks[0].delta));
  EXPECT_EQ(taskLoopOptions(e, s, tasks[0]).controller.name, "orca");
  EXPECT_EQ(tasks[2].controller, "planner");
  e.controllers = {"pid"};
  EXPECT_NE(e.validate().find("unknown controller"), std::string::npos);
}

// `covnav run --episode K` (EvaluationOptions::only_episodes) runs only those episodes, each under
// its own index (so with the random streams of the full run), in every row, and refuses an index
// that no scenario has.
TEST(ClosedLoop, OnlyTheChosenEpisodesRunUnderTheirOwnIndices) {
  const Scenario s = parseScenario(hall(6, kEpisodes), "hall.yaml", ".");
  EvaluationOptions e;
  e.scenario_files = {"hall.yaml"};
  e.predictors = {"cv"};
  e.deltas = {0.05};
  e.risk_budgets = {0.01};
  e.only_episodes = {5, 2};
  const auto tasks = evaluationTasks(e, {s});
  ASSERT_EQ(tasks.size(), 4u);  // 2 episodes at the delta, 2 at the budget
  EXPECT_EQ(tasks[0].episode, 2u);
  EXPECT_EQ(tasks[1].episode, 5u);
  EXPECT_EQ(tasks[2].episode, 2u);
  EXPECT_TRUE(tasks[2].per_drive);
  // The same tasks as in the full list, in its order.
  EvaluationOptions all = e;
  all.only_episodes.clear();
  std::vector<EvaluationTask> kept;
  for (const auto& t : evaluationTasks(all, {s}))
    if (t.episode == 2 || t.episode == 5) kept.push_back(t);
  ASSERT_EQ(kept.size(), tasks.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].episode, tasks[i].episode);
    EXPECT_EQ(kept[i].delta, tasks[i].delta);
  }
  // Within --episodes: the first 3 hold episode 2, not 5.
  e.episodes = 3;
  EXPECT_NE(test::errorOf([&] { evaluationTasks(e, {s}); }).find("episode 5"), std::string::npos);
  e.episodes = 0;
  e.only_episodes = {8};  // the hall has 8 episodes, 0 to 7
  EXPECT_NE(test::errorOf([&] { evaluationTasks(e, {s}); }).find("no scenario"), std::string::npos);
}

/// Everything of a result but the latencies (which are measured, not replayed).
std::string withoutTimings(EpisodeResult r) {
  for (auto& c : r.cycle_log) c.prediction_ms = c.planning_ms = c.refine_ms = 0.0;
  return episodeToJson(r);
}

TEST(ClosedLoop, ReplayIsDeterministicWhateverRanBefore) {
  const Scenario s = parseScenario(hall(12, kEpisodes), "hall.yaml", ".");
  const ClosedLoopRunner a(s, fastOptions(s, "cv"));
  const std::string first = withoutTimings(a.run(1));
  a.run(2);  // other episodes in between change OMPL's process-wide seed stream
  const ClosedLoopRunner b(s, fastOptions(s, "cv"));
  b.run(3);
  EXPECT_EQ(withoutTimings(b.run(1)), first);
  EXPECT_EQ(withoutTimings(a.run(1)), first);
}

// Through a tracker the loop sees fewer, later, noisier people and some that are not there; the
// episode records the tracker, replays identically, and its collisions are the true crowd's.
TEST(ClosedLoop, ATrackerChangesWhatTheLoopSeesNotTheCrowd) {
  const Scenario s = parseScenario(hall(12, kEpisodes), "hall.yaml", ".");
  const ClosedLoopOptions perfect = fastOptions(s, "cv");
  ClosedLoopOptions tracked = perfect;
  tracked.tracker.noise_m = 0.1;
  tracked.tracker.dropout = 0.3;
  tracked.tracker.latency_ms = 300.0;
  tracked.tracker.range_m = 4.0;
  tracked.tracker.ghosts_per_s = 1.0;
  const ClosedLoopRunner a(s, perfect), b(s, tracked);
  const EpisodeResult ra = a.run(1), rb = b.run(1);
  EXPECT_EQ(ra.tracker, "");
  EXPECT_EQ(rb.tracker, "noise 0.1 m, dropout 0.3, latency 300 ms, range 4 m, ghosts 1/s");
  EXPECT_NE(rb.status, EpisodeStatus::kError) << rb.message;
  EXPECT_EQ(withoutTimings(b.run(1)), withoutTimings(rb));
  EXPECT_NE(withoutTimings(ra), withoutTimings(rb));
  // Round trip of the recorded tracker; the report keeps the rows apart.
  EXPECT_EQ(episodeFromJson(episodeToJson(rb), "x:1").tracker, rb.tracker);
  const auto rows = aggregateEpisodes({ra, rb});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NE(rows[0].motion, rows[1].motion);
  ClosedLoopOptions oracle = tracked;
  oracle.predictor = FuturePredictor::kName;
  EXPECT_NE(oracle.validate().find("not a tracker's output"), std::string::npos);
  oracle.predictor = "truemean_cv";  // reads the recorded future too
  EXPECT_NE(oracle.validate().find("not a tracker's output"), std::string::npos);
  oracle.predictor = "sharp_cv";  // does not
  EXPECT_EQ(oracle.validate(), "");
  tracked.tracker.dropout = 1.0;
  EXPECT_NE(tracked.validate().find("dropout"), std::string::npos);
}

TEST(ClosedLoop, PedestrianWalkingIntoTheStandingRobotIsCountedApart) {
  // A recorded file: one walker heading for the robot's start at 1.5 m/s, 0.65 m away (just
  // clear of contact at 0.6 m) when the episode starts: it reaches the robot before the robot
  // (at rest, 1 m/s^2) exceeds 0.05 m/s.
  const fs::path root = fs::temp_directory_path() / "covnav_loop_walk_in";
  fs::create_directories(root / "corridor" / "test");
  const double x_start = 0.65 + 1.5 * 2.0;  // at t = 2.0 s it is 0.65 m from the origin
  std::ofstream(root / "corridor" / "test" / "corridor.txt")
      << test::walkersToText({{1, {x_start, 0.0}, {-1.5, 0.0}, 0, 12}});
  const std::string text =
      "covnav_scenario: 1\nname: walk_in\nmap:\n  bounds: {min: [-6, -5], max: [6, 5]}\n"
      "episodes:\n  - {start: [0, 0], goal: [0, -4], time: 2.0}\ndelta: 0.05\n"
      "crowd: {source: eth_ucy, file: corridor/test/corridor.txt}\n";
  const Scenario s = parseScenario(text, "walk_in.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "none");
  o.data_root = root.string();
  const EpisodeResult r = ClosedLoopRunner(s, o).run(0);
  EXPECT_EQ(r.status, EpisodeStatus::kCollision) << r.message;
  EXPECT_TRUE(r.collision);
  EXPECT_TRUE(r.collision_robot_stopped) << r.message;
  EXPECT_EQ(r.collision_agent, 1);
  // Contact at 0.6 m: 0.05 m to close at 1.5 m/s (plus the robot's own few millimetres).
  EXPECT_NEAR(r.collision_time_s, 2.0 + 0.05 / 1.5, 0.01);
  EXPECT_FALSE(r.has_promise);
  // Tracked from the first cycle (2.0 s), but 0.03 s before the contact: too late for any plan.
  EXPECT_TRUE(r.collision_unobserved) << r.message;
  // One tracked from the first cycle that crosses the driving robot's path about 0.9 s later:
  // observed in time, the robot moving, an avoidable collision (the `none` planner ignores it).
  std::ofstream(root / "corridor" / "test" / "corridor.txt")
      << test::walkersToText({{4, {1.8, -0.72}, {-1.5, 0.0}, 50, 10}});
  const EpisodeResult seen = ClosedLoopRunner(s, o).run(0);
  EXPECT_TRUE(seen.collision) << seen.message;
  EXPECT_GT(seen.collision_time_s, 2.0 + 0.4) << seen.message;
  EXPECT_FALSE(seen.collision_robot_stopped) << seen.message;
  EXPECT_FALSE(seen.collision_unobserved) << seen.message;
  // A pedestrian whose recording starts (frame 60, t = 2.4 s) right beside the robot, which no
  // cycle could have observed: counted as unobserved.
  std::ofstream(root / "corridor" / "test" / "corridor.txt")
      << test::walkersToText({{2, {0.4, 0.1}, {0.0, 1.0}, 60, 10}});
  const EpisodeResult u = ClosedLoopRunner(s, o).run(0);
  EXPECT_TRUE(u.collision) << u.message;
  EXPECT_TRUE(u.collision_unobserved) << u.message;
  EXPECT_NEAR(u.collision_time_s, 2.4, 1e-9);
  // One that appears (t = 2.4 s) 0.9 m away and walks in at 1.5 m/s: the cycle at 2.4 s sees it,
  // but the contact comes about 0.2 s later, before a replanning period has passed: still
  // unobserved (no plan had a period to react).
  std::ofstream(root / "corridor" / "test" / "corridor.txt")
      << test::walkersToText({{3, {0.9, -0.08}, {-1.5, 0.0}, 60, 10}});
  const EpisodeResult late = ClosedLoopRunner(s, o).run(0);
  EXPECT_TRUE(late.collision) << late.message;
  EXPECT_GT(late.collision_time_s, 2.4 + 0.05) << late.message;
  EXPECT_LT(late.collision_time_s, 2.4 + 0.4) << late.message;
  EXPECT_TRUE(late.collision_unobserved) << late.message;
  fs::remove_all(root);
}

/// A one-file recorded crowd for the runner tests: `walkers` in ROOT/corridor/test/corridor.txt
/// and a 12 m x 10 m map with one episode from (0, 0) to `goal` at 2.0 s.
struct RecordedCorridor {
  fs::path root;
  Scenario scenario;
  RecordedCorridor(const std::string& tag, const std::vector<test::Walker>& walkers,
                   const std::string& episode = "{start: [0, 0], goal: [0, -4], time: 2.0}") {
    root = fs::temp_directory_path() / ("covnav_loop_" + tag);
    fs::create_directories(root / "corridor" / "test");
    std::ofstream(root / "corridor" / "test" / "corridor.txt") << test::walkersToText(walkers);
    scenario = parseScenario(
        "covnav_scenario: 1\nname: " + tag +
            "\nmap:\n  bounds: {min: [-6, -5], max: [6, 5]}\nepisodes:\n  - " + episode +
            "\ndelta: 0.05\ncrowd: {source: eth_ucy, file: corridor/test/corridor.txt}\n",
        tag + ".yaml", ".");
  }
  ~RecordedCorridor() { fs::remove_all(root); }
  EpisodeResult run(const std::string& predictor) const {
    ClosedLoopOptions o = fastOptions(scenario, predictor);
    o.data_root = root.string();
    return ClosedLoopRunner(scenario, o).run(0);
  }
};

// A pedestrian whose recording starts at a cycle's first instant (t = 2.4 s) on the robot: the
// contact ends the episode at that instant, which the cycle's plan covers (its first step) and
// the lower estimate samples, so the bound is not below the estimate (it was 0 before).
TEST(ClosedLoop, AContactAtACycleStartIsInThatCyclesBound) {
  const RecordedCorridor c("cycle_start", {{2, {0.0, -0.45}, {0.0, 0.5}, 60, 10}});
  const EpisodeResult r = c.run("oracle");
  ASSERT_TRUE(r.collision) << r.message;
  EXPECT_NEAR(r.collision_time_s, 2.4, 1e-9);
  ASSERT_FALSE(r.cycle_log.empty());
  EXPECT_NEAR(r.cycle_log.back().t_s, 2.4, 1e-9) << "the contact ends the cycle that starts then";
  EXPECT_GT(r.cycle_log.back().risk_estimate, 0.5);
  EXPECT_GE(r.cycle_log.back().risk_bound, r.cycle_log.back().risk_estimate - 1e-12);
  EXPECT_GE(r.promised_risk, r.promised_risk_estimate - 1e-12);
}

// The goal is reached inside a control step, and a pedestrian walking at the robot from beyond
// the goal comes within contact distance only after that instant, before the step's end: the
// episode is a success whose clearance is the one at the goal instant (it was negative before),
// and the robot's last state is where it reached the goal.
TEST(ClosedLoop, NothingAfterTheGoalInstantCountsInTheEpisode) {
  // A goal whose instant falls inside a control step (sub-steps are half a control step).
  std::string episode;
  EpisodeResult ref;
  double step_left = 0.0;
  for (double y : {-4.0, -4.03, -4.06, -4.09, -4.12}) {
    episode = "{start: [0, 0], goal: [0, " + std::to_string(y) + "], time: 2.0}";
    const RecordedCorridor free_run("after_goal", {{9, {5.5, 4.5}, {0.0, 0.0}, 0, 400}}, episode);
    ref = free_run.run("none");
    ASSERT_TRUE(ref.success) << ref.message;
    const double t = ref.robot.back().t_s - 2.0;
    step_left = 0.1 * std::ceil(t / 0.1 - 1e-9) - t;
    if (step_left > 0.01) break;
  }
  ASSERT_GT(step_left, 0.01) << "no goal instant fell inside a control step";
  const RobotSample at_goal = ref.robot.back();
  // Head-on at 1.5 m/s along the robot's heading, 0.62 m (centres) away at the goal instant.
  const Eigen::Vector2d dir(std::cos(at_goal.theta_rad), std::sin(at_goal.theta_rad));
  const Eigen::Vector2d p_goal = Eigen::Vector2d(at_goal.x_m, at_goal.y_m) + 0.62 * dir;
  const double t_first = 0.4 * std::floor(at_goal.t_s / 0.4) - 0.4;
  const Eigen::Vector2d p0 = p_goal + 1.5 * dir * (at_goal.t_s - t_first);
  const RecordedCorridor c(
      "after_goal2",
      {{9, {5.5, 4.5}, {0.0, 0.0}, 0, 400}, {7, p0, -1.5 * dir, std::lround(t_first * 25.0), 6}},
      episode);
  const EpisodeResult r = c.run("none");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.robot.back().t_s, at_goal.t_s, 1e-9);
  EXPECT_GT(r.min_clearance_m, 0.0);
  // The pedestrian 0.02 m clear at the goal instant counts up to it. The two runs' scenarios have
  // different names, so their planners draw different random streams (the runner's episodeSeed)
  // and the paths differ by about a centimetre: the clearance is near 0.02 m, not exactly it.
  EXPECT_LT(r.min_clearance_m, 0.03);
}

// The replace-a-pedestrian protocol: the replaced pedestrian, who starts where the robot starts,
// is not in the episode's crowd (with it the robot would be hit at once).
TEST(ClosedLoop, TheReplacedPedestrianLeavesTheCrowd) {
  const std::vector<test::Walker> walkers = {{5, {0.0, 0.0}, {0.0, -1.0}, 50, 12},
                                             {6, {4.0, 4.0}, {0.0, -1.0}, 0, 30}};
  const RecordedCorridor kept("replace_kept", walkers);
  EXPECT_TRUE(kept.run("none").collision);
  const RecordedCorridor replaced("replace_gone", walkers,
                                  "{start: [0, 0], goal: [0, -4], time: 2.0, replaces: 5}");
  EXPECT_EQ(replaced.scenario.episodes[0].replaces_agent, 5);
  const EpisodeResult r = replaced.run("none");
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.replaces_agent, 5);
  const RecordedCorridor missing("replace_missing", walkers,
                                 "{start: [0, 0], goal: [0, -4], time: 2.0, replaces: 99}");
  EXPECT_THROW(missing.run("none"), Error);
}

/// Collisions over the episodes of a runner.
int collisions(const ClosedLoopRunner& runner, std::size_t n, double* promised = nullptr,
               double* estimate = nullptr, int* avoidable = nullptr) {
  int k = 0, a = 0;
  double p = 0.0, e = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const EpisodeResult r = runner.run(i);
    k += r.collision ? 1 : 0;
    a += r.collision && !r.collision_robot_stopped && !r.collision_unobserved ? 1 : 0;
    p += r.promised_risk;
    e += r.promised_risk_estimate;
  }
  if (promised) *promised = p / n;
  if (estimate) *estimate = e / n;
  if (avoidable) *avoidable = a;
  return k;
}

TEST(ClosedLoop, SanityGatesOracleRarelyCollidesNoneCollidesMost) {
  // Two crossing streams of 6 pedestrians that do not react to the robot: planning against
  // static obstacles only drives into them; the true future (tiny covariance) avoids them.
  // (Denser synthetic crowds make even the oracle collide: pedestrians walk into a robot that
  // cannot reverse; docs/results.md.)
  const Scenario s = parseScenario(hall(6, kEpisodes, 9), "hall.yaml", ".");
  const std::size_t n = s.episodes.size();
  // The gate counts the oracle's avoidable collisions: a replayed pedestrian walking into the
  // stopped robot is counted apart (docs/closed_loop.md).
  int oracle = 0;
  collisions(ClosedLoopRunner(s, fastOptions(s, "oracle")), n, nullptr, nullptr, &oracle);
  const int none = collisions(ClosedLoopRunner(s, fastOptions(s, "none")), n);
  const int cv = collisions(ClosedLoopRunner(s, fastOptions(s, "cv")), n);
  EXPECT_LE(oracle, 1) << "of " << n;
  EXPECT_GE(none, static_cast<int>(n) * 3 / 4) << "of " << n;
  EXPECT_GE(none, cv) << "of " << n;
}

TEST(ClosedLoop, TheOracleArrivesWhereItOnceCurledNearTheGoal) {
  // Issue 32's two oracle timeouts of the issue-12 rows, every cycle solved at risk 0: eth
  // episode 36 (7.32 m driven for a 4.99 m line, curling 2 m from a goal just past an obstacle
  // patch) and zara1 episode 79 (10.2 m for 4.11 m). With the cost-to-go around the static map
  // and the session-12 defaults the oracle arrives in both, at the evaluation's budget (600
  // iterations, 10 refinement iterations).
  COVNAV_REQUIRE_SHARED_DATA(data);
  for (const auto& [scene, episode] : {std::pair<std::string, std::size_t>{"eth", 36},
                                       std::pair<std::string, std::size_t>{"zara1", 79}}) {
    const std::string path =
        std::string(COVNAV_TEST_SOURCE_ROOT) + "/scenarios/data/closed_loop/" + scene + ".yaml";
    const Scenario s = loadScenario(path);
    ASSERT_GT(s.episodes.size(), episode) << path;
    ClosedLoopOptions o = closedLoopOptionsFor(s);
    o.predictor = "oracle";
    o.data_root = data;
    o.models_dir = modelsDir();
    o.planner.iterations = 600;
    o.planner.refine_iterations = 10;
    o.planner.cpu_time_budget = true;
    const EpisodeResult r = ClosedLoopRunner(s, o).run(episode);
    EXPECT_EQ(r.status, EpisodeStatus::kSuccess)
        << scene << " episode " << episode << ": " << r.message;
    std::cout << "[oracle] " << scene << " episode " << episode << ": " << r.message << ", "
              << r.path_length_m << " m driven for a " << r.straight_line_m << " m line\n";
    // Near the straight line, not around the goal (7.32 and 10.2 m before).
    EXPECT_LT(r.path_length_m, 1.5 * r.straight_line_m) << scene << " episode " << episode;
  }
}

TEST(ClosedLoop, SelfConsistencySampledPedestriansCollideWithinThePromise) {
  // Pedestrians move along draws of the very distributions the planner was given (one shared
  // draw per agent and cycle): the collision frequency must lie between the mean lower estimate
  // and the mean union bound, up to its 95 % interval. A large delta makes the planner spend its
  // budget so that collisions are frequent enough to count.
  std::string eps;
  for (int k = 0; k < 24; ++k) {
    const double y = -3.0 + 0.25 * k;
    eps += "  - {start: [-4.5, " + std::to_string(y) + "], goal: [0.5, " + std::to_string(-y) +
           "], time: " + std::to_string(10.0 + 3.0 * k) + "}\n";
  }
  const Scenario s = parseScenario(hall(24, eps, 4), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv");
  o.motion = PedestrianMotion::kSampled;
  o.planner.delta = 0.3;
  o.planner.risk_weight = 1.0;
  double promised = 0.0, estimate = 0.0;
  const std::size_t n = s.episodes.size();
  const int k = collisions(ClosedLoopRunner(s, o), n, &promised, &estimate);
  const Interval ci = clopperPearson95(static_cast<std::size_t>(k), n);
  EXPECT_GT(promised, 0.05);  // the test has teeth: the promise is not vacuous
  EXPECT_LE(ci[0], promised) << k << " of " << n << " collided; promised " << estimate << " .. "
                             << promised;
  EXPECT_GE(ci[1], estimate) << k << " of " << n << " collided; promised " << estimate << " .. "
                             << promised;
}

TEST(ClosedLoop, InvalidOptionsAreRejected) {
  const Scenario s = parseScenario(hall(4, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv");
  o.control_step_s = 0.5;  // longer than the replanning period
  EXPECT_NE(test::errorOf([&] { ClosedLoopRunner(s, o); }).find("control step"), std::string::npos);
  o = fastOptions(s, "none");
  o.motion = PedestrianMotion::kSampled;
  EXPECT_NE(test::errorOf([&] { ClosedLoopRunner(s, o); }).find("sampled"), std::string::npos);
  o = fastOptions(s, "oracle");
  o.motion = PedestrianMotion::kReactive;
  EXPECT_NE(test::errorOf([&] { ClosedLoopRunner(s, o); }).find("oracle"), std::string::npos);
}

TEST(NavigationLoop, EmbeddingExampleDrivesToTheGoal) {
  // The loop of docs/embedding.md, with a simulated tracker: the synthetic crowd's samples up to
  // now, and the base's motion integrated by the robot model.
  const Scenario scenario = parseScenario(hall(2, kEpisodes), "hall.yaml", ".");
  const core::Scene crowd = loadCrowd(scenario, "");
  auto tracksUpTo = [&](double now) {
    std::vector<core::AgentTrack> out;
    for (const auto& a : crowd.agents)
      if (!a.until(now).empty()) out.push_back(a.until(now));
    return out;
  };
  // --- as in docs/embedding.md ---
  const planner::PlanningWorld world(scenario.lo_m, scenario.hi_m, scenario.obstacles);
  const auto predictor = prediction::makePredictor("cv", modelsDir(), "all5");
  NavigationLoopOptions options;
  options.planner.delta = 0.05;
  options.planner.iterations = 200;  // or deadline_ms = 50 with cpu_time_budget = true
  NavigationLoop loop(world, predictor.get(), options);
  const planner::PlanGoal goal{scenario.episodes[0].goal_m, 0.3};
  planner::RobotState robot;
  robot.x_m = scenario.episodes[0].start_m.x();
  robot.y_m = scenario.episodes[0].start_m.y();
  robot.theta_rad = scenario.episodes[0].heading_rad;
  robot.t_s = scenario.episodes[0].start_time_s;
  bool arrived = false;
  for (int cycle = 0; cycle < 60 && !arrived; ++cycle) {
    const NavigationCycle c = loop.cycle(tracksUpTo(robot.t_s), robot, goal);
    for (int k = 0; k < 4 && !arrived; ++k) {  // 0.1 s control steps until the next cycle
      const VelocityCommand cmd = loop.commandAt(c.plan, robot.t_s);  // to a (v, omega) base
      EXPECT_LE(cmd.v_mps, options.planner.robot.max_speed_mps + 1e-9);
      const planner::RobotControl u = loop.controlAt(c.plan, robot.t_s, robot);  // (a, omega)
      robot = planner::propagate(options.planner.robot, robot, u, 0.1);
      arrived = (robot.position() - goal.position_m).norm() <= goal.tolerance_m;
    }
  }
  // --- end of the example ---
  EXPECT_TRUE(arrived);
}

// ---- results -------------------------------------------------------------------------------

namespace {

/// An online predictor that predicts standing still and records what it is shown.
class RecordingOnlinePredictor final : public prediction::OnlinePredictor {
 public:
  struct Reveal {
    core::PredictedTrajectory prediction;
    std::vector<Eigen::Vector2d> truth;
    double shown_at_s;
  };
  double now_s = 0.0;  // set by the test before each cycle
  std::vector<Reveal> reveals;
  int resets = 0;

  std::string name() const override { return "recording_online"; }
  std::vector<core::PredictedTrajectory> predict(
      const prediction::Observation& obs) const override {
    return test::predictEachAgent(obs, [](const core::AgentTrack& a, int) {
      return core::Gaussian2(a.p_world.back(), 0.04 * Eigen::Matrix2d::Identity());
    });
  }
  void reset() override {
    reveals.clear();
    ++resets;
  }
  void reveal(const core::PredictedTrajectory& p,
              const std::vector<Eigen::Vector2d>& truth) override {
    reveals.push_back({p, truth, now_s});
  }
  std::vector<Reveal> so_far;  // revealSoFar() calls
  void revealSoFar(const core::PredictedTrajectory& p,
                   const std::vector<Eigen::Vector2d>& truth) override {
    so_far.push_back({p, truth, now_s});
  }
};

}  // namespace

namespace {

/// Three walkers on the 0.4 s grid, driven by a loop with a recording online predictor from
/// t = 3.2 to 12 s: agent 1 walks the whole time, agent 2 is lost at t = 6 s, agent 3 appears
/// at t = 4 s. Before watch_until the loop only watches (NavigationLoop::watch), then it drives.
/// Returns what was revealed.
std::vector<RecordingOnlinePredictor::Reveal> revealsOfThreeWalkers(
    bool complete_only, double watch_until = 0.0, double offset_s = 0.0,
    std::vector<RecordingOnlinePredictor::Reveal>* so_far = nullptr) {
  auto walker = [](int id, double t_begin, double t_end, double y) {
    core::AgentTrack a;
    a.id = id;
    for (double t = t_begin; t <= t_end + 1e-9; t += 0.4) {
      a.t_s.push_back(t);
      a.p_world.emplace_back(-4.0 + 0.8 * t, y);
    }
    return a;
  };
  const std::vector<core::AgentTrack> crowd = {walker(1, 0.0, 30.0, 3.0), walker(2, 0.0, 6.0, -3.0),
                                               walker(3, 4.0, 30.0, 6.0)};
  auto tracksUpTo = [&](double now) {
    std::vector<core::AgentTrack> out;
    for (const auto& a : crowd)
      if (!a.until(now).empty()) out.push_back(a.until(now));
    return out;
  };
  const planner::PlanningWorld world(Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10), {});
  RecordingOnlinePredictor predictor;
  NavigationLoopOptions options;
  options.planner.iterations = 50;
  options.planner.refine_iterations = 1;
  options.reveal_complete_only = complete_only;
  options.reveal_each_step = so_far != nullptr;
  NavigationLoop loop(world, &predictor, options);
  const planner::PlanGoal goal{Eigen::Vector2d(5.0, 0.0), 0.3};
  planner::RobotState robot;
  robot.x_m = -5.0;
  for (int k = 0; k <= 22; ++k) {
    const double t = 3.2 + offset_s + 0.4 * k;
    if (t > 12.0 + 1e-9) break;
    robot.t_s = t;
    predictor.now_s = t;
    if (t < watch_until - 1e-9)
      loop.watch(tracksUpTo(t), t);
    else
      loop.cycle(tracksUpTo(t), robot, goal);
  }
  EXPECT_EQ(loop.revealedPredictions(), predictor.reveals.size());
  for (const auto& r : predictor.reveals) {
    const auto& p = r.prediction;
    // Shown only once its whole horizon has passed, and every truth was observed by then.
    EXPECT_GE(r.shown_at_s, p.timeOf(p.steps.size() - 1) - 1e-6);
    EXPECT_FALSE(r.truth.empty());
    for (std::size_t k = 0; k < r.truth.size(); ++k) {
      const double tk = p.timeOf(k);
      const double y = p.agent_id == 1 ? 3.0 : p.agent_id == 2 ? -3.0 : 6.0;
      EXPECT_LE(tk, r.shown_at_s + 1e-9);
      EXPECT_NEAR((r.truth[k] - Eigen::Vector2d(-4.0 + 0.8 * tk, y)).norm(), 0.0, 1e-9);
    }
  }
  if (so_far != nullptr) *so_far = predictor.so_far;
  return predictor.reveals;
}

int revealsOf(const std::vector<RecordingOnlinePredictor::Reveal>& reveals, int id) {
  return static_cast<int>(std::count_if(
      reveals.begin(), reveals.end(), [&](const auto& r) { return r.prediction.agent_id == id; }));
}

}  // namespace

TEST(NavigationLoop, RevealedStepByStepEachObservedStepIsShownOnceItsTimeHasPassed) {
  // NavigationLoopOptions::reveal_each_step: each held prediction's observed steps are shown
  // through revealSoFar() from the cycle after their time, each prefix longer than the last
  // shown for that prediction, never a step after the cycle's time or after the agent was lost;
  // the whole reveals are those of the default.
  std::vector<RecordingOnlinePredictor::Reveal> so_far;
  const auto whole = revealsOfThreeWalkers(true, 0.0, 0.0, &so_far);
  EXPECT_EQ(whole.size(), revealsOfThreeWalkers(true).size());
  std::map<std::pair<int, long long>, std::size_t> shown;
  int before_horizon = 0;
  for (const auto& r : so_far) {
    const auto& p = r.prediction;
    ASSERT_FALSE(r.truth.empty());
    auto& n = shown[{p.agent_id, std::llround(p.t0_s * 1e6)}];
    EXPECT_GT(r.truth.size(), n) << "a prefix shown again";
    n = r.truth.size();
    const double y = p.agent_id == 1 ? 3.0 : p.agent_id == 2 ? -3.0 : 6.0;
    for (std::size_t k = 0; k < r.truth.size(); ++k) {
      const double tk = p.timeOf(k);
      EXPECT_LE(tk, r.shown_at_s + 1e-9);
      if (p.agent_id == 2) EXPECT_LE(tk, 6.0 + 1e-9);
      EXPECT_NEAR((r.truth[k] - Eigen::Vector2d(-4.0 + 0.8 * tk, y)).norm(), 0.0, 1e-9);
    }
    before_horizon += r.shown_at_s < p.timeOf(p.steps.size() - 1) - 1e-6;
  }
  EXPECT_GT(before_horizon, 0);
  // Agent 1's first step of the prediction at t0 = 3.2 s is shown at 3.6 s, 4.4 s before its
  // horizon ends.
  bool first_step = false;
  for (const auto& r : so_far) {
    first_step |= r.prediction.agent_id == 1 && std::abs(r.prediction.t0_s - 3.2) < 1e-9 &&
                  std::abs(r.shown_at_s - 3.6) < 1e-9 && r.truth.size() == 1;
  }
  EXPECT_TRUE(first_step);
}

TEST(NavigationLoop, OnlinePredictorIsShownMaturedPredictionsWithObservedTruthOnly) {
  // Agent 1 was predicted at every cycle; those from t0 <= 12 - 4.8 s have matured.
  const int matured = static_cast<int>(std::floor((12.0 - 4.8 - 3.2) / 0.4 + 1e-9)) + 1;
  // The default: only predictions from a full history (8 samples up to t0) whose every step was
  // observed, as the evaluation's windows are.
  const auto complete = revealsOfThreeWalkers(true);
  for (const auto& r : complete) EXPECT_EQ(r.truth.size(), r.prediction.steps.size());
  EXPECT_EQ(revealsOf(complete, 1), matured);
  EXPECT_EQ(revealsOf(complete, 2), 0);  // lost at 6 s: no prediction of it saw 12 steps
  // Agent 3 has 8 samples from t0 = 6.8 s on; t0 = 6.8 and 7.2 s have matured by 12 s.
  EXPECT_EQ(revealsOf(complete, 3), 2);
  // Every matured prediction, with the steps its agent was seen for.
  const auto all = revealsOfThreeWalkers(false);
  EXPECT_EQ(revealsOf(all, 1), matured);
  // Agent 2 was predicted at t0 = 3.2 .. 6.4 (the tracker holds it 0.4 s after its last sample
  // at 6.0 s); those with a step observed, t0 <= 5.6 s, are revealed, never past 6 s.
  EXPECT_EQ(revealsOf(all, 2), 7);
  for (const auto& r : all) {
    if (r.prediction.agent_id == 2) {
      EXPECT_LE(r.prediction.timeOf(r.truth.size() - 1), 6.0 + 1e-9);
    } else {
      EXPECT_EQ(r.truth.size(), r.prediction.steps.size());
    }
  }
  // Agent 3 from its first sample: t0 = 4.0 .. 7.2 s.
  EXPECT_EQ(revealsOf(all, 3), 9);
}

// Cycles between the tracker's frames (0.1 s after each): the newest sample is one grid step
// older than the cycle, and those predictions count as from a full history too (until session
// 19 none was revealed).
TEST(NavigationLoop, CyclesBetweenTheTrackersFramesRevealTheirCompletePredictions) {
  const auto between = revealsOfThreeWalkers(true, 0.0, 0.1);
  // Agent 1's predictions whose last step the tracker has seen by the last cycle (11.9 s, its
  // newest sample 11.6 s): t0 = 3.3 .. 6.8 s.
  EXPECT_EQ(revealsOf(between, 1),
            static_cast<int>(std::floor((11.6 - 4.8 - 3.3) / 0.4 + 1e-9)) + 1);
  for (const auto& r : between) EXPECT_EQ(r.truth.size(), r.prediction.steps.size());
  EXPECT_EQ(revealsOf(between, 2), 0);  // lost at 6 s
}

// A loop that watched the scene before its first cycle (NavigationLoop::watch) shows its online
// predictor the same outcomes, at the same times, as one that drove all along: watching until 8 s
// and driving on reveals what driving from 3.2 s did, and no truth before its time.
TEST(NavigationLoop, WatchingBeforeTheDriveRevealsWhatDrivingWouldHave) {
  const auto drove = revealsOfThreeWalkers(true);
  const auto watched = revealsOfThreeWalkers(true, 8.0);
  ASSERT_EQ(watched.size(), drove.size());
  for (std::size_t i = 0; i < drove.size(); ++i) {
    EXPECT_EQ(watched[i].prediction.agent_id, drove[i].prediction.agent_id);
    EXPECT_DOUBLE_EQ(watched[i].prediction.t0_s, drove[i].prediction.t0_s);
    EXPECT_DOUBLE_EQ(watched[i].shown_at_s, drove[i].shown_at_s);
  }
  // The watch alone, until 9.6 s, already reveals agent 1's predictions from t0 3.2 .. 4.8 s.
  const auto early = revealsOfThreeWalkers(true, 12.0 + 0.4);
  EXPECT_EQ(revealsOf(early, 1), static_cast<int>(std::floor((12.0 - 4.8 - 3.2) / 0.4 + 1e-9)) + 1);
  // It comes before the drive, at increasing times.
  const planner::PlanningWorld world(Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10), {});
  RecordingOnlinePredictor predictor;
  NavigationLoop loop(world, &predictor, NavigationLoopOptions{});
  loop.watch({}, 1.0);
  EXPECT_THROW(loop.watch({}, 1.0), Error);
  EXPECT_THROW(loop.watch({}, std::nan("")), Error);
  planner::RobotState robot;
  robot.t_s = 1.4;
  loop.cycle({}, robot, {Eigen::Vector2d(5.0, 0.0), 0.3});
  EXPECT_THROW(loop.watch({}, 1.8), Error);
  EXPECT_EQ(loop.watchedSteps(), 1u);
}

// In the closed loop: a drive after a watch reveals more, and the row says it watched.
TEST(ClosedLoop, AnOnlinePredictorWatchesTheRecordingBeforeItsDrive) {
  const Scenario s = parseScenario(hall(2, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv_aci");
  o.time_limit_factor = 1.5;
  const EpisodeResult cold = ClosedLoopRunner(s, o).run(1);
  o.watch_s = 20.0;
  EXPECT_EQ(o.validate(), "");
  const EpisodeResult warm = ClosedLoopRunner(s, o).run(1);
  EXPECT_GT(warm.revealed_predictions, cold.revealed_predictions);
  EXPECT_EQ(warm.risk_model, cold.risk_model + " watch 20s");
  o.watch_s = 601.0;
  EXPECT_NE(o.validate().find("watch"), std::string::npos);
}

TEST(ClosedLoop, OnlinePredictorLearnsWithinEachEpisodeOnly) {
  const Scenario s = parseScenario(hall(2, kEpisodes), "hall.yaml", ".");
  ClosedLoopOptions o = fastOptions(s, "cv_aci");
  o.time_limit_factor = 1.5;  // short episodes: the outcome does not matter here
  const ClosedLoopRunner runner(s, o);
  const EpisodeResult first = runner.run(1);
  EXPECT_GT(first.revealed_predictions, 0) << first.message;
  runner.run(0);  // what episode 0 revealed is forgotten before episode 1 runs again
  EXPECT_EQ(withoutTimings(runner.run(1)), withoutTimings(first));
}

TEST(Results, ClopperPearsonMatchesPublishedValues) {
  // Standard exact binomial intervals (e.g. R's binom.test).
  const Interval a = clopperPearson95(0, 50);
  EXPECT_DOUBLE_EQ(a[0], 0.0);
  EXPECT_NEAR(a[1], 0.07112, 1e-4);
  const Interval b = clopperPearson95(5, 100);
  EXPECT_NEAR(b[0], 0.01643, 1e-4);
  EXPECT_NEAR(b[1], 0.11284, 1e-4);
  const Interval c = clopperPearson95(10, 10);
  EXPECT_NEAR(c[0], 0.69150, 1e-4);
  EXPECT_DOUBLE_EQ(c[1], 1.0);
}

EpisodeResult fakeEpisode(const std::string& scenario, std::size_t episode,
                          const std::string& predictor, bool collision, double ttg) {
  EpisodeResult r;
  r.scenario = scenario;
  r.recorded = scenario != "synthetic";
  r.episode = episode;
  r.predictor = predictor;
  r.oracle = predictor == "oracle";
  r.delta = 0.05;
  r.has_promise = true;
  r.collision = collision;
  r.success = !collision;
  r.status = collision ? EpisodeStatus::kCollision : EpisodeStatus::kSuccess;
  r.time_to_goal_s = collision ? std::numeric_limits<double>::quiet_NaN() : ttg;
  r.time_limit_s = 60.0;
  r.promised_risk = 0.1;
  r.promised_risk_estimate = 0.01;
  r.cycles = 2;
  r.fallback_cycles = 1;
  r.cycle_log.resize(2);
  r.cycle_log[0].status = "fallback";
  r.cycle_log[1].status = "solved";
  r.cycle_log[0].planning_ms = 10.0;
  r.cycle_log[1].planning_ms = 30.0;
  return r;
}

TEST(Results, EpisodeJsonRoundTripsAndBadLinesNameTheirPlace) {
  EpisodeResult r = fakeEpisode("eth", 3, "cv", true, 0.0);
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  r.message = "pedestrian \"7\"";
  const EpisodeResult back = episodeFromJson(episodeToJson(r), "x:1");
  EXPECT_EQ(episodeToJson(back), episodeToJson(r));
  EXPECT_TRUE(std::isinf(back.min_clearance_m));
  EXPECT_TRUE(std::isnan(back.time_to_goal_s));
  EXPECT_NE(
      test::errorOf([] { episodeFromJson("{\"scenario\": 1}", "f.jsonl:4"); }).find("f.jsonl:4"),
      std::string::npos);
}

TEST(Results, AggregatesPoolsRecordedScenesAndPairsWithTheOracle) {
  std::vector<EpisodeResult> eps;
  for (std::size_t i = 0; i < 4; ++i) {
    eps.push_back(fakeEpisode("eth", i, "cv", i == 0, 12.0));
    eps.push_back(fakeEpisode("hotel", i, "cv", false, 12.0));
    eps.push_back(fakeEpisode("eth", i, "oracle", false, 10.0));
    eps.push_back(fakeEpisode("hotel", i, "oracle", false, 10.0));
    eps.push_back(fakeEpisode("synthetic", i, "cv", false, 5.0));
  }
  const auto rows = aggregateEpisodes(eps);
  const ResultRow* pooled = nullptr;
  for (const auto& r : rows)
    if (r.predictor == "cv" && r.scenario == kPooledRecorded) pooled = &r;
  ASSERT_NE(pooled, nullptr);
  EXPECT_EQ(pooled->episodes, 8u);  // eth + hotel, not the synthetic scene
  EXPECT_EQ(pooled->collisions, 1u);
  EXPECT_DOUBLE_EQ(pooled->collision_rate, 1.0 / 8.0);
  EXPECT_EQ(pooled->oracle_pairs, 7u);
  EXPECT_NEAR(pooled->time_to_goal_vs_oracle, 1.2, 1e-12);
  EXPECT_DOUBLE_EQ(pooled->fallback_rate, 0.5);
  EXPECT_DOUBLE_EQ(pooled->latency_planning.p50_ms, 10.0);
  EXPECT_DOUBLE_EQ(pooled->latency_planning.max_ms, 30.0);
  const std::string json = resultsJson(rows);
  for (const char* key :
       {"\"success_rate\"", "\"collision_rate\"", "\"ci95\"", "\"mean_promised_risk\"",
        "\"mean_promised_risk_estimate\"", "\"time_to_goal_s\"", "\"min_clearance_m\"",
        "\"fallback_rate\"", "\"latency_p95_ms\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(resultsMarkdown(rows).find("| cv | eth_ucy_pooled | 8 |"), std::string::npos);
  // Replace-a-pedestrian episodes pool apart from the crossing ones.
  for (std::size_t i = 0; i < 3; ++i) {
    eps.push_back(fakeEpisode("eth_replace", i, "cv", false, 8.0));
    eps.push_back(fakeEpisode("hotel_replace", i, "cv", false, 8.0));
    eps.back().replaces_agent = eps[eps.size() - 2].replaces_agent = static_cast<int>(i) + 1;
  }
  const auto split = aggregateEpisodes(eps);
  std::size_t crossing = 0, replace = 0;
  for (const auto& r : split) {
    if (r.predictor != "cv") continue;
    if (r.scenario == kPooledRecorded) crossing = r.episodes;
    if (r.scenario == kPooledReplace) replace = r.episodes;
  }
  EXPECT_EQ(crossing, 8u);
  EXPECT_EQ(replace, 6u);
  EXPECT_NE(realizedVsPromisedSvg(rows).find("<svg"), std::string::npos);
}

TEST(Results, PoissonIntervalMatchesPublishedValues) {
  // Garwood's exact interval (e.g. Ulm 1990, Table 1).
  const struct {
    std::size_t k;
    double lo, hi;
  } table[] = {{0, 0.0, 3.689}, {1, 0.0253, 5.572}, {5, 1.6235, 11.668}, {10, 4.7954, 18.390}};
  for (const auto& t : table) {
    const Interval c = poissonMean95(t.k);
    EXPECT_NEAR(c[0], t.lo, 1e-3) << t.k;
    EXPECT_NEAR(c[1], t.hi, 2e-3) << t.k;
  }
}

// The collision classes partition the collisions (an unseen pedestrian walking into the standing
// robot is unseen, not a walk-in); cycle statuses are counted apart; the promise is split at
// delta: within-delta cycles' bounds against the seen-in-time contacts that began in one.
TEST(Results, CollisionClassesPartitionAndThePromiseIsSplitAtDelta) {
  std::vector<EpisodeResult> eps;
  auto ep = [&](std::size_t i, bool standing, bool unseen, const std::string& last_status) {
    EpisodeResult r = fakeEpisode("eth", i, "cv", true, 0.0);
    r.collision_robot_stopped = standing;
    r.collision_unobserved = unseen;
    r.cycle_log[0].status = "solved";
    r.cycle_log[0].t_s = 10.0;
    r.cycle_log[0].risk_bound = 0.01;
    r.cycle_log[1].status = last_status;
    r.cycle_log[1].t_s = 10.4;
    r.cycle_log[1].risk_bound = last_status == "infeasible" ? 0.9 : 0.02;
    r.collision_time_s = 10.5;
    eps.push_back(r);
  };
  ep(0, true, true, "solved");         // unseen (and standing): not a walk-in
  ep(1, true, false, "solved");        // walk-in, within delta
  ep(2, false, false, "infeasible");   // avoidable, after an over-delta cycle
  ep(3, false, false, "approximate");  // avoidable, within delta
  EpisodeResult ok = fakeEpisode("eth", 4, "cv", false, 9.0);
  ok.cycle_log[0].risk_bound = ok.cycle_log[1].risk_bound = 0.005;
  eps.push_back(ok);
  const auto rows = aggregateEpisodes(eps);
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& r = rows[0];
  EXPECT_EQ(r.collisions, 4u);
  EXPECT_EQ(r.collisions_unobserved, 1u);
  EXPECT_EQ(r.collisions_walk_in, 1u);
  EXPECT_EQ(r.collisions_avoidable, 2u);
  EXPECT_EQ(r.collisions_robot_stopped, 2u);
  EXPECT_EQ(r.collisions_unobserved + r.collisions_walk_in + r.collisions_avoidable, r.collisions);
  // Cycles: 10 in all; 1 infeasible, 1 approximate, 1 fallback (the episode that succeeded).
  EXPECT_EQ(r.cycles, 10u);
  EXPECT_DOUBLE_EQ(r.infeasible_rate, 0.1);
  EXPECT_DOUBLE_EQ(r.approximate_rate, 0.1);
  EXPECT_DOUBLE_EQ(r.fallback_rate, 0.1);
  EXPECT_EQ(r.episodes_with_infeasible, 1u);
  EXPECT_EQ(r.collisions_after_infeasible, 1u);
  // Within delta: 4 x 0.01 + 3 x 0.02 + 2 x 0.005; over: the escape's 0.9.
  EXPECT_NEAR(r.within_bound_sum, 0.04 + 0.06 + 0.01, 1e-12);
  EXPECT_NEAR(r.over_bound_sum, 0.9, 1e-12);
  EXPECT_EQ(r.within_collisions, 2u);  // the walk-in and the approximate cycle's contact
  EXPECT_EQ(r.over_collisions, 1u);
  EXPECT_NEAR(r.within_ratio, 2.0 / 0.11, 1e-9);
  EXPECT_NEAR(r.within_ratio_ci95[1], poissonMean95(2)[1] / 0.11, 1e-9);
  const std::string md = resultsMarkdown(rows);
  EXPECT_NE(md.find("| 1 / 1 |"), std::string::npos) << md;  // walk-in / unseen
  EXPECT_NE(md.find("per unit promised"), std::string::npos);
}

// With a budget per drive the promise is tested on drives: those whose summed executed bounds are
// within the budget against their seen-in-time collisions; the others are the promise's own
// failure rate. Cycles over their allocation are counted apart.
TEST(Results, APerDriveRowTestsThePromiseOnTheDrivesWithinBudget) {
  std::vector<EpisodeResult> eps;
  auto ep = [&](std::size_t i, double promised, bool seen_collision, double second_allocation) {
    EpisodeResult r = fakeEpisode("eth", i, "cv", seen_collision, 9.0);
    r.risk_model = "chance shared-draw per-drive";
    r.delta = r.risk_budget = 0.05;
    r.promised_risk = promised;
    r.cycle_log[0].risk_bound = 0.5 * promised;
    r.cycle_log[0].allocation = 0.02;
    r.cycle_log[1].risk_bound = 0.5 * promised;
    r.cycle_log[1].allocation = second_allocation;
    eps.push_back(r);
  };
  ep(0, 0.01, true, 0.04);   // within budget, a collision with a pedestrian seen in time
  ep(1, 0.02, false, 0.04);  // within budget
  ep(2, 0.30, true, 0.04);   // over budget: both cycles over their allocations
  ep(3, 0.04, false, 0.01);  // within budget, though its second cycle exceeded its allocation
  const auto rows = aggregateEpisodes(eps);
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& r = rows[0];
  EXPECT_TRUE(r.per_drive);
  EXPECT_EQ(r.over_budget_episodes, 1u);
  EXPECT_NEAR(r.within_bound_sum, 0.07, 1e-12);
  EXPECT_NEAR(r.over_bound_sum, 0.30, 1e-12);
  EXPECT_EQ(r.within_collisions, 1u);
  EXPECT_EQ(r.over_collisions, 1u);
  EXPECT_NEAR(r.within_ratio, 1.0 / 0.07, 1e-9);
  EXPECT_EQ(r.over_allocation_cycles, 3u);  // episode 2's two, episode 3's second
  EXPECT_NEAR(r.mean_promise_over_allocation, (0.30 + 0.02) / 4.0, 1e-12);
  EXPECT_NEAR(r.mean_promise_within_allocation, (0.01 + 0.02 + 0.02) / 4.0, 1e-12);
  const std::string md = resultsMarkdown(rows);
  EXPECT_NE(md.find("One promise per drive (budget = 0.05)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 25.0 (0.6-80.6) |"), std::string::npos) << md;
  EXPECT_NE(resultsJson(rows).find("\"over_budget_episodes\": 1"), std::string::npos);
  // A per-plan row has none of it.
  const auto plain = aggregateEpisodes({fakeEpisode("eth", 0, "cv", false, 9.0)});
  EXPECT_FALSE(plain[0].per_drive);
  EXPECT_EQ(resultsMarkdown(plain).find("One promise per drive"), std::string::npos);
}

// The time to goal pairs with the oracle under the same chance model (the default is
// "chance shared-draw" since session 12; it did not pair before).
TEST(Results, TheOraclePairsUnderTheSameChanceModel) {
  std::vector<EpisodeResult> eps;
  for (std::size_t i = 0; i < 3; ++i)
    for (const char* model : {"chance", "chance shared-draw"}) {
      eps.push_back(fakeEpisode("eth", i, "cv", false, std::string(model) == "chance" ? 12 : 15));
      eps.push_back(fakeEpisode("eth", i, "oracle", false, 10.0));
      eps[eps.size() - 1].risk_model = eps[eps.size() - 2].risk_model = model;
    }
  EpisodeResult margin = fakeEpisode("eth", 0, "cv", false, 20.0);
  margin.risk_model = "margin:0.3";
  margin.delta = std::numeric_limits<double>::quiet_NaN();
  eps.push_back(margin);
  for (const auto& r : aggregateEpisodes(eps)) {
    if (r.predictor != "cv") continue;
    if (r.risk_model == "chance") EXPECT_NEAR(r.time_to_goal_vs_oracle, 1.2, 1e-12);
    if (r.risk_model == "chance shared-draw") {
      EXPECT_EQ(r.oracle_pairs, 3u);
      EXPECT_NEAR(r.time_to_goal_vs_oracle, 1.5, 1e-12);
    }
    if (r.risk_model == "margin:0.3") EXPECT_NEAR(r.time_to_goal_vs_oracle, 2.0, 1e-12);
  }
}

TEST(Results, ArrivalColumnsComeFromTheRobotStates) {
  EpisodeResult t = fakeEpisode("eth", 0, "cv", false, 0.0);
  t.success = false;
  t.status = EpisodeStatus::kTimeout;
  t.straight_line_m = 8.0;
  t.final_distance_m = 2.0;
  // 1 s standing, then 1 s at 1 m/s.
  for (int k = 0; k <= 20; ++k) t.robot.push_back({0.1 * k, 0.0, 0.0, 0.0, k <= 10 ? 0.0 : 1.0});
  EpisodeResult old = fakeEpisode("eth", 1, "cv", false, 9.0);  // a line without robot states
  const auto rows = aggregateEpisodes({t, old});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].timeout_distance_left_m, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].timeout_line_covered, 0.75);
  EXPECT_NEAR(rows[0].slow_time_s, 1.0, 1e-9);  // the step from 1.0 to 1.1 s averages 0.5 m/s
  EXPECT_NEAR(rows[0].progress_per_cycle_m, 6.0 / 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(timeBelowSpeed(old, 0.1)));
}

TEST(Results, ReportReadsGzippedEpisodeFiles) {
  const fs::path dir = fs::temp_directory_path() / "covnav_results_gz";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string a = episodeToJson(fakeEpisode("eth", 0, "cv", true, 0.0));
  const std::string b = episodeToJson(fakeEpisode("eth", 1, "cv", false, 9.0));
  gzFile out = gzopen((dir / "episodes_0of2.jsonl.gz").c_str(), "wb");
  ASSERT_NE(out, nullptr);
  const std::string text = a + "\n" + b + "\n";
  ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  gzclose(out);
  std::ofstream(dir / "episodes_1of2.jsonl")
      << episodeToJson(fakeEpisode("eth", 2, "cv", false, 9.0)) << "\n"
      << a << "\n";  // a again: counted once
  const auto eps = readEpisodeFolders({dir.string()});
  EXPECT_EQ(eps.size(), 3u);
  std::ofstream(dir / "episodes_2of2.jsonl.gz") << "not gzip and not json\n";
  EXPECT_NE(test::errorOf([&] { readEpisodeFolders({dir.string()}); }).find("episodes_2of2"),
            std::string::npos);
  fs::remove_all(dir);
}

// ---- issue 31, class 5: runs that merge or lose ---------------------------------------------

/// A scenario file of `name` in `dir` (a synthetic hall, 2 episodes); returns its path.
std::string writeHall(const fs::path& dir, const std::string& file, const std::string& name) {
  fs::create_directories(dir);
  std::string text = hall(2,
                          "  - {start: [-3.5, -3.0], goal: [2.0, 2.5], time: 10.0}\n"
                          "  - {start: [-3.0, 3.0], goal: [3.0, -3.0], time: 20.0}\n");
  text.replace(text.find("name: hall"), 10, "name: " + name);
  std::ofstream(dir / file) << text;
  return (dir / file).string();
}

TEST(Evaluation, TwoScenarioFilesOfOneNameAreRefused) {
  const fs::path dir = fs::temp_directory_path() / "covnav_eval_names";
  EvaluationOptions o;
  o.scenario_files = {writeHall(dir, "a.yaml", "hall"), writeHall(dir, "b.yaml", "hall")};
  const std::string e = test::errorOf([&] { loadEvaluationScenarios(o); });
  EXPECT_NE(e.find("b.yaml: scenario name 'hall' is also the name of"), std::string::npos) << e;
  o.scenario_files = {o.scenario_files[0], o.scenario_files[0]};  // one file given twice
  EXPECT_NE(test::errorOf([&] { loadEvaluationScenarios(o); }).find("the same file given twice"),
            std::string::npos);
  o.scenario_files = {writeHall(dir, "a.yaml", "hall"), writeHall(dir, "c.yaml", "hall_c")};
  EXPECT_EQ(loadEvaluationScenarios(o).size(), 2u);
  // The two files' ids differ although their names would not.
  EXPECT_NE(scenarioFileId(o.scenario_files[0]), scenarioFileId(o.scenario_files[1]));
  EXPECT_EQ(scenarioFileId(o.scenario_files[0]).rfind("fnv1a64:", 0), 0u);
  fs::remove_all(dir);
}

// Issue 31, class 4: the protocol's rule, enforced where a run is set up: all5 (or another
// split's models) saw a recorded test scene in training; covnav run used them silently.
TEST(Evaluation, TheAll5ModelsNeverPredictARecordedTestScene) {
  const fs::path dir = fs::temp_directory_path() / "covnav_eval_all5";
  fs::create_directories(dir);
  const std::string text =
      "covnav_scenario: 1\nname: hotel_all5\nmap:\n  bounds: {min: [-5, -5], max: [5, 5]}\n"
      "start: {position: [-4, 0]}\ngoal: {position: [4, 0]}\ndelta: 0.05\n"
      "predictor: {name: cv, model_set: all5}\n"
      "crowd: {source: eth_ucy, file: hotel/test/biwi_hotel.txt}\n";
  std::ofstream(dir / "hotel_all5.yaml") << text;
  const Scenario s = loadScenario((dir / "hotel_all5.yaml").string());
  EXPECT_NE(modelSetProblem(s).find("a scene of split hotel, and asks for the all5 models"),
            std::string::npos);
  EXPECT_NE(modelSetProblem(s, "eth"), "");
  EXPECT_EQ(modelSetProblem(s, "hotel"), "");
  // A synthetic crowd takes any set.
  EXPECT_EQ(modelSetProblem(parseScenario(hall(2, kEpisodes), "hall.yaml", "."), "all5"), "");
  // covnav run's setup and the runner (the demo's too) refuse it before loading any data.
  EvaluationOptions o;
  o.scenario_files = {(dir / "hotel_all5.yaml").string()};
  EXPECT_NE(test::errorOf([&] { loadEvaluationScenarios(o); }).find("never all5"),
            std::string::npos);
  ClosedLoopOptions lo = closedLoopOptionsFor(s);
  lo.predictor = "cv";
  EXPECT_NE(test::errorOf([&] { ClosedLoopRunner runner(s, lo); }).find("closed loop: "),
            std::string::npos);
  lo.model_set = "hotel";  // its own split: only the data folder is missing now
  EXPECT_NE(test::errorOf([&] { ClosedLoopRunner runner(s, lo); }).find("set the data folder"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Evaluation, ASecondRunOfAShardIntoOneFolderFailsAtOnce) {
  const fs::path dir = fs::temp_directory_path() / "covnav_eval_lock";
  fs::remove_all(dir);
  {
    const ShardLock first(dir.string(), 0, 1);
    const std::string e = test::errorOf([&] { ShardLock second(dir.string(), 0, 1); });
    EXPECT_NE(e.find("shard 0/1 is being run into this folder by another process"),
              std::string::npos)
        << e;
    const ShardLock other_shard(dir.string(), 1, 2);  // shards of one run share a folder
  }
  const ShardLock after(dir.string(), 0, 1);  // released with its owner
  fs::remove_all(dir);
}

TEST(Evaluation, AResumeWithOtherSettingsIsRefusedNamingTheDifference) {
  const fs::path dir = fs::temp_directory_path() / "covnav_eval_manifest";
  fs::remove_all(dir);
  EvaluationOptions o;
  o.out_dir = dir.string();
  checkRunManifest(o);
  EXPECT_TRUE(fs::exists(dir / "run_manifest.json"));
  checkRunManifest(o);  // the same settings resume
  EvaluationOptions other = o;
  other.seed = 2;
  other.planner.iterations = 100;
  const std::string e = test::errorOf([&] { checkRunManifest(other); });
  EXPECT_NE(e.find("holds episodes run with other settings"), std::string::npos) << e;
  EXPECT_NE(e.find("iterations: 600 in the folder, 100 now"), std::string::npos) << e;
  EXPECT_NE(e.find("seed: 1 in the folder, 2 now"), std::string::npos) << e;
  // What the episodes' keys show (predictors, deltas, episodes) may change on a resume.
  EvaluationOptions more = o;
  more.predictors = {"cv", "none"};
  more.deltas = {0.05, 0.1};
  more.episodes = 5;
  EXPECT_NO_THROW(checkRunManifest(more));
  EXPECT_EQ(buildIdentity(), buildIdentity());
  EXPECT_EQ(buildIdentity().rfind("fnv1a64:", 0), 0u);
  fs::remove_all(dir);
}

// The one serializer of a run's options (the job processes of `covnav run --jobs`): every field,
// each set to a value other than its default, reads back as written.
TEST(Evaluation, OptionsSurviveTheirJsonBothWays) {
  EvaluationOptions o;
  o.scenario_files = {"a.yaml", "dir/b c.yaml"};
  o.predictors = {"cv", "none"};
  o.risk_models = {"chance", "margin:0.3"};
  o.deltas = {0.1, 1.0 / 3.0};
  o.risk_budgets = {0.2, 0.07};
  o.budget_pace = 2.5;
  o.budget_plan_delta = 0.125;
  o.controllers = {"planner", "orca"};
  o.risk_temporal = "any";
  o.episodes = 7;
  o.only_episodes = {5, 2};
  o.shard_index = 3;
  o.shard_count = 24;
  o.data_root = "/data/eth_ucy";
  o.models_dir = "/models";
  o.out_dir = "/tmp/out \"quoted\"";
  o.motion = PedestrianMotion::kReactive;
  TrackerOptions t;
  t.noise_m = 0.1;
  t.dropout = 0.25;
  t.latency_ms = 120.0;
  t.range_m = 8.5;
  t.ghosts_per_s = 0.3;
  t.inflate_m = 1.0 / 7.0;
  o.tracker = t;
  o.planner.iterations = 0;
  o.planner.deadline_ms = 12.345678901234;
  o.planner.cpu_time_budget = false;
  o.planner.refine = false;
  o.planner.refine_iterations = 7;
  o.seed = 4000000000u;
  o.replays = false;
  // Every one differs from the defaults (else the test would not see a field that is dropped).
  const EvaluationOptions d;
  EXPECT_NE(o.planner.iterations, d.planner.iterations);
  EXPECT_NE(o.planner.deadline_ms, d.planner.deadline_ms);
  EXPECT_NE(o.planner.cpu_time_budget, d.planner.cpu_time_budget);
  EXPECT_NE(o.planner.refine, d.planner.refine);
  EXPECT_NE(o.planner.refine_iterations, d.planner.refine_iterations);
  EXPECT_NE(o.risk_models, d.risk_models);
  EXPECT_NE(o.deltas, d.deltas);
  EXPECT_NE(o.out_dir, d.out_dir);
  EXPECT_NE(o.motion, d.motion);
  EXPECT_NE(o.seed, d.seed);

  const EvaluationOptions back = evaluationOptionsFromJson(evaluationOptionsToJson(o));
  EXPECT_EQ(back.scenario_files, o.scenario_files);
  EXPECT_EQ(back.predictors, o.predictors);
  EXPECT_EQ(back.risk_models, o.risk_models);
  EXPECT_EQ(back.deltas, o.deltas);  // exactly: the JSON keeps every bit of a double
  EXPECT_EQ(back.risk_budgets, o.risk_budgets);
  EXPECT_EQ(back.controllers, o.controllers);
  EXPECT_EQ(back.risk_temporal, o.risk_temporal);
  EXPECT_DOUBLE_EQ(back.budget_pace, o.budget_pace);
  EXPECT_DOUBLE_EQ(back.budget_plan_delta, o.budget_plan_delta);
  EXPECT_EQ(back.episodes, o.episodes);
  EXPECT_EQ(back.only_episodes, o.only_episodes);
  EXPECT_EQ(back.shard_index, o.shard_index);
  EXPECT_EQ(back.shard_count, o.shard_count);
  EXPECT_EQ(back.data_root, o.data_root);
  EXPECT_EQ(back.models_dir, o.models_dir);
  EXPECT_EQ(back.out_dir, o.out_dir);
  EXPECT_EQ(back.motion, o.motion);
  ASSERT_TRUE(back.tracker.has_value());
  EXPECT_EQ(back.tracker->noise_m, t.noise_m);
  EXPECT_EQ(back.tracker->dropout, t.dropout);
  EXPECT_EQ(back.tracker->latency_ms, t.latency_ms);
  EXPECT_EQ(back.tracker->range_m, t.range_m);
  EXPECT_EQ(back.tracker->ghosts_per_s, t.ghosts_per_s);
  EXPECT_EQ(back.tracker->inflate_m, t.inflate_m);
  EXPECT_EQ(back.planner.iterations, o.planner.iterations);
  EXPECT_EQ(back.planner.deadline_ms, o.planner.deadline_ms);
  EXPECT_EQ(back.planner.cpu_time_budget, o.planner.cpu_time_budget);
  EXPECT_EQ(back.planner.refine, o.planner.refine);
  EXPECT_EQ(back.planner.refine_iterations, o.planner.refine_iterations);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_EQ(back.replays, o.replays);
  // The other way: the JSON of what was read is the JSON that was written.
  EXPECT_EQ(evaluationOptionsToJson(back), evaluationOptionsToJson(o));
  // The defaults (no tracker) too.
  const EvaluationOptions plain = evaluationOptionsFromJson(evaluationOptionsToJson(d));
  EXPECT_FALSE(plain.tracker.has_value());
  EXPECT_EQ(evaluationOptionsToJson(plain), evaluationOptionsToJson(d));
  // A missing or mistyped field is named.
  EXPECT_NE(test::errorOf([] {
              evaluationOptionsFromJson("{\"seed\": 1}");
            }).find("field 'scenario_files'"),
            std::string::npos);
  std::string text = evaluationOptionsToJson(d);
  text.replace(text.find("\"seed\":1"), 8, "\"seed\":\"1\"");
  EXPECT_NE(test::errorOf([&] { evaluationOptionsFromJson(text); }).find("field 'seed'"),
            std::string::npos);
  EXPECT_NE(test::errorOf([] { evaluationOptionsFromJson("[1"); }).find("not valid JSON"),
            std::string::npos);
}

// The planner budget of `covnav run` and `covnav demo` reaches each plan whole, over the
// scenario's own planner options.
TEST(Evaluation, ThePlannerBudgetReachesEveryTaskOverTheScenarios) {
  const Scenario s = parseScenario(hall(2, kEpisodes), "hall.yaml", ".");
  EvaluationOptions o;
  EXPECT_EQ(o.planner.iterations, 600u);
  EXPECT_EQ(o.planner.refine_iterations, 10);
  EXPECT_TRUE(o.planner.cpu_time_budget);
  o.planner.iterations = 0;
  o.planner.deadline_ms = 20.0;
  o.planner.refine = false;
  o.planner.refine_iterations = 3;
  o.planner.horizon_s = 99.0;  // not the budget's: the scenario's stays
  EvaluationTask task;
  task.predictor = "cv";
  task.risk_model = "chance";
  task.delta = 0.01;
  const ClosedLoopOptions lo = taskLoopOptions(o, s, task);
  EXPECT_EQ(lo.planner.iterations, 0u);
  EXPECT_EQ(lo.planner.deadline_ms, 20.0);
  EXPECT_TRUE(lo.planner.cpu_time_budget);
  EXPECT_FALSE(lo.planner.refine);
  EXPECT_EQ(lo.planner.refine_iterations, 3);
  EXPECT_EQ(lo.planner.delta, 0.01);
  EXPECT_EQ(lo.planner.horizon_s, s.planner.horizon_s);
  // One rule per check: the sweep's deltas and the budget under PlannerOptions::validate().
  o.deltas = {0.05, 1.5};
  o.scenario_files = {"hall.yaml"};
  EXPECT_NE(o.validate().find("delta must be in (0, 1), got 1.5"), std::string::npos)
      << o.validate();
  o.deltas = {0.05};
  o.planner.deadline_ms = -1.0;
  EXPECT_NE(o.validate().find("deadline must be in"), std::string::npos) << o.validate();
}

TEST(Results, ImpossibleEpisodeLinesAreRefusedNamingTheirPlace) {
  const EpisodeResult good = fakeEpisode("eth", 0, "cv", false, 12.0);
  EXPECT_EQ(episodeProblem(good), "");
  auto problem = [&](const std::function<void(EpisodeResult&)>& change) {
    EpisodeResult r = good;
    change(r);
    return test::errorOf([&] { episodeFromJson(episodeToJson(r), "f.jsonl:7"); });
  };
  EXPECT_NE(problem([](EpisodeResult& r) {
              r.duration_s = -3.0;
            }).find("f.jsonl:7: field 'duration_s' must be finite and >= 0, got -3"),
            std::string::npos);
  EXPECT_NE(problem([](EpisodeResult& r) { r.start_time_s = -1.0; }).find("start_time_s"),
            std::string::npos);
  EXPECT_NE(problem([](EpisodeResult& r) {
              r.time_to_goal_s = 500.0;
            }).find("a success with time_to_goal_s 500 outside [0, time_limit_s 60 + 1 s]"),
            std::string::npos);
  EXPECT_NE(problem([](EpisodeResult& r) {
              r.status = EpisodeStatus::kTimeout;
            }).find("field 'success' is true with status 'timeout'"),
            std::string::npos);
  EXPECT_NE(problem([](EpisodeResult& r) { r.promised_risk = 2.0; }).find("probabilities"),
            std::string::npos);
  EXPECT_NE(problem([](EpisodeResult& r) { r.fallback_cycles = 5; }).find("fallback_cycles"),
            std::string::npos);
}

TEST(Results, AnEpisodeThatFailedToRunIsAnErrorInTheTableNotAFailure) {
  std::vector<EpisodeResult> eps = {fakeEpisode("eth", 0, "cv", false, 12.0),
                                    fakeEpisode("eth", 1, "cv", false, 12.0)};
  eps[1].success = false;
  eps[1].status = EpisodeStatus::kError;
  eps[1].message = "planner threw";
  const std::string md = resultsMarkdown(aggregateEpisodes(eps));
  EXPECT_NE(md.find("| cv | eth | 2 | **ERROR: 1 of 2 episodes failed to run** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1 episode(s) ended in an internal error"), std::string::npos);
  EXPECT_EQ(resultsMarkdown(aggregateEpisodes({eps[0]})).find("ERROR"), std::string::npos);
}

TEST(Results, ReportKeysEpisodesByScenarioFileAndRefusesWhatWouldMerge) {
  const fs::path root = fs::temp_directory_path() / "covnav_report_merge";
  fs::remove_all(root);
  fs::create_directories(root / "empty");
  // An empty folder: "no episodes", not an empty report.
  EXPECT_NE(test::errorOf([&] {
              writeReport({(root / "empty").string()}, (root / "r").string());
            }).find("no episodes in"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(root / "r" / "report.md"));
  // Two files named eth: an episode of each was dropped as a duplicate of the other; now the
  // report refuses to merge them into one row.
  EpisodeResult a = fakeEpisode("eth", 0, "cv", false, 12.0), b = a;
  a.scenario_id = "fnv1a64:0000000000000001";
  b.scenario_id = "fnv1a64:0000000000000002";
  EXPECT_NE(episodeKey(a), episodeKey(b));
  fs::create_directories(root / "one");
  std::ofstream(root / "one" / "episodes_0of1.jsonl") << episodeToJson(a) << "\n"
                                                      << episodeToJson(b) << "\n";
  const std::string e = test::errorOf([&] { readEpisodeFolders({(root / "one").string()}); });
  EXPECT_NE(e.find("episodes_0of1.jsonl:2: scenario 'eth' is another file"), std::string::npos)
      << e;
  // Folders of other settings are not merged.
  for (const char* f : {"s1", "s2"}) {
    EvaluationOptions o;
    o.out_dir = (root / f).string();
    o.seed = f[1] == '1' ? 1 : 7;
    checkRunManifest(o);
    std::ofstream(root / f / "episodes_0of1.jsonl") << episodeToJson(a) << "\n";
  }
  EXPECT_NO_THROW(writeReport({(root / "s1").string()}, (root / "r1").string()));
  const std::string mixed = test::errorOf([&] {
    writeReport({(root / "s1").string(), (root / "s2").string()}, (root / "r2").string());
  });
  EXPECT_NE(mixed.find("the folders were run with other settings: seed: 1 in"), std::string::npos)
      << mixed;
  fs::remove_all(root);
}

// ---- scenario writer and episode sets ------------------------------------------------------

TEST(EpisodeSet, ScenarioYamlRoundTrips) {
  Scenario s = parseScenario(hall(6, kEpisodes), "hall.yaml", ".");
  s.planner.iterations = 321;
  s.planner.risk.parseModel("margin:0.25");
  const Scenario back =
      parseScenario(scenarioToYaml(s, "a comment\nover two lines"), "b.yaml", ".");
  EXPECT_EQ(scenarioToYaml(back), scenarioToYaml(s));
  ASSERT_EQ(back.episodes.size(), s.episodes.size());
  EXPECT_EQ(back.episodes[3].goal_m, s.episodes[3].goal_m);
  EXPECT_EQ(back.planner.iterations, 321u);
  EXPECT_EQ(back.planner.risk.modelName(), "margin:0.25");
  EXPECT_EQ(back.obstacles.size(), 1u);
}

TEST(EpisodeSet, SyntheticSetIsReproducibleAndEveryEpisodeIsValid) {
  const Scenario base =
      loadScenario(std::string(COVNAV_TEST_SOURCE_ROOT) + "/scenarios/data/crossing.yaml");
  EpisodeSetOptions o;
  o.episodes = 12;
  o.synthetic_duration_s = 120.0;
  const EpisodeSet a = generateEpisodeSet(base, "", o);
  const EpisodeSet b = generateEpisodeSet(base, "", o);
  EXPECT_EQ(scenarioToYaml(a.scenario), scenarioToYaml(b.scenario));
  ASSERT_EQ(a.scenario.episodes.size(), 12u);
  const Scenario back = parseScenario(scenarioToYaml(a.scenario), "g.yaml", ".");  // validates
  double last = -1.0;
  for (const auto& e : back.episodes) {
    const double len = (e.goal_m - e.start_m).norm();
    EXPECT_GE(len, o.min_length_m - 0.05);
    EXPECT_LE(len, o.max_length_m + 0.05);
    EXPECT_GE(e.start_time_s, last);  // sorted by time
    last = e.start_time_s;
    EXPECT_LE(e.start_time_s + 3.0 * len / 1.2, 120.0 + 1e-6);
  }
  o.seed = 2;
  EXPECT_NE(scenarioToYaml(generateEpisodeSet(base, "", o).scenario), scenarioToYaml(a.scenario));
}

TEST(EpisodeSet, RecordedObstaclesAreTheNeverEnteredCells) {
  // Walkers only use a horizontal band |y| < 1.5 and a vertical band |x| < 1.5 of a 16 x 16 m map:
  // the four corners become obstacles, no recorded position lies inside one.
  const fs::path root = fs::temp_directory_path() / "covnav_loop_cells";
  fs::create_directories(root / "plus" / "test");
  std::vector<test::Walker> walkers;
  for (int i = 0; i < 40; ++i) {
    const double off = -1.2 + 0.06 * i;
    const std::int64_t first = 10 * (i * 7);
    if (i % 2 == 0)
      walkers.push_back({i + 1, {-7.5, off}, {1.2, 0.0}, first, 32});
    else
      walkers.push_back({i + 1, {off, -7.5}, {0.0, 1.2}, first, 32});
  }
  std::ofstream(root / "plus" / "test" / "plus.txt") << test::walkersToText(walkers);
  const std::string text =
      "covnav_scenario: 1\nname: plus\nmap:\n  bounds: {min: [-8, -8], max: [8, 8]}\n"
      "start: {position: [-6, 0]}\ngoal: {position: [6, 0]}\ndelta: 0.05\n"
      "crowd: {source: eth_ucy, file: plus/test/plus.txt}\n";
  const Scenario base = parseScenario(text, "plus.yaml", ".");
  EpisodeSetOptions o;
  o.episodes = 5;
  o.min_encounters = 1;
  o.min_length_m = 4.0;
  o.max_length_m = 6.0;
  o.time_limit_factor = 1.5;
  const EpisodeSet set = generateEpisodeSet(base, root.string(), o);
  EXPECT_GT(set.obstacle_cells, 4u * 100u);  // the corners: 4 x (6.5 m)^2 / 0.25 m^2 roughly
  const collision::StaticWorld world(set.scenario.obstacles);
  for (const auto& w : walkers)
    for (int k = 0; k < w.frames; ++k) {
      const Eigen::Vector2d p = w.p0 + w.v * (0.4 * k);
      EXPECT_FALSE(world.inCollision(p, 0.0)) << p.transpose();
    }
  EXPECT_TRUE(world.inCollision({-6.0, -6.0}, 0.0));
  EXPECT_TRUE(world.inCollision({6.0, 6.0}, 0.0));
  EXPECT_EQ(set.scenario.model_set, "all5");  // not an ETH/UCY split name: the default
  ASSERT_EQ(set.scenario.episodes.size(), 5u);
  fs::remove_all(root);
}

// The replace-a-pedestrian protocol: each episode is a recorded pedestrian's walk (first and
// last positions, first time), at least 4 m, and the development set shares no pedestrian with
// the evaluation set.
TEST(EpisodeSet, ReplaceProtocolDrivesRecordedWalksAndKeepsTheDevelopmentSetApart) {
  const fs::path root = fs::temp_directory_path() / "covnav_loop_replace";
  fs::create_directories(root / "hall" / "test");
  std::vector<test::Walker> walkers;
  for (int i = 0; i < 30; ++i) {
    const double y = -4.0 + 0.3 * i;
    // Even walkers cross 6 m, odd ones only 2.4 m (too short to replace).
    const double speed = i % 2 == 0 ? 1.0 : 0.4;
    walkers.push_back({i + 1, {-3.0, y}, {speed, 0.0}, 10 * (7 * i), 16});
  }
  walkers.push_back({100, {5.0, 5.0}, {0.0, 0.0}, 0, 300});  // keeps the recording going
  std::ofstream(root / "hall" / "test" / "hall.txt") << test::walkersToText(walkers);
  const std::string text =
      "covnav_scenario: 1\nname: hall_crossing\nmap:\n  bounds: {min: [-6, -6], max: [6, 6]}\n"
      "start: {position: [-5, 0]}\ngoal: {position: [5, 0]}\ndelta: 0.05\n"
      "crowd: {source: eth_ucy, file: hall/test/hall.txt}\n";
  const Scenario base = parseScenario(text, "hall.yaml", ".");
  EpisodeSetOptions o;
  o.protocol = EpisodeProtocol::kReplace;
  o.episodes = 6;
  o.min_obstacle_cells = 100000;  // no derived obstacles in this small map
  const EpisodeSet eval = generateEpisodeSet(base, root.string(), o);
  EXPECT_EQ(eval.scenario.name, "hall_replace");
  ASSERT_EQ(eval.scenario.episodes.size(), 6u);
  std::set<int> used;
  for (const auto& e : eval.scenario.episodes) {
    ASSERT_GE(e.replaces_agent, 1);
    ASSERT_LE(e.replaces_agent, 30);
    const test::Walker& w = walkers[static_cast<std::size_t>(e.replaces_agent - 1)];
    EXPECT_EQ(e.replaces_agent % 2, 1) << "only the 6 m walks qualify";
    EXPECT_NEAR((e.start_m - w.p0).norm(), 0.0, 0.006);
    EXPECT_NEAR((e.goal_m - (w.p0 + w.v * 0.4 * (w.frames - 1))).norm(), 0.0, 0.006);
    EXPECT_NEAR(e.start_time_s, 0.04 * w.first, 0.006);
    EXPECT_GE((e.goal_m - e.start_m).norm(), 4.0);
    // The robot takes over the pedestrian's first velocity.
    EXPECT_NEAR(e.initial_speed_mps, 1.0, 1e-9);
    EXPECT_NEAR(e.heading_rad, 0.0, 1e-3);
    used.insert(e.replaces_agent);
  }
  EXPECT_EQ(eval.eligible, 15u);
  o.development = true;
  const EpisodeSet dev = generateEpisodeSet(base, root.string(), o);
  EXPECT_EQ(dev.scenario.name, "hall_replace_dev");
  EXPECT_EQ(dev.scenario.episodes.size(), 6u);
  for (const auto& e : dev.scenario.episodes) EXPECT_EQ(used.count(e.replaces_agent), 0u);
  // Reproducible, and what is written reads back with its pedestrians.
  o.development = false;
  EXPECT_EQ(scenarioToYaml(generateEpisodeSet(base, root.string(), o).scenario),
            scenarioToYaml(eval.scenario));
  const Scenario back = parseScenario(scenarioToYaml(eval.scenario), "r.yaml", ".");
  EXPECT_EQ(back.episodes[0].replaces_agent, eval.scenario.episodes[0].replaces_agent);
  EXPECT_EQ(back.episodes[0].initial_speed_mps, eval.scenario.episodes[0].initial_speed_mps);
  o.episodes = 16;  // more than qualify
  EXPECT_NE(test::errorOf([&] { generateEpisodeSet(base, root.string(), o); }).find("qualify"),
            std::string::npos);
  fs::remove_all(root);
}

// Issue 31, class 3: an episode whose drive misses its recording drove through an empty crowd
// (1e17 s ended in an internal error shown as 0 % success); refused where the run is set up. A
// drive that starts before the first pedestrian appears, or runs past the last, is fine.
TEST(ClosedLoop, EpisodeTimesOutsideTheRecordingAreRefused) {
  const fs::path root = fs::temp_directory_path() / "covnav_loop_times";
  fs::create_directories(root / "hall" / "test");
  // Two walkers from frame 100 (4 s) for 20 annotations: the recording spans 4 .. 11.6 s.
  std::ofstream(root / "hall" / "test" / "hall.txt") << test::walkersToText(
      {{1, {-3.0, 1.0}, {0.5, 0.0}, 100, 20}, {2, {3.0, -1.0}, {-0.5, 0.0}, 100, 20}});
  // Episode 1 drives 10 m at 1.2 m/s: its time limit is 3 x 10 / 1.2 = 25 s.
  auto scenario = [&](const std::string& time) {
    return parseScenario(
        "covnav_scenario: 1\nname: hall\nmap:\n  bounds: {min: [-6, -6], max: [6, 6]}\n"
        "episodes:\n  - {start: [-5, 0], goal: [5, 0], time: 5}\n"
        "  - {start: [-5, 2], goal: [5, 2], time: " +
            time + "}\ndelta: 0.05\ncrowd: {source: eth_ucy, file: hall/test/hall.txt}\n",
        "hall.yaml", ".");
  };
  for (const char* t : {"11.6", "0", "2"}) {  // ends in the recording, or starts before it
    const Scenario good = scenario(t);
    EXPECT_NO_THROW(checkEpisodeTimes(good, loadCrowd(good, root.string()))) << t;
  }
  for (const char* t : {"12", "100000"}) {
    const Scenario bad = scenario(t);
    const std::string e =
        test::errorOf([&] { checkEpisodeTimes(bad, loadCrowd(bad, root.string())); });
    EXPECT_NE(e.find("hall.yaml:7: episode 1's drive from " + std::string(t) + " s"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("misses the recording hall/test/hall.txt (4 .. 11.6 s"), std::string::npos)
        << e;
    // Only episode 0 is fine (`covnav plan --episode 0`); the runner checks them all.
    EXPECT_NO_THROW(checkEpisodeTimes(bad, loadCrowd(bad, root.string()), 0));
    ClosedLoopOptions o = closedLoopOptionsFor(bad);
    o.predictor = "cv";
    o.models_dir = modelsDir();
    o.data_root = root.string();
    EXPECT_NE(test::errorOf([&] { ClosedLoopRunner runner(bad, o); }).find("episode 1's drive"),
              std::string::npos);
  }
  // A drive whose time limit ends before the recording starts (1 m: 2.5 s).
  const Scenario early = parseScenario(
      "covnav_scenario: 1\nname: hall\nmap:\n  bounds: {min: [-6, -6], max: [6, 6]}\n"
      "start: {position: [-0.5, 0], time: 0.5}\ngoal: {position: [0.5, 0]}\ndelta: 0.05\n"
      "crowd: {source: eth_ucy, file: hall/test/hall.txt}\n",
      "early.yaml", ".");
  EXPECT_NE(test::errorOf([&] {
              checkEpisodeTimes(early, loadCrowd(early, root.string()));
            }).find("early.yaml:5: episode 0's drive from 0.5 s to its time limit at 3 s misses"),
            std::string::npos);
  // `covnav plan --time` outside the recording.
  const Scenario good = scenario("5");
  EXPECT_NE(test::errorOf([&] {
              checkEpisodeTimes(good, loadCrowd(good, root.string()), 0, 20.0);
            }).find("hall.yaml: the plan at 20 s to its time limit at"),
            std::string::npos);
  fs::remove_all(root);
}

// Every shipped episode starts inside its recording (the check changes no shipped set).
TEST(EpisodeSet, ShippedEpisodesStartInsideTheirRecordings) {
  COVNAV_REQUIRE_SHARED_DATA(data);
  int n = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string(), loopPredictorNames());
    if (s.crowd.kind != CrowdSource::Kind::kRecorded) continue;
    EXPECT_NO_THROW(checkEpisodeTimes(s, loadCrowd(s, data))) << entry.path();
    ++n;
  }
  EXPECT_EQ(n, 5 + 10 + 10);  // the test scenes, their crossing and replace sets, the dev sets
}

TEST(EpisodeSet, ShippedSetsHaveAtLeastAHundredEpisodesAndTheirScenesSplit) {
  const fs::path dir = fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data" / "closed_loop";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string(), loopPredictorNames());
    EXPECT_GE(s.episodes.size(), 100u) << entry.path();
    if (s.crowd.kind == CrowdSource::Kind::kRecorded) {
      // Scene S is predicted by the split-S models, never all5.
      EXPECT_EQ(s.model_set, defaultModelSet(s)) << entry.path();
      EXPECT_NE(s.model_set, "all5") << entry.path();
    }
    ++n;
  }
  EXPECT_EQ(n, 12);  // eth, hotel, univ, zara1, zara2 (crossing and replace), crossing, plaza
  // The development sets (tuning): named *_dev, the same scenes; a replace development set
  // replaces no pedestrian its evaluation set replaces.
  int dev = 0;
  for (const auto& entry : fs::directory_iterator(dir / "dev")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string(), loopPredictorNames());
    EXPECT_EQ(s.name.substr(s.name.size() - 4), "_dev") << entry.path();
    EXPECT_EQ(s.model_set, defaultModelSet(s)) << entry.path();
    const std::string stem = entry.path().stem().string();
    const Scenario eval = loadScenario((dir / (stem.substr(0, stem.size() - 4) + ".yaml")).string(),
                                       loopPredictorNames());
    std::set<int> used;
    for (const auto& e : eval.episodes) used.insert(e.replaces_agent);
    for (const auto& e : s.episodes)
      if (e.replaces_agent >= 0) EXPECT_EQ(used.count(e.replaces_agent), 0u) << entry.path();
    ++dev;
  }
  EXPECT_EQ(dev, 10);
}

}  // namespace
}  // namespace covnav::scenarios
