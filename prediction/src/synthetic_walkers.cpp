#include "covnav/prediction/synthetic_walkers.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "covnav/core/error.h"

namespace covnav::prediction {

namespace {

/// One walker's draws, in the order they are taken from the stream.
struct Walker {
  Eigen::Vector2d p_m;  ///< the anchor position (at t0, or at entry for a recording)
  double speed_mps = 0.0, heading_rad = 0.0, turn_rad_per_s = 0.0;
};

class Stream {
 public:
  explicit Stream(std::uint64_t seed) : rng_(seed) {}
  double operator()() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  Walker walker(const SyntheticWalkersOptions& o) {
    Walker w;
    const double x = o.area_m * (*this)();
    const double y = o.area_m * (*this)();
    w.p_m = Eigen::Vector2d(x, y);
    w.speed_mps = o.speed_min_mps + (o.speed_max_mps - o.speed_min_mps) * (*this)();
    w.heading_rad = 2.0 * M_PI * (*this)();
    w.turn_rad_per_s = o.turn_rad_per_s * ((*this)() - 0.5);
    return w;
  }

  Eigen::Vector2d noise(double width_m) {
    const double x = width_m * ((*this)() - 0.5);
    const double y = width_m * ((*this)() - 0.5);
    return {x, y};
  }

 private:
  std::mt19937_64 rng_;
};

/// The step of a walker from sample k to k + 1 (heading after k steps).
Eigen::Vector2d stepOf(const Walker& w, int k, double dt_s) {
  const double h = w.heading_rad + w.turn_rad_per_s * k * dt_s;
  return w.speed_mps * dt_s * Eigen::Vector2d(std::cos(h), std::sin(h));
}

void check(const SyntheticWalkersOptions& o) {
  if (const std::string why = o.validate(); !why.empty()) {
    throw Error("synthetic walkers: " + why);
  }
}

}  // namespace

std::string SyntheticWalkersOptions::validate() const {
  if (agents < 0) return "the number of agents must not be negative";
  if (!(area_m > 0.0)) return "the area must be positive";
  if (!(speed_min_mps >= 0.0 && speed_max_mps >= speed_min_mps)) {
    return "the speeds must satisfy 0 <= min <= max";
  }
  if (!(turn_rad_per_s >= 0.0) || !(noise_m >= 0.0)) return "turn and noise must be >= 0";
  if (!(dt_s > 0.0)) return "the step must be positive";
  return "";
}

Observation syntheticObservation(const SyntheticWalkersOptions& options, double t0_s, int obs_len,
                                 int horizon_steps) {
  check(options);
  if (obs_len < 1 || horizon_steps < 1) {
    throw Error("synthetic walkers: need at least one observed and one predicted step");
  }
  Stream u(options.seed);
  Observation obs;
  obs.t0_s = t0_s;
  obs.dt_s = options.dt_s;
  obs.horizon_steps = horizon_steps;
  for (int i = 0; i < options.agents; ++i) {
    const Walker w = u.walker(options);
    // Backwards from the position at t0, turning back through the heading's history.
    std::vector<Eigen::Vector2d> back(obs_len);
    Eigen::Vector2d p = w.p_m;
    for (int k = obs_len - 1; k >= 0; --k) {
      back[k] = p;
      p -= stepOf(w, -(obs_len - 1 - k), options.dt_s);
    }
    core::AgentTrack track;
    track.id = i;
    for (int k = 0; k < obs_len; ++k) {
      track.append(t0_s - (obs_len - 1 - k) * options.dt_s, back[k] + u.noise(options.noise_m));
    }
    obs.agents.push_back(std::move(track));
  }
  return obs;
}

RecordedScene syntheticRecording(const SyntheticWalkersOptions& options, int frames) {
  check(options);
  if (frames < 8) throw Error("synthetic walkers: a recording needs at least 8 frames");
  Stream u(options.seed);
  RecordedScene rec;
  rec.format.dt_s = options.dt_s;
  rec.scene.name = "synthetic";
  rec.scene.dt_s = options.dt_s;
  rec.path = "synthetic";
  std::set<std::int64_t> used;
  for (int i = 0; i < options.agents; ++i) {
    const Walker w = u.walker(options);
    const int first = i % 4, last = frames - 1 - 3 * (i % 3);
    core::AgentTrack track;
    track.id = i;
    Eigen::Vector2d p = w.p_m;
    for (int k = first; k <= last; ++k) {
      const std::int64_t frame = k * rec.format.frame_step;
      track.append(rec.timeOf(frame), p + u.noise(options.noise_m));
      used.insert(frame);
      p += stepOf(w, k - first, options.dt_s);
    }
    if (!track.empty()) rec.scene.agents.push_back(std::move(track));
  }
  rec.frames.assign(used.begin(), used.end());
  return rec;
}

}  // namespace covnav::prediction
