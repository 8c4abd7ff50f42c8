#include "covnav/navigation/closest_approach.h"

#include <algorithm>

#include "covnav/core/error.h"

namespace covnav::navigation {

Eigen::Vector2d positionAt(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p,
                           double tq) {
  if (t.empty() || t.size() != p.size()) throw Error("positionAt: empty or mismatched knots");
  if (tq <= t.front()) return p.front();
  if (tq >= t.back()) return p.back();
  const auto it = std::upper_bound(t.begin(), t.end(), tq);
  const std::size_t j = static_cast<std::size_t>(it - t.begin());
  const double span = t[j] - t[j - 1];
  if (!(span > 0.0)) return p[j];
  const double a = (tq - t[j - 1]) / span;
  return p[j - 1] + a * (p[j] - p[j - 1]);
}

ClosestApproach closestApproach(const std::vector<double>& t_a,
                                const std::vector<Eigen::Vector2d>& p_a,
                                const std::vector<double>& t_b,
                                const std::vector<Eigen::Vector2d>& p_b) {
  if (t_a.empty() || t_b.empty() || t_a.size() != p_a.size() || t_b.size() != p_b.size())
    throw Error("closestApproach: empty or mismatched knot lists");
  ClosestApproach out;
  const double lo = std::max(t_a.front(), t_b.front());
  const double hi = std::min(t_a.back(), t_b.back());
  if (!(hi >= lo)) return out;
  std::vector<double> breaks = {lo, hi};
  for (double t : t_a)
    if (t > lo && t < hi) breaks.push_back(t);
  for (double t : t_b)
    if (t > lo && t < hi) breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    const double a = breaks[i];
    const double b = i + 1 < breaks.size() ? breaks[i + 1] : a;
    // On [a, b] both move linearly, so the difference does too: minimise |d0 + s (d1 - d0)|.
    const Eigen::Vector2d d0 = positionAt(t_a, p_a, a) - positionAt(t_b, p_b, a);
    const Eigen::Vector2d d1 = positionAt(t_a, p_a, b) - positionAt(t_b, p_b, b);
    const Eigen::Vector2d e = d1 - d0;
    const double ee = e.squaredNorm();
    const double s = ee > 0.0 ? std::clamp(-d0.dot(e) / ee, 0.0, 1.0) : 0.0;
    const double d = (d0 + s * e).norm();
    if (d < out.distance_m) {
      out.distance_m = d;
      out.t_s = a + s * (b - a);
    }
  }
  return out;
}

}  // namespace covnav::navigation
