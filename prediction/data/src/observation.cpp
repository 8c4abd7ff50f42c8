#include "covnav/prediction/observation.h"

#include <cmath>
#include <set>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::prediction {

void Observation::validate() const {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw Error("Observation: dt_s must be > 0, got " + std::to_string(dt_s));
  }
  if (horizon_steps <= 0) {
    throw Error("Observation: horizon_steps must be > 0, got " + std::to_string(horizon_steps));
  }
  std::set<int> ids;
  for (const auto& a : agents) {
    if (a.empty()) throw Error("Observation: agent " + std::to_string(a.id) + " has no samples");
    if (a.t_s.back() > t0_s + 1e-9) {
      std::ostringstream os;
      os << "Observation: agent " << a.id << " has a sample at " << a.t_s.back()
         << " s, after t0 = " << t0_s << " s (the future must not reach a predictor)";
      throw Error(os.str());
    }
    if (!ids.insert(a.id).second) {
      throw Error("Observation: agent id " + std::to_string(a.id) + " appears twice");
    }
  }
}

}  // namespace covnav::prediction
