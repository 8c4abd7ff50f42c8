#include "controllers/orca_lp.h"

#include <algorithm>
#include <cmath>

namespace covnav::navigation::detail {
namespace {

/// Below this |sin| of the angle between two lines they count as parallel.
constexpr double kParallelEps = 1e-9;

/// Below this length a vector has no usable direction.
constexpr double kTinyLength = 1e-12;

/// The 2-D cross product det(a, b).
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The unit vector d turned a quarter to the left: the normal of a line toward its permitted side.
Eigen::Vector2d leftNormal(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

/// How far v lies inside the line's half-plane (negative: by how much it violates it).
double signedDistance(const OrcaLine& line, const Eigen::Vector2d& v) {
  return cross(line.direction, v - line.point);
}

/// v shortened to length max_length when longer.
Eigen::Vector2d clipToDisc(const Eigen::Vector2d& v, double max_length) {
  const double n = v.norm();
  return n > max_length ? Eigen::Vector2d(v * (max_length / n)) : v;
}

// ---------------------------------------------------------------------------------------------
// The half-planes.

/// The smallest change u of the relative velocity that takes it onto the velocity obstacle's
/// boundary, and the obstacle's outward unit normal at the point reached.
struct Escape {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
};

/// The escape onto the circle of radius `radius` about `centre`, for a relative velocity w
/// measured from that centre (w = v_rel - centre). `fallback` is the normal when w is ~0.
Escape escapeToCircle(const Eigen::Vector2d& w, double radius, const Eigen::Vector2d& fallback) {
  Escape e;
  const double len = w.norm();
  e.normal = len > kTinyLength ? Eigen::Vector2d(w / len) : fallback;
  e.u = (radius - len) * e.normal;
  return e;
}

/// The unit direction of the tangent from the origin to the disc (x, r), |x| > r, on the left of
/// x (left = true) or on its right.
Eigen::Vector2d legDirection(const Eigen::Vector2d& x, double r, bool left) {
  const double dist2 = x.squaredNorm();
  const double tangent = std::sqrt(dist2 - r * r);
  const double s = left ? r : -r;  // x turned by +-asin(r/|x|), scaled by |x| / |x|^2.
  return Eigen::Vector2d(x.x() * tangent - x.y() * s, x.x() * s + x.y() * tangent) / dist2;
}

/// The escape from the velocity obstacle of discs apart (|x| > r): the cone from the origin
/// tangent to the disc (x, r), cut off by the disc (x / tau, r / tau). A relative velocity in the
/// angular sector of that cutoff circle's near arc leaves through the arc, any other through the
/// leg on its side of the axis.
Escape escapeApart(const Eigen::Vector2d& x, const Eigen::Vector2d& v_rel, double r, double tau_s) {
  const Eigen::Vector2d w = v_rel - x / tau_s;
  const double wx = w.dot(x);
  // In the arc's sector: the angle between w and -x is within acos(r / |x|).
  if (wx < 0.0 && wx * wx > r * r * w.squaredNorm()) {
    return escapeToCircle(w, r / tau_s, -x.normalized());
  }
  const bool left = cross(x, v_rel) > 0.0;
  const Eigen::Vector2d leg = legDirection(x, r, left);
  Escape e;
  e.u = leg.dot(v_rel) * leg - v_rel;  // to the foot of v_rel on the leg
  e.normal = left ? Eigen::Vector2d(leftNormal(leg)) : Eigen::Vector2d(-leftNormal(leg));
  return e;
}

/// The escape of discs that overlap (|x| <= r): every relative velocity collides, so the cutoff
/// is the disc (x / dt, r / dt) that separates them within one step; with no direction to go
/// (w ~ 0), straight apart, and along -x when the centres coincide too.
Escape escapeOverlapping(const Eigen::Vector2d& x, const Eigen::Vector2d& v_rel, double r,
                         double dt_s) {
  const double len = x.norm();
  const Eigen::Vector2d apart =
      len > kTinyLength ? Eigen::Vector2d(-x / len) : Eigen::Vector2d(-Eigen::Vector2d::UnitX());
  return escapeToCircle(v_rel - x / dt_s, r / dt_s, apart);
}

/// The agent's ORCA half-plane against one neighbour.
OrcaLine lineAgainst(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double radius_m,
                     const OrcaNeighbour& nb, double tau_s, double dt_s) {
  const Eigen::Vector2d x = nb.position - p;
  const Eigen::Vector2d v_rel = v - nb.velocity;
  const double r = radius_m + nb.radius_m;
  const Escape e = x.squaredNorm() > r * r ? escapeApart(x, v_rel, r, tau_s)
                                           : escapeOverlapping(x, v_rel, r, dt_s);
  OrcaLine line;
  line.point = v + nb.responsibility * e.u;
  line.direction = Eigen::Vector2d(e.normal.y(), -e.normal.x());  // normal on its left
  return line;
}

// ---------------------------------------------------------------------------------------------
// The linear programs.

/// What a program optimises: the point closest to `target`, or (directional) the point furthest
/// along the unit vector `target`.
struct Objective {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  bool directional = false;
};

/// The parameters [lo, hi] of the points point + t * direction of a line.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The part of the line inside the speed disc; false when the line misses the disc.
bool intervalInDisc(const OrcaLine& line, double max_speed_mps, Interval* out) {
  // |point + t d|^2 <= s^2 with |d| = 1: t^2 + 2 b t + |point|^2 - s^2 <= 0.
  const double b = line.point.dot(line.direction);
  const double disc = b * b - line.point.squaredNorm() + max_speed_mps * max_speed_mps;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  out->lo = -b - root;
  out->hi = -b + root;
  return true;
}

/// Narrows the interval of `line` to the half-planes lines[0, count); false when it empties. A
/// line parallel to an earlier one is wholly inside or wholly outside it.
bool narrowByLines(const std::vector<OrcaLine>& lines, std::size_t count, const OrcaLine& line,
                   Interval* iv) {
  for (std::size_t j = 0; j < count; ++j) {
    // det(d_j, point + t d - p_j) = num + t den >= 0.
    const double den = cross(lines[j].direction, line.direction);
    const double num = cross(lines[j].direction, line.point - lines[j].point);
    if (std::abs(den) <= kParallelEps) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) {
      iv->lo = std::max(iv->lo, t);
    } else {
      iv->hi = std::min(iv->hi, t);
    }
    if (iv->lo > iv->hi) return false;
  }
  return true;
}

/// The 1-D program on lines[i], bounded by the disc and lines[0, i); leaves *result alone and
/// returns false when that is empty.
bool solveOnLine(const std::vector<OrcaLine>& lines, std::size_t i, double max_speed_mps,
                 const Objective& objective, Eigen::Vector2d* result) {
  const OrcaLine& line = lines[i];
  Interval iv;
  if (!intervalInDisc(line, max_speed_mps, &iv) || !narrowByLines(lines, i, line, &iv)) {
    return false;
  }
  double t = 0.0;
  if (objective.directional) {
    t = objective.target.dot(line.direction) > 0.0 ? iv.hi : iv.lo;
  } else {
    t = std::clamp((objective.target - line.point).dot(line.direction), iv.lo, iv.hi);
  }
  *result = line.point + t * line.direction;
  return true;
}

/// The 2-D program over the disc and all lines, adding one line at a time: the optimum stays
/// while it satisfies the new line and otherwise moves onto it. Returns lines.size() on success,
/// else the index of the line whose 1-D program is empty (*result: the optimum before it).
std::size_t solvePlanar(const std::vector<OrcaLine>& lines, double max_speed_mps,
                        const Objective& objective, Eigen::Vector2d* result) {
  *result = objective.directional ? Eigen::Vector2d(max_speed_mps * objective.target)
                                  : clipToDisc(objective.target, max_speed_mps);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (signedDistance(lines[i], *result) >= 0.0) continue;
    if (!solveOnLine(lines, i, max_speed_mps, objective, result)) return i;
  }
  return lines.size();
}

/// The boundary of {v : signedDistance(earlier, v) >= signedDistance(line, v)}: where both lines
/// are violated equally, permitted side where `earlier` is violated less. False for an earlier
/// line parallel to `line` and facing the same way (it is then never the more violated one).
bool equalViolationLine(const OrcaLine& line, const OrcaLine& earlier, OrcaLine* out) {
  const double den = cross(earlier.direction, line.direction);
  if (std::abs(den) <= kParallelEps) {
    if (line.direction.dot(earlier.direction) > 0.0) return false;
    out->point = 0.5 * (line.point + earlier.point);  // opposite: the midline
  } else {
    const double t = cross(earlier.direction, earlier.point - line.point) / den;
    out->point = line.point + t * line.direction;  // where the two lines cross
  }
  // The difference of the two distances has gradient leftNormal(d_earlier - d_line).
  out->direction = (earlier.direction - line.direction).normalized();
  return true;
}

/// The 3-D program from line `first` on: minimise the largest violation s over the disc. Each
/// line violated by more than the current s moves the optimum onto the plane where that line's
/// violation is s; there the program is 2-D: push as far into the line as possible while no
/// earlier line is violated more.
void minimiseLargestViolation(const std::vector<OrcaLine>& lines, std::size_t first,
                              double max_speed_mps, Eigen::Vector2d* result) {
  double largest = 0.0;  // the lines before `first` hold at *result
  std::vector<OrcaLine> projected;
  for (std::size_t i = first; i < lines.size(); ++i) {
    if (-signedDistance(lines[i], *result) <= largest) continue;
    projected.clear();
    for (std::size_t j = 0; j < i; ++j) {
      OrcaLine equal;
      if (equalViolationLine(lines[i], lines[j], &equal)) projected.push_back(equal);
    }
    const Objective into_line{leftNormal(lines[i].direction), true};
    Eigen::Vector2d candidate;
    // Never empty in exact arithmetic (the 3-D optimum lies in it); on round-off keep *result.
    if (solvePlanar(projected, max_speed_mps, into_line, &candidate) == projected.size()) {
      *result = candidate;
    }
    largest = std::max(largest, -signedDistance(lines[i], *result));
  }
}

}  // namespace

std::vector<OrcaLine> orcaLines(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double radius_m,
                                const std::vector<OrcaNeighbour>& neighbours, double tau_s,
                                double dt_s) {
  std::vector<OrcaLine> lines;
  lines.reserve(neighbours.size());
  for (const OrcaNeighbour& nb : neighbours) {
    lines.push_back(lineAgainst(p, v, radius_m, nb, tau_s, dt_s));
  }
  return lines;
}

Eigen::Vector2d solveOrca(const std::vector<OrcaLine>& lines, double max_speed_mps,
                          const Eigen::Vector2d& v_pref, bool* feasible) {
  Eigen::Vector2d result;
  const std::size_t failed = solvePlanar(lines, max_speed_mps, {v_pref, false}, &result);
  if (feasible != nullptr) *feasible = failed == lines.size();
  if (failed < lines.size()) minimiseLargestViolation(lines, failed, max_speed_mps, &result);
  return result;
}

}  // namespace covnav::navigation::detail
