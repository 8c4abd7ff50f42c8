#include "covnav/prediction/prediction_io.h"

#include <nlohmann/json.hpp>

namespace covnav::prediction {

std::string predictionJsonLine(const core::PredictedTrajectory& p,
                               const PredictionRecordInfo& info) {
  using nlohmann::json;
  json j;
  j["predictor"] = info.predictor;
  j["scene"] = info.scene;
  if (info.window_first_frame >= 0) j["window_first_frame"] = info.window_first_frame;
  j["agent_id"] = p.agent_id;
  j["t0_s"] = p.t0_s;
  j["dt_s"] = p.dt_s;
  json steps = json::array();
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    json weights = json::array(), means = json::array(), covs = json::array();
    for (const auto& c : p.steps[k].components()) {
      const auto& m = c.gaussian.mean();
      const auto& s = c.gaussian.cov();
      weights.push_back(c.weight);
      means.push_back({m.x(), m.y()});
      covs.push_back({{s(0, 0), s(0, 1)}, {s(1, 0), s(1, 1)}});
    }
    steps.push_back({{"t_s", p.timeOf(k)},
                     {"weights", std::move(weights)},
                     {"means", std::move(means)},
                     {"covariances", std::move(covs)}});
  }
  j["steps"] = std::move(steps);
  if (info.truth) {
    json truth = json::array();
    for (std::size_t i = 0; i < info.truth->size(); ++i) {
      truth.push_back({{"t_s", info.truth->t_s[i]},
                       {"p", {info.truth->p_world[i].x(), info.truth->p_world[i].y()}}});
    }
    j["truth"] = std::move(truth);
  }
  return j.dump();
}

}  // namespace covnav::prediction
