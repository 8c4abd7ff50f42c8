#include "tracker_model.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "covnav/core/error.h"

namespace covnav::scenarios::detail {

namespace {

constexpr double kGhostLifeS = 1.2;
constexpr double kBiasPeriodS = 10.0;  ///< the bias's slowest component's period, roughly

/// splitmix64: a stream of independent 64-bit values from one seed.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A generator for (seed, person, frame, purpose).
std::mt19937_64 streamFor(std::uint64_t seed, int id, double t_s, std::uint64_t purpose) {
  const auto frame = static_cast<std::int64_t>(std::llround(t_s * 1000.0));
  return std::mt19937_64(mix(mix(mix(seed ^ purpose) ^ static_cast<std::uint64_t>(id)) ^
                             static_cast<std::uint64_t>(frame)));
}

}  // namespace

TrackerModel::TrackerModel(const TrackerOptions& options, std::uint64_t seed, double frame_s)
    : options_(options), seed_(seed), frame_s_(frame_s) {
  if (const std::string p = options.validate(); !p.empty()) throw Error("tracker: " + p);
  if (!(frame_s > 0.0)) throw Error("tracker: the frame step must be > 0 s");
}

std::vector<core::AgentTrack> TrackerModel::observe(const std::vector<core::AgentTrack>& truth,
                                                    double t, const RobotAt& robot_at) {
  const double seen_until = t - options_.latency_ms * 1e-3;
  // Half the variance white, half the slowly varying bias.
  const double sigma = options_.noise_m / std::sqrt(2.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<core::AgentTrack> out;
  out.reserve(truth.size());
  for (const auto& a : truth) {
    // The bias: per axis the sum of three cosines of random phase and period around 10 s, scaled
    // to variance sigma^2 (each cosine's mean square is 1/2).
    double omega[2][3], phase[2][3];
    if (sigma > 0.0) {
      std::mt19937_64 g = streamFor(seed_, a.id, 0.0, 1);
      for (int ax = 0; ax < 2; ++ax)
        for (int k = 0; k < 3; ++k) {
          omega[ax][k] = 2.0 * M_PI / (kBiasPeriodS * (0.5 + uniform(g)));
          phase[ax][k] = 2.0 * M_PI * uniform(g);
        }
    }
    core::AgentTrack r;
    r.id = a.id;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double ti = a.t_s[i];
      if (ti > seen_until + 1e-9) break;
      std::mt19937_64 g = streamFor(seed_, a.id, ti, 2);
      if (options_.dropout > 0.0 && uniform(g) < options_.dropout) continue;
      if (options_.range_m > 0.0 && (a.p_world[i] - robot_at(ti)).norm() > options_.range_m)
        continue;
      Eigen::Vector2d p = a.p_world[i];
      if (sigma > 0.0) {
        for (int ax = 0; ax < 2; ++ax) {
          double bias = 0.0;
          for (int k = 0; k < 3; ++k) bias += std::cos(omega[ax][k] * ti + phase[ax][k]);
          p[ax] += sigma * (normal(g) + std::sqrt(2.0 / 3.0) * bias);
        }
      }
      r.t_s.push_back(ti);
      r.p_world.push_back(p);
    }
    if (!r.empty()) out.push_back(std::move(r));
  }
  if (options_.ghosts_per_s > 0.0) {
    // Births (a Poisson process) since the last cycle, placed around the robot as it is now.
    std::mt19937_64 g = streamFor(seed_, 0, t, 3);
    if (!started_) ghosts_until_s_ = t;
    started_ = true;
    std::exponential_distribution<double> gap(options_.ghosts_per_s);
    for (double tb = ghosts_until_s_ + gap(g); tb <= t; tb += gap(g)) {
      const double r_m = 1.0 + 3.0 * uniform(g), a_rad = 2.0 * M_PI * uniform(g);
      const double speed = uniform(g), h_rad = 2.0 * M_PI * uniform(g);
      ghosts_.push_back({next_ghost_id_--, tb,
                         robot_at(t) + r_m * Eigen::Vector2d(std::cos(a_rad), std::sin(a_rad)),
                         speed * Eigen::Vector2d(std::cos(h_rad), std::sin(h_rad))});
    }
    ghosts_until_s_ = std::max(ghosts_until_s_, t);
    for (const Ghost& gh : ghosts_) {
      core::AgentTrack r;
      r.id = gh.id;
      for (double ti = gh.t0_s; ti <= std::min(gh.t0_s + kGhostLifeS, seen_until) + 1e-9;
           ti += frame_s_)
        r.append(ti, gh.p0_m + (ti - gh.t0_s) * gh.v_mps);
      if (!r.empty()) out.push_back(std::move(r));
    }
    // Ghosts over for longer than the loop keeps a track are forgotten.
    ghosts_.erase(std::remove_if(ghosts_.begin(), ghosts_.end(),
                                 [&](const Ghost& gh) { return gh.t0_s + kGhostLifeS < t - 10.0; }),
                  ghosts_.end());
  }
  return out;
}

}  // namespace covnav::scenarios::detail
