#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

/// A part of a predictor's predict() that can be timed on its own (`covnav bench predict`).
struct PredictorStage {
  std::string name;         ///< short name: "goal", "sfm", "covnet", ...
  std::string description;  ///< what the stage is, a phrase ("the SFM toward the goals given")
  /// Runs the stage alone on an observation and returns its output count. Empty for the
  /// remainder: the whole predict() minus the other stages (the difference of medians).
  std::function<std::size_t(const Observation&)> run;
  /// Called once per observation before its timed calls, outside the timing (e.g. it computes
  /// the goals a later stage is given); may be empty.
  std::function<void(const Observation&)> prepare;
};

/// Predicts every observed agent's future as one Gaussian mixture per step.
/// Contract: predict() returns one PredictedTrajectory per agent of the observation (same order),
/// with observation.horizon_steps steps at observation.dt_s starting at observation.t0_s; it reads
/// nothing after t0. Implementations are immutable after construction, so predict() is safe to
/// call from several threads at once.
class Predictor {
 public:
  Predictor() = default;
  virtual ~Predictor() = default;
  Predictor(const Predictor&) = delete;
  Predictor& operator=(const Predictor&) = delete;

  /// The registry name ("cv", "linear", ...).
  virtual std::string name() const = 0;
  /// Predicts from the observation alone.
  virtual std::vector<core::PredictedTrajectory> predict(const Observation& observation) const = 0;
  /// predict() for many scenes at once: result[s] is bit for bit predict(scenes[s]) (the predictor
  /// contract test checks it for every registered predictor). The default calls predict() scene by
  /// scene; the network predictors run the agents of all scenes through one batched pass, which
  /// is several times faster for many small scenes (evaluate() uses it; docs/results.md, issue 13).
  virtual std::vector<std::vector<core::PredictedTrajectory>> predictMany(
      const std::vector<Observation>& scenes) const;
  /// The parts of predict() that can be timed separately, in pipeline order; none by default.
  /// The stages refer to this predictor and must not outlive it; they are not thread-safe.
  virtual std::vector<PredictorStage> stages() const { return {}; }
};

/// A predictor that is allowed to look at the future (an upper bound for comparison, never a
/// deployable predictor). The evaluation harness is the only caller that passes the future; every
/// table marks these rows as oracles.
class OraclePredictor : public Predictor {
 public:
  /// `future[i]` holds agent i's samples after t0 (possibly partial or empty).
  virtual std::vector<core::PredictedTrajectory> predictWithFuture(
      const Observation& observation, const std::vector<core::AgentTrack>& future) const = 0;
  /// Without the future an oracle cannot predict: throws covnav::Error.
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
};

/// A predictor that adapts online to outcomes as they are revealed (adaptive conformal
/// inference, `<base>_aci`): predict() uses the outcomes revealed so far and nothing else. The
/// evaluation harness (visitPredictions) and a robot's loop call reveal() with a past prediction
/// once its whole future has been observed, never earlier. reveal() and reset() must not run
/// concurrently with each other; predict() may run concurrently with either (the state is
/// guarded).
class OnlinePredictor : public Predictor {
 public:
  /// Forgets every revealed outcome: the state of a freshly built predictor.
  virtual void reset() = 0;
  /// Reveals the outcome of an earlier prediction: `prediction` as predict() returned it for one
  /// agent, `truth[k]` the agent's true position at step k (prediction.timeOf(k)); call it only
  /// once prediction.timeOf(horizon - 1) has passed. A shorter truth (an agent lost early) updates
  /// only the steps it has. Throws covnav::Error on a non-finite truth.
  virtual void reveal(const core::PredictedTrajectory& prediction,
                      const std::vector<Eigen::Vector2d>& truth) = 0;
  /// Reveals the first steps of an earlier prediction before its whole horizon has passed:
  /// `truth[k]` for k < truth.size(), each once prediction.timeOf(k) has passed. A later call for
  /// the same prediction with a longer truth adds only the new steps, and reveal() then adds the
  /// rest, so every step is learned once (EvaluationOptions::reveal_each_step, the navigation
  /// loop's NavigationLoopOptions::reveal_each_step). The default ignores it: a predictor that
  /// learns only from whole outcomes waits for reveal().
  virtual void revealSoFar(const core::PredictedTrajectory& prediction,
                           const std::vector<Eigen::Vector2d>& truth) {
    (void)prediction;
    (void)truth;
  }
};

}  // namespace covnav::prediction
