#include "covnav/scenarios/closed_loop/episode_set.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "covnav/collision/static_world.h"
#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/scenarios/plan_once.h"

namespace covnav::scenarios {

using navigation::positionAt;

std::string episodeProtocolName(EpisodeProtocol protocol) {
  return protocol == EpisodeProtocol::kReplace ? "replace" : "crossing";
}

EpisodeProtocol parseEpisodeProtocol(const std::string& name) {
  for (auto p : {EpisodeProtocol::kCrossing, EpisodeProtocol::kReplace})
    if (episodeProtocolName(p) == name) return p;
  throw Error("unknown episode protocol '" + name.substr(0, 40) + "' (known: crossing, replace)");
}

std::string EpisodeSetOptions::validate() const {
  std::ostringstream os;
  if (episodes == 0 || episodes > 100000)
    os << "episodes must be in [1, 100000], got " << episodes;
  else if (!(cell_m >= 0.1 && cell_m <= 5.0))
    os << "the cell size must be in [0.1, 5] m, got " << cell_m;
  else if (!(body_radius_m >= 0.0 && body_radius_m <= 2.0))
    os << "the body radius must be in [0, 2] m, got " << body_radius_m;
  else if (min_obstacle_cells < 1)
    os << "min obstacle cells must be >= 1";
  else if (!(min_length_m >= 1.0 && max_length_m >= min_length_m && max_length_m <= 100.0))
    os << "need 1 <= min length <= max length <= 100 m";
  else if (!(crossing_jitter_rad >= 0.0 && crossing_jitter_rad <= M_PI / 2))
    os << "the crossing jitter must be in [0, pi/2] rad";
  else if (!(start_clearance_m >= 0.0 && encounter_m > 0.0) || min_encounters < 0)
    os << "start clearance, encounter distance and encounters must be >= 0";
  else if (!(time_limit_factor >= 1.0 && history_s >= 0.0))
    os << "the time limit factor must be >= 1 and the history >= 0 s";
  else if (!(synthetic_duration_s > 10.0 && synthetic_duration_s <= 3600.0))
    os << "the synthetic duration must be in (10, 3600] s";
  else if (!(replace_min_length_m >= 0.5 && replace_min_length_m <= 100.0))
    os << "the replaced walk's minimum length must be in [0.5, 100] m";
  else if (!(replace_edge_margin_m >= 0.0 && replace_edge_margin_m <= 10.0))
    os << "the replace protocol's edge margin must be in [0, 10] m";
  else if (!(replace_start_clearance_m >= 0.0 && replace_start_clearance_m <= 10.0))
    os << "the replace protocol's start clearance must be in [0, 10] m";
  return os.str();
}

namespace {

/// Uniform in [0, 1) from the raw 64-bit output (std::mt19937_64's sequence is fixed by the
/// standard; the std distributions are not), so the episode files are the same everywhere.
struct Uniform {
  std::mt19937_64 gen;
  double operator()() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }
  double in(double a, double b) { return a + (b - a) * (*this)(); }
};

/// A grid over the map: cell (i, j) covers [lo + i c, lo + (i + 1) c] x [...].
struct Grid {
  Eigen::Vector2d lo;
  double c;
  int nx, ny;
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  Eigen::Vector2d centre(int i, int j) const { return lo + c * Eigen::Vector2d(i + 0.5, j + 0.5); }
  bool cellOf(const Eigen::Vector2d& p, int* i, int* j) const {
    *i = static_cast<int>(std::floor((p.x() - lo.x()) / c));
    *j = static_cast<int>(std::floor((p.y() - lo.y()) / c));
    return *i >= 0 && *j >= 0 && *i < nx && *j < ny;
  }
};

/// Marks every cell that a disc of radius r centred on the segment a-b touches.
void markSegment(const Grid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r,
                 std::vector<char>* visited) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * g.c))));
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
    const int i0 = static_cast<int>(std::floor((p.x() - r - g.lo.x()) / g.c));
    const int i1 = static_cast<int>(std::floor((p.x() + r - g.lo.x()) / g.c));
    const int j0 = static_cast<int>(std::floor((p.y() - r - g.lo.y()) / g.c));
    const int j1 = static_cast<int>(std::floor((p.y() + r - g.lo.y()) / g.c));
    for (int j = std::max(0, j0); j <= std::min(g.ny - 1, j1); ++j)
      for (int i = std::max(0, i0); i <= std::min(g.nx - 1, i1); ++i) {
        // Distance from p to the cell rectangle.
        const Eigen::Vector2d lo = g.lo + g.c * Eigen::Vector2d(i, j);
        const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - lo.x() - g.c});
        const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - lo.y() - g.c});
        if (dx * dx + dy * dy <= r * r) (*visited)[g.at(i, j)] = 1;
      }
  }
}

/// Boxes covering the marked cells: row runs, merged with identical runs of the rows above.
std::vector<core::Obstacle> cellsToBoxes(const Grid& g, const std::vector<char>& occupied) {
  struct Run {
    int i0, i1, j0, j1;
  };
  std::vector<Run> open, done;
  for (int j = 0; j < g.ny; ++j) {
    std::vector<Run> row;
    for (int i = 0; i < g.nx;) {
      if (!occupied[g.at(i, j)]) {
        ++i;
        continue;
      }
      int e = i;
      while (e + 1 < g.nx && occupied[g.at(e + 1, j)]) ++e;
      row.push_back({i, e, j, j});
      i = e + 1;
    }
    std::vector<Run> next;
    for (Run r : row) {
      auto it = std::find_if(open.begin(), open.end(),
                             [&](const Run& o) { return o.i0 == r.i0 && o.i1 == r.i1; });
      if (it != open.end()) {
        r.j0 = it->j0;
        open.erase(it);
      }
      next.push_back(r);
    }
    for (const Run& o : open) done.push_back(o);
    open = next;
  }
  for (const Run& o : open) done.push_back(o);
  std::vector<core::Obstacle> out;
  for (const Run& r : done) {
    core::BoxObstacle b;
    const Eigen::Vector2d lo = g.lo + g.c * Eigen::Vector2d(r.i0, r.j0);
    const Eigen::Vector2d hi = g.lo + g.c * Eigen::Vector2d(r.i1 + 1, r.j1 + 1);
    b.center_m = 0.5 * (lo + hi);
    b.half_extents_m = 0.5 * (hi - lo);
    out.push_back(b);
  }
  return out;
}

/// The walking axis (in [0, pi)) of the displacements, weighted by length, that lie within
/// radius of p (everywhere when radius is infinite); nan without any.
double flowAxis(const core::Scene& crowd, const Eigen::Vector2d& p, double radius) {
  double c = 0.0, s = 0.0;
  for (const auto& a : crowd.agents)
    for (std::size_t k = 1; k < a.size(); ++k) {
      const Eigen::Vector2d d = a.p_world[k] - a.p_world[k - 1];
      const double dt = a.t_s[k] - a.t_s[k - 1];
      const double len = d.norm();
      if (dt <= 0.0 || len / dt < 0.3) continue;  // standing or jitter
      if (std::isfinite(radius) && (0.5 * (a.p_world[k] + a.p_world[k - 1]) - p).norm() > radius)
        continue;
      const double th = std::atan2(d.y(), d.x());
      c += len * std::cos(2.0 * th);
      s += len * std::sin(2.0 * th);
    }
  if (c == 0.0 && s == 0.0) return std::numeric_limits<double>::quiet_NaN();
  double axis = 0.5 * std::atan2(s, c);
  if (axis < 0.0) axis += M_PI;
  return axis;
}

std::string fmt(double x, int digits = 2) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << x;
  return os.str();
}

/// Never-entered patches of the recording (at least o.min_obstacle_cells cells of g) as boxes
/// added to s's obstacles; counted in out.
void addNeverEnteredObstacles(const Grid& g, const core::Scene& crowd, const EpisodeSetOptions& o,
                              Scenario* s, EpisodeSet* out) {
  // Never-entered cells become obstacles.
  std::vector<char> visited(static_cast<std::size_t>(g.nx) * g.ny, 0);
  for (const auto& a : crowd.agents) {
    if (a.size() == 1) markSegment(g, a.p_world[0], a.p_world[0], o.body_radius_m, &visited);
    for (std::size_t k = 1; k < a.size(); ++k)
      markSegment(g, a.p_world[k - 1], a.p_world[k], o.body_radius_m, &visited);
  }
  std::vector<char> obstacle(visited.size(), 0), seen(visited.size(), 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (visited[g.at(i, j)] || seen[g.at(i, j)]) continue;
      std::vector<std::size_t> patch;
      std::deque<std::pair<int, int>> q{{i, j}};
      seen[g.at(i, j)] = 1;
      while (!q.empty()) {
        const auto [ci, cj] = q.front();
        q.pop_front();
        patch.push_back(g.at(ci, cj));
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int ni = ci + di[d], nj = cj + dj[d];
          if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
          const std::size_t id = g.at(ni, nj);
          if (visited[id] || seen[id]) continue;
          seen[id] = 1;
          q.push_back({ni, nj});
        }
      }
      if (static_cast<int>(patch.size()) >= o.min_obstacle_cells) {
        for (std::size_t id : patch) obstacle[id] = 1;
        out->obstacle_cells += patch.size();
      } else {
        ++out->free_patches_kept;
      }
    }
  for (auto& b : cellsToBoxes(g, obstacle)) s->obstacles.push_back(std::move(b));
}

/// The cells where the robot's centre is clear by its radius, labelled by 8-connected component
/// (-1: not free): a start and a goal must share one.
struct FreeComponents {
  Grid g;
  std::vector<int> label;
  int of(const Eigen::Vector2d& p) const {
    int i, j;
    return g.cellOf(p, &i, &j) ? label[g.at(i, j)] : -1;
  }
};

FreeComponents freeComponents(const Grid& g, const Scenario& s,
                              const collision::StaticWorld& world) {
  const double robot_r = s.robot.radius_m;
  std::vector<char> free_cell(static_cast<std::size_t>(g.nx) * g.ny, 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Eigen::Vector2d c = g.centre(i, j);
      const bool inside = c.x() > s.lo_m.x() + robot_r && c.x() < s.hi_m.x() - robot_r &&
                          c.y() > s.lo_m.y() + robot_r && c.y() < s.hi_m.y() - robot_r;
      free_cell[g.at(i, j)] = inside && !world.inCollision(c, robot_r) ? 1 : 0;
    }
  FreeComponents out{g, std::vector<int>(free_cell.size(), -1)};
  std::vector<int>& component = out.label;
  {
    int label = 0;
    for (std::size_t start = 0; start < free_cell.size(); ++start) {
      if (!free_cell[start] || component[start] >= 0) continue;
      std::deque<std::size_t> q{start};
      component[start] = label;
      while (!q.empty()) {
        const std::size_t id = q.front();
        q.pop_front();
        const int ci = static_cast<int>(id % g.nx), cj = static_cast<int>(id / g.nx);
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int ni = ci + di, nj = cj + dj;
            if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
            const std::size_t n = g.at(ni, nj);
            if (!free_cell[n] || component[n] >= 0) continue;
            component[n] = label;
            q.push_back(n);
          }
      }
      ++label;
    }
  }
  return out;
}

/// A point rounded to centimetres, as the episode files hold it.
Eigen::Vector2d centimetres(const Eigen::Vector2d& p) {
  return Eigen::Vector2d(std::round(p.x() * 100.0) / 100.0, std::round(p.y() * 100.0) / 100.0);
}

/// The summary's lines on the map: the never-entered obstacles, or the synthetic crowd.
std::string mapSummary(bool recorded, const EpisodeSet& out, const EpisodeSetOptions& o,
                       const Scenario& s) {
  std::ostringstream sm;
  if (recorded)
    sm << "Static obstacles: the " << out.obstacle_cells << " cells of " << fmt(o.cell_m, 2)
       << " m that no pedestrian (a " << fmt(o.body_radius_m, 2)
       << " m disc along each recorded track) entered in the whole recording, as boxes;\n"
       << out.free_patches_kept << " never-entered patches of fewer than " << o.min_obstacle_cells
       << " cells were left free. Predicted with the split-" << s.model_set
       << " models (trained without this scene).\n";
  else
    sm << "Synthetic crowd simulated for " << fmt(o.synthetic_duration_s, 0)
       << " s; the template's obstacles.\n";
  return sm.str();
}

/// Why pedestrians do not qualify for the replace protocol, counted.
struct ReplaceLeftOut {
  std::size_t short_walk = 0, off_map = 0, blocked = 0, crowded = 0, late = 0;
};

/// The replace protocol's candidates, one per qualifying recorded pedestrian, in the crowd's
/// order; *attempts counts the pedestrians with two samples or more.
std::vector<Episode> replacementCandidates(const core::Scene& crowd, const EpisodeSetOptions& o,
                                           const Scenario& s, const collision::StaticWorld& world,
                                           const FreeComponents& components, double crowd_end_s,
                                           std::size_t* attempts, ReplaceLeftOut* left_out) {
  const double v_max = s.robot.max_speed_mps;
  const double robot_clear = s.robot.radius_m + 0.1;
  std::vector<Episode> eligible;  // each replaces its Episode::replaces_agent
  for (const auto& a : crowd.agents) {
    if (a.size() < 2) {
      ++left_out->short_walk;
      continue;
    }
    ++*attempts;
    const Eigen::Vector2d p0 = centimetres(a.p_world.front()), p1 = centimetres(a.p_world.back());
    const double len = (p1 - p0).norm();
    if (len < o.replace_min_length_m) {
      ++left_out->short_walk;
      continue;
    }
    auto inside = [&](const Eigen::Vector2d& p) {
      const double in = o.replace_edge_margin_m;
      return p.x() > s.lo_m.x() + in && p.x() < s.hi_m.x() - in && p.y() > s.lo_m.y() + in &&
             p.y() < s.hi_m.y() - in;
    };
    if (!inside(p0) || !inside(p1)) {
      ++left_out->off_map;
      continue;
    }
    const int ca = components.of(p0);
    if (world.inCollision(p0, robot_clear) || world.inCollision(p1, robot_clear) || ca < 0 ||
        ca != components.of(p1)) {
      ++left_out->blocked;
      continue;
    }
    const double t0 = std::round(a.t_s.front() * 100.0) / 100.0;
    if (t0 + o.time_limit_factor * len / v_max > crowd_end_s) {
      ++left_out->late;
      continue;
    }
    bool clear = true;
    for (const auto& b : crowd.agents) {
      if (b.id == a.id || b.empty() || b.t_s.front() > t0 || b.t_s.back() < t0) continue;
      if ((positionAt(b.t_s, b.p_world, t0) - p0).norm() < o.replace_start_clearance_m) {
        clear = false;
        break;
      }
    }
    if (!clear) {
      ++left_out->crowded;
      continue;
    }
    Episode c;
    c.start_m = p0;
    c.goal_m = p1;
    // The robot takes over the pedestrian's motion: their first recorded velocity (heading
    // and speed, capped at the robot's), not a standing start among the people who entered
    // with them.
    const Eigen::Vector2d v0 = (a.p_world[1] - a.p_world[0]) / (a.t_s[1] - a.t_s[0]);
    const bool moving = v0.norm() >= 0.1;
    c.heading_rad =
        moving ? std::atan2(v0.y(), v0.x()) : std::atan2(p1.y() - p0.y(), p1.x() - p0.x());
    c.heading_rad = std::round(c.heading_rad * 1000.0) / 1000.0;
    c.initial_speed_mps = moving ? std::round(std::min(v_max, v0.norm()) * 100.0) / 100.0 : 0.0;
    c.start_time_s = t0;
    c.replaces_agent = a.id;
    eligible.push_back(c);
  }
  return eligible;
}

/// A seeded order of the candidates (Fisher-Yates on the raw generator), then the evaluation
/// set's first `episodes`, or the development set's next ones, into s's episodes by start time.
void takeSeededShare(std::vector<Episode> eligible, const EpisodeSetOptions& o, Scenario* s) {
  Uniform u{std::mt19937_64(o.seed)};
  for (std::size_t i = eligible.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(u() * static_cast<double>(i));
    std::swap(eligible[i - 1], eligible[std::min(j, i - 1)]);
  }
  const std::size_t first = o.development ? std::min(o.episodes, eligible.size()) : 0;
  const std::size_t last = std::min(eligible.size(), first + o.episodes);
  if (!o.development && last - first < o.episodes)
    throw Error("episode set: only " + std::to_string(eligible.size()) + " pedestrians of " +
                s->name + " qualify for the replace protocol, fewer than the " +
                std::to_string(o.episodes) + " episodes asked for");
  if (last <= first)
    throw Error("episode set: no pedestrian of " + s->name +
                " is left for a development set after the evaluation set's " +
                std::to_string(o.episodes));
  s->episodes.clear();
  for (std::size_t k = first; k < last; ++k) s->episodes.push_back(eligible[k]);
  std::stable_sort(s->episodes.begin(), s->episodes.end(), [](const Episode& a, const Episode& b) {
    return a.start_time_s < b.start_time_s;
  });
}

/// The replace protocol: the robot replaces a recorded pedestrian (their first and last
/// positions, start time and first velocity); the eligible ones in a seeded order.
void replaceEpisodes(const core::Scene& crowd, const EpisodeSetOptions& o,
                     const collision::StaticWorld& world, const FreeComponents& components,
                     bool recorded, Scenario* scenario, EpisodeSet* result) {
  Scenario& s = *scenario;
  EpisodeSet& out = *result;
  ReplaceLeftOut left;
  const std::vector<Episode> eligible =
      replacementCandidates(crowd, o, s, world, components, out.crowd_end_s, &out.attempts, &left);
  out.eligible = eligible.size();
  takeSeededShare(eligible, o, &s);
  out.scenario = s;
  std::ostringstream sm;
  sm << s.episodes.size() << " closed-loop episodes (covnav scenarios generate --protocol replace"
     << (o.development ? " --part development" : "") << ", seed " << o.seed
     << "): the robot replaces a recorded pedestrian (start and goal: their first and last "
        "recorded\npositions, start time: their first time, initial velocity: their first "
        "recorded one, capped at the robot's speed; removed from the crowd). Of "
     << crowd.agents.size() << " pedestrians " << eligible.size()
     << " qualify; left out: " << left.short_walk << " walking less than "
     << fmt(o.replace_min_length_m, 1) << " m, " << left.off_map << " with an end within "
     << fmt(o.replace_edge_margin_m, 1) << " m of the map's edge,\n"
     << left.blocked << " with an end in or beside a static obstacle or not connected, "
     << left.crowded << " with another pedestrian within " << fmt(o.replace_start_clearance_m, 1)
     << " m of the start, " << left.late << " whose time limit (" << fmt(o.time_limit_factor, 1)
     << " x length / v_max) ends after the recording. "
     << (o.development ? "The development set: the pedestrians after the evaluation set's " +
                             std::to_string(o.episodes) + " in the seeded order.\n"
                       : "The evaluation set: the first " + std::to_string(o.episodes) +
                             " in the seeded order.\n");
  sm << mapSummary(recorded, out, o, s);
  out.summary = sm.str();
}

/// A pedestrian's sample (time, position).
struct Sample {
  double t;
  Eigen::Vector2d p;
};

/// Every pedestrian's samples by time, for picking where to cross.
std::vector<Sample> samplesByTime(const core::Scene& crowd) {
  std::vector<Sample> samples;
  for (const auto& a : crowd.agents)
    for (std::size_t k = 0; k < a.size(); ++k) samples.push_back({a.t_s[k], a.p_world[k]});
  std::sort(samples.begin(), samples.end(),
            [](const Sample& a, const Sample& b) { return a.t < b.t; });
  return samples;
}

/// The crossing protocol's draws of one episode, from one seeded generator.
struct CrossingDraw {
  const core::Scene& crowd;
  const EpisodeSetOptions& o;
  const Scenario& s;
  const collision::StaticWorld& world;
  const FreeComponents& components;
  std::vector<Sample> samples;
  double flow_axis_rad;
  std::size_t* attempts;
  Uniform u;

  /// One try: a start time in [slot_lo, slot_hi), a point where someone walks soon after, a line
  /// through it across the local flow, shortened until both ends are clear and connected; kept
  /// when its start is clear and it meets enough pedestrians.
  bool tryEpisode(double slot_lo, double slot_hi, Episode* e) {
    const double robot_r = s.robot.radius_m;
    const double v_max = s.robot.max_speed_mps;
    ++*attempts;
    const double t = u.in(slot_lo, slot_hi);
    const double t_cross = o.max_length_m / (2.0 * v_max);
    // A pedestrian the robot would meet half-way: seen in [t + 1, t + t_cross + 3].
    const auto first = std::lower_bound(samples.begin(), samples.end(), t + 1.0,
                                        [](const Sample& a, double v) { return a.t < v; });
    const auto last = std::lower_bound(samples.begin(), samples.end(), t + t_cross + 3.0,
                                       [](const Sample& a, double v) { return a.t < v; });
    if (first == last) return false;
    const std::size_t pick = static_cast<std::size_t>(u() * static_cast<double>(last - first));
    const Eigen::Vector2d c = (first + static_cast<std::ptrdiff_t>(pick))->p;
    double axis = flowAxis(crowd, c, 2.0);
    if (!std::isfinite(axis)) axis = flow_axis_rad;
    const double dir =
        axis + M_PI / 2.0 + o.crossing_jitter_rad * (2.0 * u() - 1.0) + (u() < 0.5 ? 0.0 : M_PI);
    const Eigen::Vector2d d(std::cos(dir), std::sin(dir));
    for (double len = u.in(o.min_length_m, o.max_length_m); len >= o.min_length_m - 1e-9;
         len *= 0.9) {
      // Centimetres in the file; the checks see the rounded points.
      const Eigen::Vector2d a = centimetres(c - 0.5 * len * d), b = centimetres(c + 0.5 * len * d);
      auto ok = [&](const Eigen::Vector2d& p) {
        const double in = o.edge_margin_m;
        return p.x() > s.lo_m.x() + in && p.x() < s.hi_m.x() - in && p.y() > s.lo_m.y() + in &&
               p.y() < s.hi_m.y() - in && !world.inCollision(p, robot_r + 0.1);
      };
      if (!ok(a) || !ok(b)) continue;
      len = (b - a).norm();
      const int ca = components.of(a);
      if (ca < 0 || ca != components.of(b)) continue;
      // Clear start; pedestrians met on the way.
      bool clear = true;
      std::set<int> met;
      const double t_drive = len / v_max + 2.0;
      for (const auto& ag : crowd.agents) {
        if (ag.empty() || ag.t_s.back() < t || ag.t_s.front() > t + t_drive) continue;
        for (double tq = std::max(t, ag.t_s.front()); tq <= std::min(t + t_drive, ag.t_s.back());
             tq += 0.2) {
          const Eigen::Vector2d p = positionAt(ag.t_s, ag.p_world, tq);
          if (tq <= t + 1.0 && (p - a).norm() < o.start_clearance_m) clear = false;
          const double s_on = std::clamp((p - a).dot(b - a) / (len * len), 0.0, 1.0);
          if ((a + s_on * (b - a) - p).norm() < o.encounter_m) met.insert(ag.id);
        }
        if (!clear) break;
      }
      if (!clear || static_cast<int>(met.size()) < o.min_encounters) continue;
      e->start_m = a;
      e->goal_m = b;
      e->heading_rad = std::atan2(b.y() - a.y(), b.x() - a.x());
      e->start_time_s = std::round(t * 100.0) / 100.0;
      return true;
    }
    return false;
  }
};

/// The crossing protocol: one drive per time slot across the local flow, meeting at least
/// o.min_encounters pedestrians on its line.
void crossingEpisodes(const core::Scene& crowd, const EpisodeSetOptions& o,
                      const collision::StaticWorld& world, const FreeComponents& components,
                      bool recorded, Scenario* scenario, EpisodeSet* result) {
  Scenario& s = *scenario;
  EpisodeSet& out = *result;
  const double v_max = s.robot.max_speed_mps;
  const double t_lo = out.crowd_start_s + o.history_s;
  const double t_hi = out.crowd_end_s - o.time_limit_factor * o.max_length_m / v_max;
  if (!(t_hi > t_lo))
    throw Error("episode set: the crowd of " + s.name + " lasts " +
                fmt(out.crowd_end_s - out.crowd_start_s, 1) +
                " s, too short for episodes of the time limit");
  CrossingDraw draw{crowd,
                    o,
                    s,
                    world,
                    components,
                    samplesByTime(crowd),
                    out.flow_axis_rad,
                    &out.attempts,
                    Uniform{std::mt19937_64(o.seed)}};
  const auto tryEpisode = [&](double slot_lo, double slot_hi, Episode* e) {
    return draw.tryEpisode(slot_lo, slot_hi, e);
  };
  s.episodes.clear();
  const double slot = (t_hi - t_lo) / static_cast<double>(o.episodes);
  std::size_t missing = 0;
  for (std::size_t k = 0; k < o.episodes; ++k) {
    Episode e;
    bool found = false;
    for (int attempt = 0; attempt < 200 && !found; ++attempt)
      found = tryEpisode(t_lo + k * slot, t_lo + (k + 1) * slot, &e);
    if (found)
      s.episodes.push_back(e);
    else
      ++missing;
  }
  for (std::size_t attempt = 0; missing > 0 && attempt < 2000 * missing; ++attempt) {
    Episode e;
    if (tryEpisode(t_lo, t_hi, &e)) {
      s.episodes.push_back(e);
      --missing;
    }
  }
  if (missing > 0)
    throw Error("episode set: found only " + std::to_string(s.episodes.size()) + " of " +
                std::to_string(o.episodes) + " episodes for " + s.name +
                " (relax the minimum number of encounters or the episode lengths)");
  std::stable_sort(s.episodes.begin(), s.episodes.end(), [](const Episode& a, const Episode& b) {
    return a.start_time_s < b.start_time_s;
  });
  out.scenario = s;
  std::ostringstream sm;
  sm << s.episodes.size() << " closed-loop episodes (covnav scenarios generate, seed " << o.seed
     << "), start times " << fmt(t_lo, 1) << " .. " << fmt(t_hi, 1)
     << " s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow\n"
     << "(perpendicular to it within " << fmt(o.crossing_jitter_rad * 180.0 / M_PI, 0)
     << " degrees) over " << fmt(o.min_length_m, 1) << " .. " << fmt(o.max_length_m, 1)
     << " m and meets >= " << o.min_encounters << " pedestrians within " << fmt(o.encounter_m, 1)
     << " m of its line; dominant flow axis " << fmt(out.flow_axis_rad * 180.0 / M_PI, 0)
     << " degrees.\n";
  sm << mapSummary(recorded, out, o, s);
  out.summary = sm.str();
}

}  // namespace

EpisodeSet generateEpisodeSet(const Scenario& base, const std::string& data_root,
                              const EpisodeSetOptions& o) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("episode set: " + problem);
  EpisodeSet out;
  Scenario s = base;
  const bool recorded = s.crowd.kind == CrowdSource::Kind::kRecorded;
  if (recorded) {
    s.crowd.first_frame = std::numeric_limits<std::int64_t>::min();
    s.crowd.last_frame = std::numeric_limits<std::int64_t>::max();
  } else {
    s.crowd.duration_s = o.synthetic_duration_s;
  }
  s.model_set = defaultModelSet(s);
  const core::Scene crowd = loadCrowd(s, recorded ? data_root : std::string());
  out.crowd_start_s = std::numeric_limits<double>::infinity();
  out.crowd_end_s = -std::numeric_limits<double>::infinity();
  for (const auto& a : crowd.agents) {
    if (a.empty()) continue;
    out.crowd_start_s = std::min(out.crowd_start_s, a.t_s.front());
    out.crowd_end_s = std::max(out.crowd_end_s, a.t_s.back());
  }
  if (!(out.crowd_end_s > out.crowd_start_s)) throw Error("episode set: the crowd is empty");

  Grid g{s.lo_m, o.cell_m, static_cast<int>(std::ceil((s.hi_m.x() - s.lo_m.x()) / o.cell_m)),
         static_cast<int>(std::ceil((s.hi_m.y() - s.lo_m.y()) / o.cell_m))};
  if (recorded) addNeverEnteredObstacles(g, crowd, o, &s, &out);
  const collision::StaticWorld world(s.obstacles);
  const FreeComponents components = freeComponents(g, s, world);
  out.flow_axis_rad =
      flowAxis(crowd, Eigen::Vector2d::Zero(), std::numeric_limits<double>::infinity());
  if (o.protocol == EpisodeProtocol::kReplace) {
    // eth_crossing -> eth_replace
    const std::string tail = "_crossing";
    if (s.name.size() > tail.size() &&
        s.name.compare(s.name.size() - tail.size(), tail.size(), tail) == 0)
      s.name.resize(s.name.size() - tail.size());
    s.name += "_replace";
  }
  if (o.development) s.name += "_dev";
  if (o.protocol == EpisodeProtocol::kReplace)
    replaceEpisodes(crowd, o, world, components, recorded, &s, &out);
  else
    crossingEpisodes(crowd, o, world, components, recorded, &s, &out);
  return out;
}

}  // namespace covnav::scenarios
