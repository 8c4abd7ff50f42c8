#include "covnav/prediction/evaluation.h"

#include <cmath>

#include "covnav/core/error.h"
#include "covnav/core/progress.h"

namespace covnav::prediction {

bool isOracle(const Predictor& predictor) {
  return dynamic_cast<const OraclePredictor*>(&predictor) != nullptr;
}

std::vector<core::PredictedTrajectory> predictWindow(const Predictor& predictor,
                                                     const Window& window) {
  const Observation& obs = window.observation;
  obs.validate();
  std::vector<core::PredictedTrajectory> preds;
  if (const auto* oracle = dynamic_cast<const OraclePredictor*>(&predictor)) {
    preds = oracle->predictWithFuture(obs, window.future);
  } else {
    preds = predictor.predict(obs);
  }
  const std::string who = "predictor '" + predictor.name() + "'";
  if (preds.size() != obs.agents.size()) {
    throw Error(who + " returned " + std::to_string(preds.size()) + " trajectories for " +
                std::to_string(obs.agents.size()) + " agents");
  }
  for (std::size_t i = 0; i < preds.size(); ++i) {
    const auto& p = preds[i];
    if (p.agent_id != obs.agents[i].id) {
      throw Error(who + " returned agent " + std::to_string(p.agent_id) + " at position " +
                  std::to_string(i) + " where agent " + std::to_string(obs.agents[i].id) +
                  " was expected");
    }
    if (static_cast<int>(p.steps.size()) != obs.horizon_steps ||
        std::abs(p.t0_s - obs.t0_s) > 1e-9 || std::abs(p.dt_s - obs.dt_s) > 1e-9) {
      throw Error(who + " returned a trajectory with the wrong horizon, t0 or dt for agent " +
                  std::to_string(p.agent_id));
    }
  }
  return preds;
}

std::vector<SampleScores> scoreWindows(const Predictor& predictor,
                                       const std::vector<Window>& windows,
                                       const EvaluationOptions& options) {
  std::vector<SampleScores> out;
  core::ProgressBar bar(options.label.empty() ? predictor.name() : options.label, windows.size(),
                        options.progress && windows.size() > 200);
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const auto& window = windows[w];
    const auto preds = predictWindow(predictor, window);
    for (std::size_t idx : window.targets) {
      const auto& fut = window.future[idx];
      auto s = scoreSample(preds[idx], fut.p_world);
      s.scene = window.scene;
      s.first_frame = window.first_frame;
      out.push_back(std::move(s));
    }
    bar.update(w + 1);
  }
  bar.finish();
  return out;
}

}  // namespace covnav::prediction
