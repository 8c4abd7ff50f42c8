#pragma once

// The one dataset layer of every covnav network: agent-centric transforms, padding to a fixed
// observation grid, and neighbour masking. Plain float arrays here (no torch), turned into
// tensors by the networks' .cpp files.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/prediction/observation.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction::detail {

struct SampleOptions {
  int obs_len = 8;
  int pred_len = 12;
  int max_neighbours = 12;           ///< nearest neighbours kept (by distance at their last sample)
  double neighbour_radius_m = 10.0;  ///< neighbours farther than this at t0 are dropped
};

/// A batch-ready set of agent samples, all arrays row-major float.
/// Coordinates are agent-centric: translated so that the agent's last observed position is the
/// origin (world axes kept; rotation is an augmentation, not a normalization).
/// The observation grid has obs_len slots at t0 - (obs_len - 1 - k) dt, k = 0..obs_len-1; a
/// sample maps to the nearest slot, missing slots are zero with mask 0 (short histories are
/// left-padded).
struct SampleSet {
  SampleOptions options;
  std::size_t size = 0;
  std::vector<float> obs;            ///< [N, T, 2]
  std::vector<float> obs_mask;       ///< [N, T]
  std::vector<float> nb;             ///< [N, K, T, 2] neighbour positions relative to the origin
  std::vector<float> nb_mask;        ///< [N, K, T]
  std::vector<float> fut;            ///< [N, P, 2] true future (training only; else empty)
  std::vector<float> base;           ///< [N, P, 2] a base mean prediction (optional; else empty)
  std::vector<float> horizon_shift;  ///< [N] (t0 - last observed time) / dt, 0 for most agents
  std::vector<Eigen::Vector2d> origin_world;
  std::vector<int> agent_id;

  std::size_t T() const { return static_cast<std::size_t>(options.obs_len); }
  std::size_t P() const { return static_cast<std::size_t>(options.pred_len); }
  std::size_t K() const { return static_cast<std::size_t>(options.max_neighbours); }
  /// Appends the samples of `other` (same options).
  void append(const SampleSet& other);
  /// The subset at the given indices (in that order).
  SampleSet select(const std::vector<std::size_t>& indices) const;
};

/// Positions of a track on the grid of T slots ending at t0 (slot k at t0 - (T - 1 - k) dt; a
/// sample goes to the nearest slot, a later one in the same slot wins): `pos` and `mask` [T].
/// Returns the last filled slot, or -1 when none is.
int toGrid(const core::AgentTrack& track, double t0, double dt, int T,
           std::vector<Eigen::Vector2d>& pos, std::vector<float>& mask);

/// Samples for every agent of an observation (inference). Reads nothing after t0.
SampleSet samplesFromObservation(const Observation& obs, const SampleOptions& options);

/// Samples for the target agents of every window, with their true future (training).
SampleSet samplesFromWindows(const std::vector<Window>& windows, const SampleOptions& options);

/// Agent-centric base means [N,P,2] (SampleSet::base layout) of the windows' targets, in
/// samplesFromWindows order, from the top component of `base`'s predictions.
std::vector<float> baseMeansForWindows(const Predictor& base, const std::vector<Window>& windows,
                                       const SampleSet& samples, bool progress,
                                       const std::string& label);
/// Fills samples.base from one prediction per sample (samplesFromObservation order).
void setBaseMeans(SampleSet& samples, const std::vector<core::PredictedTrajectory>& preds);

/// RMS of the observed agent-centric positions over observed slots (m): the networks' input
/// normalization.
double rmsObservedPosition(const SampleSet& s);

}  // namespace covnav::prediction::detail
