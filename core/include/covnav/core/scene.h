#pragma once

#include <string>
#include <vector>

#include "covnav/core/agent_track.h"

namespace covnav::core {

/// A recorded or simulated scene: every agent's track on a common clock (seconds), nominal
/// sampling step dt_s. Positions in metres in the scene's world frame.
struct Scene {
  std::string name;
  double dt_s = 0.4;
  std::vector<AgentTrack> agents;
};

}  // namespace covnav::core
