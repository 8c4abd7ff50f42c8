#include "covnav/core/agent_track.h"

#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::core {

namespace {
constexpr double kTimeTolS = 1e-9;
}

void AgentTrack::append(double t, const Eigen::Vector2d& p) {
  if (!std::isfinite(t) || !p.allFinite()) {
    std::ostringstream os;
    os << "AgentTrack " << id << ": non-finite sample t=" << t << " p=(" << p.x() << ", " << p.y()
       << ")";
    throw Error(os.str());
  }
  if (!t_s.empty() && !(t > t_s.back() + kTimeTolS)) {
    std::ostringstream os;
    os << "AgentTrack " << id << ": timestamp " << t << " s is not after the previous "
       << t_s.back() << " s";
    throw Error(os.str());
  }
  t_s.push_back(t);
  p_world.push_back(p);
}

AgentTrack AgentTrack::until(double t_max_s) const {
  AgentTrack out;
  out.id = id;
  for (std::size_t i = 0; i < t_s.size() && t_s[i] <= t_max_s + kTimeTolS; ++i) {
    out.t_s.push_back(t_s[i]);
    out.p_world.push_back(p_world[i]);
  }
  return out;
}

AgentTrack AgentTrack::after(double t_min_s) const {
  AgentTrack out;
  out.id = id;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] > t_min_s + kTimeTolS) {
      out.t_s.push_back(t_s[i]);
      out.p_world.push_back(p_world[i]);
    }
  }
  return out;
}

}  // namespace covnav::core
