#include "covnav/scenarios/tracker_options.h"

#include <sstream>

namespace covnav::scenarios {

bool TrackerOptions::active() const {
  return noise_m != 0.0 || dropout != 0.0 || latency_ms != 0.0 || range_m != 0.0 ||
         ghosts_per_s != 0.0 || inflate_m != 0.0;
}

std::string TrackerOptions::validate() const {
  std::ostringstream os;
  if (!(noise_m >= 0.0 && noise_m <= kMaxNoiseM))
    os << "the tracker's noise must be in [0, " << kMaxNoiseM << "] m, got " << noise_m;
  else if (!(dropout >= 0.0 && dropout < 1.0))
    os << "the tracker's dropout must be in [0, 1), got " << dropout;
  else if (!(latency_ms >= 0.0 && latency_ms <= kMaxLatencyMs))
    os << "the tracker's latency must be in [0, " << kMaxLatencyMs << "] ms, got " << latency_ms;
  else if (!(range_m == 0.0 || (range_m > 0.0 && range_m <= kMaxRangeM)))
    os << "the tracker's range must be 0 (unlimited) or in (0, " << kMaxRangeM << "] m, got "
       << range_m;
  else if (!(ghosts_per_s >= 0.0 && ghosts_per_s <= kMaxGhostsPerS))
    os << "the tracker's ghosts must be in [0, " << kMaxGhostsPerS << "] per second, got "
       << ghosts_per_s;
  else if (!(inflate_m >= 0.0 && inflate_m <= kMaxNoiseM))
    os << "the tracker noise to inflate by must be in [0, " << kMaxNoiseM << "] m, got "
       << inflate_m;
  return os.str();
}

std::string TrackerOptions::describe() const {
  std::ostringstream os;
  auto part = [&](const char* what, double x, const char* unit) {
    if (x == 0.0) return;
    if (os.tellp() > 0) os << ", ";
    os << what << " " << x << unit;
  };
  part("noise", noise_m, " m");
  part("dropout", dropout, "");
  part("latency", latency_ms, " ms");
  part("range", range_m, " m");
  part("ghosts", ghosts_per_s, "/s");
  part("inflated by", inflate_m, " m");
  return os.str();
}

}  // namespace covnav::scenarios
