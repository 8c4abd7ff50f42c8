#pragma once

// The scene-level dataset layer of the networks that run every agent of a scene together
// (Social-LSTM): each scene's agents on one grid of slots, in metres relative to a scene origin.
// Plain float arrays (no torch), like nn_data.h.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "covnav/prediction/observation.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction::detail {

/// Scenes of agents on a grid of `slots` time slots (slot k at t0 - (obs_len - 1 - k) dt; with
/// the future, slots obs_len .. obs_len + pred_len - 1 follow t0). Agent a of the set belongs to
/// scene s when first_agent[s] <= a < first_agent[s + 1]. Missing slots are zero with mask 0.
struct SceneSet {
  int obs_len = 8;
  int slots = 8;  ///< obs_len (inference) or obs_len + pred_len (training)
  std::vector<std::size_t> first_agent = {0};  ///< [scenes + 1]
  std::vector<float> pos;                      ///< [A, slots, 2], metres from the scene origin
  std::vector<float> mask;                     ///< [A, slots]
  std::vector<float> target;  ///< [A]: 1 for agents present in every slot (the scored ones)
  std::vector<Eigen::Vector2d> origin_world;  ///< [scenes]: the mean last observed position
  std::vector<std::size_t> agent_index;       ///< [A]: the agent's index in its observation

  std::size_t scenes() const { return first_agent.size() - 1; }
  std::size_t agents() const { return first_agent.back(); }
  std::size_t agentsIn(std::size_t s) const { return first_agent[s + 1] - first_agent[s]; }
  /// The last observed slot (< obs_len) of agent a, or -1.
  int lastObserved(std::size_t a) const;
};

/// One scene holding every agent of the observation (inference, obs_len slots). Agents older than
/// the grid keep their last sample in the oldest slot (as samplesFromObservation does).
SceneSet sceneFromObservation(const Observation& obs, int obs_len);

/// One scene per window: every agent with an observed sample, on obs_len + pred_len slots
/// (observation and future); targets flagged (training and validation).
SceneSet scenesFromWindows(const std::vector<Window>& windows, int obs_len, int pred_len);

/// RMS of the one-slot displacements (m) between consecutive present slots: the networks' step
/// normalization. 1 when there is none.
double rmsStepDisplacement(const SceneSet& s);

}  // namespace covnav::prediction::detail
