#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

/// The standard (Social-GAN) windowing protocol.
struct WindowOptions {
  int obs_len = 8;      ///< observed frames, the last one is t0
  int pred_len = 12;    ///< future frames
  int stride = 1;       ///< frames between window starts
  int min_targets = 2;  ///< a window counts only with at least this many full-length agents
  std::string validate() const;
};

/// One evaluation window. The observation holds every agent seen in the observed frames (partial
/// histories kept); `future` holds, for each of those agents in the same order, its samples in
/// (t0, t0 + pred_len * dt]. Targets are the agents present in all obs_len + pred_len frames.
struct Window {
  std::string scene;
  std::int64_t first_frame = 0;  ///< frame id of the first observed frame
  Observation observation;
  std::vector<core::AgentTrack> future;
  std::vector<std::size_t> targets;  ///< indices into observation.agents
};

/// Slides a window of obs_len + pred_len frames over the recording. A window never straddles a
/// gap in the recording: all its frames are consecutive on the frame_step grid.
std::vector<Window> buildWindows(const RecordedScene& rec, const WindowOptions& options = {});

}  // namespace covnav::prediction
