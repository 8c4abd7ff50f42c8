#include "covnav/prediction/evaluation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "covnav/core/error.h"
#include "covnav/core/progress.h"

namespace covnav::prediction {

double observedNetSpeed(const core::AgentTrack& track) {
  if (track.size() < 2) return 0.0;
  const double dt = track.t_s.back() - track.t_s.front();
  if (!(dt > 0.0)) return 0.0;
  return (track.p_world.back() - track.p_world.front()).norm() / dt;
}

bool isOracle(const Predictor& predictor) {
  return dynamic_cast<const OraclePredictor*>(&predictor) != nullptr;
}

namespace {

/// Throws covnav::Error unless `preds` keeps the Predictor contract for `obs`.
void checkContract(const Predictor& predictor, const Observation& obs,
                   const std::vector<core::PredictedTrajectory>& preds) {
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
}

}  // namespace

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
  checkContract(predictor, obs, preds);
  return preds;
}

bool isOnline(const Predictor& predictor) {
  return dynamic_cast<const OnlinePredictor*>(&predictor) != nullptr;
}

namespace {

/// Windows per Predictor::predictMany() call of an offline evaluation: enough agents (a few hundred
/// at ETH/UCY densities) for the networks' batched products, little memory.
constexpr std::size_t kWindowsPerBatch = 64;

/// Offline: the windows in order, kWindowsPerBatch at a time through predictMany() (oracles, which
/// need each window's future, one window at a time).
void visitOffline(const Predictor& predictor, const std::vector<Window>& windows,
                  const PredictionVisitor& visit, const EvaluationOptions& options) {
  core::ProgressBar bar(options.label.empty() ? predictor.name() : options.label, windows.size(),
                        options.progress && windows.size() > 200);
  const bool oracle = isOracle(predictor);
  std::vector<Observation> scenes;
  for (std::size_t w0 = 0; w0 < windows.size(); w0 += kWindowsPerBatch) {
    const std::size_t w1 = std::min(windows.size(), w0 + kWindowsPerBatch);
    std::vector<std::vector<core::PredictedTrajectory>> preds;
    if (oracle) {
      for (std::size_t w = w0; w < w1; ++w) preds.push_back(predictWindow(predictor, windows[w]));
    } else {
      scenes.clear();
      for (std::size_t w = w0; w < w1; ++w) {
        windows[w].observation.validate();
        scenes.push_back(windows[w].observation);
      }
      preds = predictor.predictMany(scenes);
      if (preds.size() != scenes.size()) {
        throw Error("predictor '" + predictor.name() + "' returned predictions for " +
                    std::to_string(preds.size()) + " of " + std::to_string(scenes.size()) +
                    " scenes");
      }
      for (std::size_t w = w0; w < w1; ++w) {
        checkContract(predictor, windows[w].observation, preds[w - w0]);
      }
    }
    for (std::size_t w = w0; w < w1; ++w) {
      for (std::size_t idx : windows[w].targets) visit(windows[w], idx, preds[w - w0][idx]);
    }
    bar.update(w1);
  }
  bar.finish();
}

std::vector<Eigen::Vector2d> truthOf(const core::AgentTrack& future) { return future.p_world; }

}  // namespace

void visitPredictions(Predictor& predictor, const std::vector<Window>& windows,
                      const PredictionVisitor& visit, const EvaluationOptions& options) {
  auto* online = dynamic_cast<OnlinePredictor*>(&predictor);
  if (online == nullptr) return visitOffline(predictor, windows, visit, options);
  // Scene by scene (first appearance order), each in t0 order.
  std::vector<std::size_t> order(windows.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::string> scenes;
  for (const auto& w : windows) {
    if (std::find(scenes.begin(), scenes.end(), w.scene) == scenes.end()) scenes.push_back(w.scene);
  }
  auto scene_rank = [&](const std::string& s) {
    return std::find(scenes.begin(), scenes.end(), s) - scenes.begin();
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto ra = scene_rank(windows[a].scene), rb = scene_rank(windows[b].scene);
    if (ra != rb) return ra < rb;
    return windows[a].observation.t0_s < windows[b].observation.t0_s;
  });
  struct Pending {
    double end_s;
    const Window* window;
    std::vector<core::PredictedTrajectory> preds;
    std::size_t revealed = 0;  // steps revealed so far by revealSoFar()
  };
  std::deque<Pending> pending;  // in t0 order, so in end order
  core::ProgressBar bar(options.label.empty() ? predictor.name() : options.label, windows.size(),
                        options.progress && windows.size() > 200);
  std::string scene;
  std::size_t done = 0;
  for (std::size_t oi : order) {
    const Window& w = windows[oi];
    if (w.scene != scene || done == 0) {
      online->reset();
      pending.clear();
      scene = w.scene;
    }
    const double t0 = w.observation.t0_s;
    while (!pending.empty() && pending.front().end_s <= t0 + 1e-9) {
      const Pending& p = pending.front();
      for (std::size_t idx : p.window->targets) {
        online->reveal(p.preds[idx], truthOf(p.window->future[idx]));
      }
      pending.pop_front();
    }
    // The steps of the windows still pending whose times have passed (t0' + (k + 1) dt <= t0).
    if (options.reveal_each_step) {
      for (Pending& p : pending) {
        const auto n = static_cast<std::size_t>(
            std::floor((t0 - p.window->observation.t0_s) / p.window->observation.dt_s + 1e-6));
        if (n <= p.revealed) continue;
        for (std::size_t idx : p.window->targets) {
          const auto& y = p.window->future[idx].p_world;
          online->revealSoFar(p.preds[idx], {y.begin(), y.begin() + std::min(y.size(), n)});
        }
        p.revealed = n;
      }
    }
    auto preds = predictWindow(predictor, w);
    for (std::size_t idx : w.targets) visit(w, idx, preds[idx]);
    pending.push_back(
        {t0 + w.observation.horizon_steps * w.observation.dt_s, &w, std::move(preds)});
    bar.update(++done);
  }
  bar.finish();
}

namespace {
std::vector<SampleScores> score(const std::function<void(const PredictionVisitor&)>& run,
                                bool hdr_levels) {
  std::vector<SampleScores> out;
  run([&](const Window& window, std::size_t idx, const core::PredictedTrajectory& pred) {
    auto s = scoreSample(pred, window.future[idx].p_world, hdr_levels);
    s.scene = window.scene;
    s.first_frame = window.first_frame;
    s.observed_speed_mps = observedNetSpeed(window.observation.agents[idx]);
    out.push_back(std::move(s));
  });
  return out;
}
}  // namespace

std::vector<SampleScores> scoreWindows(Predictor& predictor, const std::vector<Window>& windows,
                                       const EvaluationOptions& options) {
  return score(
      [&](const PredictionVisitor& v) { visitPredictions(predictor, windows, v, options); },
      options.hdr_levels);
}

std::vector<SampleScores> scoreWindows(const Predictor& predictor,
                                       const std::vector<Window>& windows,
                                       const EvaluationOptions& options) {
  if (isOnline(predictor)) {
    throw Error("predictor '" + predictor.name() +
                "' adapts online: score it through the online protocol (a non-const predictor)");
  }
  return score([&](const PredictionVisitor& v) { visitOffline(predictor, windows, v, options); },
               options.hdr_levels);
}

}  // namespace covnav::prediction
