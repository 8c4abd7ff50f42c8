#include "covnav/scenarios/synthetic_crowd.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/collision/static_world.h"
#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/prediction/social_force.h"

namespace covnav::scenarios {

using navigation::closestApproach;

std::string SyntheticCrowdOptions::validate() const {
  std::ostringstream os;
  if (pedestrians < 0 || pedestrians > 10000)
    os << "pedestrians must be in [0, 10000], got " << pedestrians;
  else if (!(length_m >= 4.0 && length_m <= 1000.0))
    os << "length must be in [4, 1000] m, got " << length_m;
  else if (!(half_width_m >= 1.0 && half_width_m <= 1000.0))
    os << "half width must be in [1, 1000] m, got " << half_width_m;
  else if (!std::isfinite(t0_s))
    os << "t0 must be finite";
  else if (!(dt_s > 0.0 && dt_s <= 10.0))
    os << "dt must be in (0, 10] s, got " << dt_s;
  else if (horizon_steps < 2 || horizon_steps > 1000)
    os << "horizon must be in [2, 1000] steps, got " << horizon_steps;
  else if (!(sigma0_m > 0.0) || !(sigma_growth_along_mps >= 0.0) ||
           !(sigma_growth_across_mps >= 0.0) ||
           !std::isfinite(sigma0_m + sigma_growth_along_mps + sigma_growth_across_mps))
    os << "sigma0 must be > 0 and the growth rates >= 0";
  return os.str();
}

SyntheticCrowd makeSyntheticCrowd(const SyntheticCrowdOptions& o) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("synthetic crowd: " + problem);
  SyntheticCrowd out;
  out.lo_m = {-2.0, -o.half_width_m};
  out.hi_m = {o.length_m + 2.0, o.half_width_m};
  out.start_m = {0.0, 0.0};
  out.goal_m = {o.length_m, 0.0};
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < o.pedestrians; ++i) {
    SyntheticWalker w;
    w.id = i + 1;
    const double speed = 0.8 + 0.6 * u(rng);
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;  // walking towards +y or -y
    const double heading = side * M_PI / 2.0 + (u(rng) - 0.5) * (M_PI / 3.0);
    w.v_mps = speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    const double x_cross = 1.5 + (o.length_m - 3.0) * u(rng);
    const double t_cross = 4.0 * u(rng);
    w.p0_m = Eigen::Vector2d(x_cross, 0.0) - t_cross * w.v_mps;
    out.walkers.push_back(w);
    core::PredictedTrajectory p;
    p.agent_id = w.id;
    p.t0_s = o.t0_s;
    p.dt_s = o.dt_s;
    const Eigen::Vector2d along = w.v_mps.normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    for (int k = 1; k <= o.horizon_steps; ++k) {
      const double tau = k * o.dt_s;
      const double sa = o.sigma0_m + o.sigma_growth_along_mps * tau;
      const double sc = o.sigma0_m + o.sigma_growth_across_mps * tau;
      Eigen::Matrix2d cov =
          sa * sa * along * along.transpose() + sc * sc * across * across.transpose();
      cov(1, 0) = cov(0, 1);
      p.steps.emplace_back(core::Gaussian2(w.p0_m + tau * w.v_mps, cov));
    }
    out.predictions.push_back(std::move(p));
  }
  return out;
}

std::vector<std::vector<Eigen::Vector2d>> sampleCrowd(
    const std::vector<core::PredictedTrajectory>& predictions, TemporalCorrelation correlation,
    std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<std::vector<Eigen::Vector2d>> out;
  out.reserve(predictions.size());
  for (const auto& p : predictions) {
    if (p.steps.empty()) throw Error("sampleCrowd: empty prediction");
    // One component index per agent, drawn by the first step's weights.
    std::size_t comp = 0;
    {
      double r = u01(rng), acc = 0.0;
      const auto& cs = p.steps.front().components();
      for (std::size_t i = 0; i < cs.size(); ++i) {
        acc += cs[i].weight;
        if (r <= acc) {
          comp = i;
          break;
        }
        comp = i;
      }
    }
    const Eigen::Vector2d z_shared(n01(rng), n01(rng));
    std::vector<Eigen::Vector2d> path;
    path.reserve(p.steps.size() + 1);
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
      const auto& cs = p.steps[k].components();
      const core::Gaussian2& g = cs[std::min(comp, cs.size() - 1)].gaussian;
      const Eigen::Matrix2d l = g.cov().llt().matrixL();
      const Eigen::Vector2d z = correlation == TemporalCorrelation::kShared
                                    ? z_shared
                                    : Eigen::Vector2d(n01(rng), n01(rng));
      path.push_back(g.mean() + l * z);
    }
    // Position at t0: back along the first two sampled points (the planner's extrapolation of
    // the means), or the first point for a single step.
    const Eigen::Vector2d p0 = path.size() >= 2 ? path[0] - (path[1] - path[0]) : path[0];
    path.insert(path.begin(), p0);
    out.push_back(std::move(path));
  }
  return out;
}

bool sampledCollision(const std::vector<double>& t_robot,
                      const std::vector<Eigen::Vector2d>& p_robot,
                      const core::PredictedTrajectory& grid,
                      const std::vector<Eigen::Vector2d>& sample, double radius_m) {
  if (t_robot.empty() || t_robot.size() != p_robot.size() || sample.size() != grid.steps.size() + 1)
    throw Error("sampledCollision: mismatched sizes");
  std::vector<double> t_ped(sample.size());
  for (std::size_t k = 0; k < sample.size(); ++k) t_ped[k] = grid.t0_s + k * grid.dt_s;
  return closestApproach(t_robot, p_robot, t_ped, sample).distance_m <= radius_m;
}

}  // namespace covnav::scenarios

namespace covnav::scenarios {

std::string CrowdSimulationOptions::validate() const {
  std::ostringstream os;
  if (pattern != "crossing" && pattern != "plaza")
    os << "unknown crowd pattern '" << pattern.substr(0, 40) << "' (known: crossing, plaza)";
  else if (pedestrians < 0 || pedestrians > 1000)
    os << "pedestrians must be in [0, 1000], got " << pedestrians;
  else if (!(duration_s > 0.0 && duration_s <= 3600.0))
    os << "duration must be in (0, 3600] s, got " << duration_s;
  else if (!(dt_s > 0.0 && dt_s <= 2.0))
    os << "dt must be in (0, 2] s, got " << dt_s;
  else if (entry != "edge" && entry != "outside")
    os << "unknown crowd entry '" << entry.substr(0, 40) << "' (known: edge, outside)";
  return os.str();
}

namespace {

struct Walker {
  int id;
  Eigen::Vector2d goal;
  double speed;
};

/// The state of one crowd simulation: the walkers, their social-force scene and the tracks
/// recorded so far.
struct CrowdSimulation {
  const Eigen::Vector2d lo, hi;
  const CrowdSimulationOptions& o;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};
  const Eigen::Vector2d c, size;
  const double inset = 0.6;  // entries and goals this far inside the map edge (entry "edge")
  const bool outside = o.entry == "outside";
  collision::StaticWorld world;
  const prediction::SocialForceParams params;
  const std::vector<prediction::SfmObstacle> sfm_obstacles;
  std::vector<Walker> walkers;
  prediction::SfmScene scene;
  int next_id = 1;
  core::Scene out;
  std::vector<std::size_t> track_of;  // walker index -> out.agents index

  /// A simulation of the map [lo_m, hi_m] with its obstacles, its random stream seeded by opt.seed.
  CrowdSimulation(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                  const std::vector<core::Obstacle>& obstacles, const CrowdSimulationOptions& opt)
      : lo(lo_m),
        hi(hi_m),
        o(opt),
        rng(opt.seed),
        c(0.5 * (lo_m + hi_m)),
        size(hi_m - lo_m),
        world(obstacles),
        sfm_obstacles(prediction::prepareObstacles(obstacles)) {}

  /// The point at fraction f along the given edge (0: low x, 1: high x, 2: low y, 3: high y),
  /// `in` metres inside it (negative: beyond it).
  Eigen::Vector2d onEdge(int edge, double f, double in) const {
    switch (edge) {
      case 0:
        return Eigen::Vector2d(lo.x() + in, lo.y() + f * size.y());
      case 1:
        return Eigen::Vector2d(hi.x() - in, lo.y() + f * size.y());
      case 2:
        return Eigen::Vector2d(lo.x() + f * size.x(), lo.y() + in);
      default:
        return Eigen::Vector2d(lo.x() + f * size.x(), hi.y() - in);
    }
  }

  /// Whether a walker fits along the straight way from a to b (every 0.1 m).
  bool freeWay(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
    for (int i = 0; i <= n; ++i)
      if (world.inCollision(a + (b - a) * (static_cast<double>(i) / n), 0.35)) return false;
    return true;
  }

  /// A walker's end on the given edge, drawn in the middle band of the edge when band is set:
  /// inset inside it, or (entry "outside") kOutsideEntryM beyond it with a free way to the
  /// inset point; false when that way is blocked.
  bool edgePoint(int edge, bool band, Eigen::Vector2d* p) {
    const double f = band ? 0.5 + 0.4 * (u(rng) - 0.5) : u(rng);
    const Eigen::Vector2d in = onEdge(edge, f, inset);
    if (!outside) {
      *p = in;
      return !world.inCollision(in, 0.35);
    }
    *p = onEdge(edge, f, -kOutsideEntryM);
    return freeWay(*p, in);
  }

  /// A new walker: an entry *p0 and a goal, free points on the edge and one on the opposite
  /// (crossing) or any other (plaza) edge; a standing walker at the centre after 100 misses.
  Walker newWalker(int id, Eigen::Vector2d* p0) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      int from, to;
      const bool crossing = o.pattern == "crossing";
      if (crossing) {
        from = static_cast<int>(4 * u(rng)) % 4;
        to = from ^ 1;  // 0 <-> 1 (along x), 2 <-> 3 (along y)
      } else {
        from = static_cast<int>(4 * u(rng)) % 4;
        to = (from + 1 + static_cast<int>(3 * u(rng)) % 3) % 4;
      }
      Eigen::Vector2d a, b;
      const bool a_ok = edgePoint(from, crossing, &a);
      const bool b_ok = edgePoint(to, crossing, &b);
      if (!a_ok || !b_ok) continue;
      *p0 = a;
      return Walker{id, b, 0.9 + 0.6 * u(rng)};
    }
    *p0 = c;
    return Walker{id, c, 0.0};
  }

  /// The initial walkers, spread along their ways so the crowd is in steady state at t = 0.
  void spawnCrowd() {
    for (int i = 0; i < o.pedestrians; ++i) {
      Eigen::Vector2d p0;
      Walker w = newWalker(next_id++, &p0);
      p0 = p0 + u(rng) * (w.goal - p0);
      walkers.push_back(w);
      prediction::SfmState<double> s;
      s.p_m = p0;
      s.v_mps = w.speed * (w.goal - p0).normalized();
      scene.initial.push_back(s);
    }
  }

  /// Appends walker i's position at time t to its track (a new track for a new walker).
  void record(std::size_t i, double t) {
    if (i >= track_of.size()) track_of.resize(i + 1, static_cast<std::size_t>(-1));
    if (track_of[i] == static_cast<std::size_t>(-1)) {
      core::AgentTrack tr;
      tr.id = walkers[i].id;
      out.agents.push_back(tr);
      track_of[i] = out.agents.size() - 1;
    }
    out.agents[track_of[i]].append(t, scene.initial[i].p_m);
  }

  /// One social-force step of every walker; a walker at its goal is replaced by a new one.
  void step() {
    scene.agents.clear();
    for (const auto& w : walkers)
      scene.agents.push_back({w.id, w.goal, w.speed, w.speed == 0.0, {}});
    scene.velocity_spacing_s.assign(walkers.size(), o.dt_s);
    scene.extrapolation_s.assign(walkers.size(), 0.0);
    const auto next = prediction::rolloutSocialForce(params, scene, sfm_obstacles, o.dt_s, 1);
    for (std::size_t i = 0; i < walkers.size(); ++i) {
      const Eigen::Vector2d p = next[i][0];
      scene.initial[i].v_mps = (p - scene.initial[i].p_m) / o.dt_s;
      scene.initial[i].p_m = p;
      if ((p - walkers[i].goal).norm() < 0.5) {
        // Replace by a new walker (a new track).
        Eigen::Vector2d p0;
        walkers[i] = newWalker(next_id++, &p0);
        scene.initial[i].p_m = p0;
        scene.initial[i].v_mps = walkers[i].speed * (walkers[i].goal - p0).normalized();
        track_of[i] = static_cast<std::size_t>(-1);
      }
    }
  }
};

}  // namespace

core::Scene simulateCrowd(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                          const std::vector<core::Obstacle>& obstacles,
                          const CrowdSimulationOptions& o) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("crowd simulation: " + problem);
  CrowdSimulation sim(lo, hi, obstacles, o);
  sim.spawnCrowd();
  sim.out.name = "synthetic_" + o.pattern;
  sim.out.dt_s = o.dt_s;
  const int steps = static_cast<int>(std::floor(o.duration_s / o.dt_s + 1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * o.dt_s;
    for (std::size_t i = 0; i < sim.walkers.size(); ++i) sim.record(i, t);
    if (k == steps) break;
    sim.step();
  }
  return std::move(sim.out);
}

}  // namespace covnav::scenarios
