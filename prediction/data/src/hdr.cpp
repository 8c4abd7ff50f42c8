// The highest-density-region level of a point under a Gaussian mixture (hdr.h has the method).
#include "covnav/prediction/hdr.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <vector>

#include "covnav/core/error.h"

namespace covnav::prediction {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence).
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) : x(n), w(n) {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

const GaussLegendre& gaussLegendre(int n) {
  static thread_local std::deque<std::pair<int, GaussLegendre>> cache;  // stable references
  for (const auto& [k, g] : cache) {
    if (k == n) return g;
  }
  cache.emplace_back(n, GaussLegendre(n));
  return cache.back().second;
}

struct Component {
  double w = 0.0;  ///< weight
  double a = 0.0;  ///< w / (2 pi sqrt det Sigma): the weighted density at the mean
  Eigen::Vector2d mu;
  Eigen::Matrix2d prec;  ///< Sigma^-1
  Eigen::Matrix2d chol;  ///< L with L L' = Sigma
};

std::vector<Component> componentsOf(const core::GaussianMixture2& mix) {
  std::vector<Component> out;
  out.reserve(mix.size());
  for (const auto& c : mix.components()) {
    Component k;
    k.w = c.weight;
    k.mu = c.gaussian.mean();
    k.prec = c.gaussian.cov().inverse();
    k.chol = c.gaussian.cov().llt().matrixL();
    k.a = c.weight / (kTwoPi * c.gaussian.sqrtDet());
    out.push_back(k);
  }
  return out;
}

double density(const std::vector<Component>& comps, const Eigen::Vector2d& x) {
  double s = 0.0;
  for (const auto& c : comps) {
    const Eigen::Vector2d d = x - c.mu;
    s += c.a * std::exp(-0.5 * d.dot(c.prec * d));
  }
  return s;
}

bool sameMeans(const std::vector<Component>& comps) {
  const Eigen::Vector2d& m0 = comps.front().mu;
  const double tol = 1e-12 * (1.0 + m0.norm());
  return std::all_of(comps.begin(), comps.end(),
                     [&](const Component& c) { return (c.mu - m0).norm() <= tol; });
}

/// Concentric components: the density decreases along every ray from the common mean, so the
/// region {p > t} is star-shaped; per angle, rho*^2 solves log p = log t (Newton on a convex
/// decreasing function of rho^2, from the left), and the radial mass is closed-form.
double concentricLevel(const std::vector<Component>& comps, double t, int angles) {
  const double log_t = std::log(t);
  double peak = 0.0;
  for (const auto& c : comps) peak += c.a;
  if (t >= peak) return 0.0;
  const int n = std::max(8, angles / 2);  // theta and theta + pi give the same integrand
  double sum = 0.0;
  std::array<double, 16> q_small;
  std::vector<double> q_big;
  double* q = q_small.data();
  if (comps.size() > q_small.size()) {
    q_big.resize(comps.size());
    q = q_big.data();
  }
  for (int i = 0; i < n; ++i) {
    const double th = 3.14159265358979323846 * (i + 0.5) / n;
    const Eigen::Vector2d e(std::cos(th), std::sin(th));
    for (std::size_t j = 0; j < comps.size(); ++j) q[j] = e.dot(comps[j].prec * e);
    double r2 = 0.0;
    for (int it = 0; it < 60; ++it) {
      double f = 0.0, df = 0.0;  // sum a exp(-r2 q / 2) and its derivative in r2
      for (std::size_t j = 0; j < comps.size(); ++j) {
        const double v = comps[j].a * std::exp(-0.5 * r2 * q[j]);
        f += v;
        df -= 0.5 * q[j] * v;
      }
      const double h = std::log(f) - log_t;  // decreasing, convex in r2
      const double step = -h / (df / f);
      r2 += step;
      if (!(std::abs(step) > 1e-14 * (1.0 + r2))) break;
    }
    double mass = 0.0;
    for (std::size_t j = 0; j < comps.size(); ++j) {
      mass += comps[j].a * -std::expm1(-0.5 * r2 * q[j]) / q[j];
    }
    sum += mass;
  }
  return std::clamp(sum * kTwoPi / n, 0.0, 1.0);
}

/// The chord of the support ellipse {w_i N_i > t / K} along the ray z = rho e of component j's
/// whitened frame, as [lo, hi] with lo >= 0; false when the ray misses it.
struct Ellipse {
  Eigen::Matrix2d b;  ///< L_j' P_i L_j
  Eigen::Vector2d c;  ///< L_j^-1 (mu_i - mu_j)
  double r2 = 0.0;    ///< squared radius in component i's Mahalanobis distance
};

bool chord(const Ellipse& el, const Eigen::Vector2d& e, double& lo, double& hi) {
  const Eigen::Vector2d be = el.b * e;
  const double aa = e.dot(be), bb = el.c.dot(be), cc = el.c.dot(el.b * el.c) - el.r2;
  const double disc = bb * bb - aa * cc;
  if (disc <= 0.0) return false;
  const double s = std::sqrt(disc);
  lo = (bb - s) / aa;
  hi = (bb + s) / aa;
  if (hi <= 0.0) return false;
  lo = std::max(lo, 0.0);
  return true;
}

/// Directions (angles in [0, 2 pi)) of the rays from the origin tangent to the ellipse.
void tangentAngles(const Ellipse& el, std::vector<double>& out) {
  const double gamma = el.c.dot(el.b * el.c) - el.r2;
  if (gamma <= 0.0) return;  // the origin is inside: every ray meets it
  const Eigen::Vector2d bc = el.b * el.c;
  const Eigen::Matrix2d m = bc * bc.transpose() - gamma * el.b;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
  const double l1 = es.eigenvalues()(0), l2 = es.eigenvalues()(1);
  if (!(l1 < 0.0 && l2 > 0.0)) return;
  const double r = std::sqrt(-l1 / l2);
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector2d d = es.eigenvectors().col(0) + sign * r * es.eigenvectors().col(1);
    double a = std::atan2(d.y(), d.x());
    for (int k = 0; k < 2; ++k) {
      if (a < 0.0) a += kTwoPi;
      out.push_back(std::fmod(a, kTwoPi));
      a += 3.14159265358979323846;
    }
  }
}

/// Per-thread scratch buffers of rayMass (no allocation per ray).
std::vector<double>& scratch() {
  static thread_local std::vector<double> v;
  return v;
}

struct RayPoint {
  double r, f;
};
std::vector<RayPoint>& rayPoints() {
  static thread_local std::vector<RayPoint> v;
  return v;
}

/// One component's quadratic along a ray of component j's whitened frame: its Mahalanobis
/// square at z = rho e is a rho^2 - 2 b rho + c.
struct RayTerm {
  double weight, a, b, c;
};

/// The terms of one ray's density p(rho) = sum_i weight_i exp(-(a_i rho^2 - 2 b_i rho + c_i) / 2).
struct RayProfile {
  const RayTerm* terms;
  std::size_t K;

  /// p and its derivative dp / drho at r.
  void eval(double r, double& f, double& df) const {
    f = 0.0;
    df = 0.0;
    for (std::size_t i = 0; i < K; ++i) {
      const double v = terms[i].weight *
                       std::exp(-0.5 * (terms[i].a * r * r - 2.0 * terms[i].b * r + terms[i].c));
      f += v;
      df += v * (terms[i].b - terms[i].a * r);
    }
  }
};

/// The sorted cut points of [0, rho_max] (each bump's peak +- 0.5, 1, 2, 3 widths), cuts closer
/// than merge_widths of the narrowest bump merged; in the thread's scratch buffer.
std::vector<double>& rayCuts(const RayProfile& ray, double log_t, double rho_max,
                             double merge_widths) {
  const RayTerm* terms = ray.terms;
  constexpr double kOffsets[] = {-3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0};
  std::vector<double>& cuts = scratch();
  cuts.clear();
  cuts.push_back(0.0);
  cuts.push_back(rho_max);
  const double negligible = 1e-9 * std::exp(log_t);
  double min_width = rho_max;
  for (std::size_t i = 0; i < ray.K; ++i) {
    const double peak = terms[i].b / terms[i].a, width = 1.0 / std::sqrt(terms[i].a);
    if (peak + 3.0 * width <= 0.0 || peak - 3.0 * width >= rho_max) continue;
    // A bump that never reaches 1e-9 t along the ray cannot turn p near t.
    const double top =
        terms[i].weight * std::exp(-0.5 * (terms[i].c - terms[i].b * terms[i].b / terms[i].a));
    if (top < negligible) continue;
    min_width = std::min(min_width, width);
    for (double k : kOffsets) {
      const double r = peak + k * width;
      if (r > 0.0 && r < rho_max) cuts.push_back(r);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  // Overlapping bumps (a many-component mixture whose components share most of their support)
  // put their cuts close together: a cut closer than merge_widths of the narrowest bump to the
  // last one kept adds nothing (p cannot turn twice in so short a stretch), so it is dropped.
  if (merge_widths > 0.0 && cuts.size() > 2) {
    const double gap = merge_widths * min_width;
    std::size_t kept_n = 1;
    for (std::size_t k = 1; k + 1 < cuts.size(); ++k) {
      if (cuts[k] - cuts[kept_n - 1] >= gap) cuts[kept_n++] = cuts[k];
    }
    cuts[kept_n++] = cuts.back();  // rho_max stays
    cuts.resize(kept_n);
  }
  return cuts;
}

/// The extremum of p in (a, b), where p' changes sign (da, db): the root of p' by the Illinois
/// variant of regula falsi (a bracket that always holds the root, superlinear; bisection took 30
/// evaluations).
RayPoint rayExtremum(const RayProfile& ray, double a, double b, double da, double db) {
  double lo = a, hi = b, dlo = da, dhi = db, m = 0.5 * (a + b), fm = 0.0, dm = 0.0;
  int side = 0;
  for (int it = 0; it < 60; ++it) {
    double next = (lo * dhi - hi * dlo) / (dhi - dlo);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = it > 0 && std::abs(next - m) <= 1e-11 * (1.0 + next);
    m = next;
    ray.eval(m, fm, dm);
    if (done || dm == 0.0 || hi - lo <= 1e-10 * (1.0 + hi)) break;
    if ((dm > 0.0) == (dlo > 0.0)) {
      lo = m;
      dlo = dm;
      if (side == -1) dhi *= 0.5;
      side = -1;
    } else {
      hi = m;
      dhi = dm;
      if (side == 1) dlo *= 0.5;
      side = 1;
    }
  }
  return {m, fm};
}

/// Monotone pieces: the cut points plus every extremum between two of them, with p at each; in
/// the thread's scratch buffer.
std::vector<RayPoint>& monotonePieces(const RayProfile& ray, const std::vector<double>& cuts) {
  std::vector<RayPoint>& pts = rayPoints();
  pts.clear();
  double fa, da;
  ray.eval(cuts[0], fa, da);
  pts.push_back({cuts[0], fa});
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    const double a = cuts[k - 1], b = cuts[k];
    if (!(b > a)) continue;
    double fb, db;
    ray.eval(b, fb, db);
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      pts.push_back(rayExtremum(ray, a, b, da, db));
    }
    pts.push_back({b, fb});
    da = db;
  }
  return pts;
}

/// The crossing of log p = log_t in the monotone piece (lo, hi), by bracketed Newton on log p;
/// above_lo says whether p > t at lo.
double rayCrossing(const RayProfile& ray, double log_t, double lo, double hi, bool above_lo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    double f, df;
    ray.eval(x, f, df);
    const double g = std::log(f) - log_t;
    ((g > 0.0) == above_lo ? lo : hi) = x;
    const double step = (f > 0.0 && df != 0.0) ? g / (df / f) : 0.0;
    double next = x - step;
    if (!(next > lo && next < hi) || step == 0.0) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - x) < 1e-12 * (1.0 + x) || hi - lo < 1e-12 * (1.0 + hi);
    x = next;
    if (done) break;
  }
  return x;
}

/// The mass under N(0, I) (radial law rho exp(-rho^2 / 2)) of {rho >= 0 : p(rho) > t} along one
/// ray, p(rho) = sum_i weight_i exp(-(a_i rho^2 - 2 b_i rho + c_i) / 2), a sum of 1-D Gaussian
/// bumps of widths 1 / sqrt(a_i). The derivative is sampled at 0, rho_max and each bump's peak
/// +- 0.5, 1, 2, 3 widths (where bumps interact, so where p can turn), cuts closer than
/// merge_widths of the narrowest bump merged; every sign change of the derivative between cuts is
/// an extremum found by regula falsi (Illinois), so the pieces between are monotone and hold at
/// most one crossing each, found by bracketed Newton on log p.
double rayMass(const RayTerm* terms, std::size_t K, double log_t, double rho_max,
               double merge_widths) {
  const RayProfile ray{terms, K};
  const std::vector<double>& cuts = rayCuts(ray, log_t, rho_max, merge_widths);
  const std::vector<RayPoint>& pts = monotonePieces(ray, cuts);
  const double t = std::exp(log_t);
  double mass = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double a = pts[k - 1].r, b = pts[k].r;
    const bool ia = pts[k - 1].f > t, ib = pts[k].f > t;
    if (!ia && !ib) continue;
    double lo = a, hi = b;
    if (ia != ib) {
      const double r = rayCrossing(ray, log_t, a, b, ia);
      (ia ? hi : lo) = r;
    }
    mass += std::exp(-0.5 * lo * lo) - std::exp(-0.5 * hi * hi);
  }
  return mass;
}

double generalLevel(const std::vector<Component>& comps, double t, const HdrOptions& o) {
  const std::size_t K = comps.size();
  const double log_t = std::log(t);
  double total = 0.0;
  std::vector<Ellipse> ellipses;
  std::vector<Eigen::Matrix2d> m(K);
  std::vector<Eigen::Vector2d> c(K);
  std::vector<double> breaks;
  std::vector<RayTerm> terms(K);
  for (const auto& cj : comps) {
    // Component j adds w_j P_j(region) <= w_j: below 1e-9 it is skipped (all of them together
    // move u by less than K * 1e-9).
    if (cj.w < 1e-9) continue;
    const Eigen::Matrix2d linv = cj.chol.inverse();
    ellipses.clear();
    for (std::size_t i = 0; i < K; ++i) {
      const auto& ci = comps[i];
      m[i] = cj.chol.transpose() * ci.prec * cj.chol;
      c[i] = linv * (ci.mu - cj.mu);
      const double r2 = 2.0 * std::log(static_cast<double>(K) * ci.a / t);
      if (r2 > 0.0) ellipses.push_back({m[i], c[i], r2});
    }
    if (ellipses.empty()) continue;
    breaks.clear();
    const int pieces = std::max(1, o.angle_pieces);
    for (int p = 0; p <= pieces; ++p) breaks.push_back(kTwoPi * p / pieces);
    for (const auto& el : ellipses) tangentAngles(el, breaks);
    std::sort(breaks.begin(), breaks.end());
    double pj = 0.0;
    const double base = kTwoPi / pieces;
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      const double a0 = breaks[b], a1 = breaks[b + 1];
      if (a1 - a0 < 1e-12) continue;
      const double half = 0.5 * (a1 - a0), mid = 0.5 * (a0 + a1);
      // A piece narrower than a base piece gets proportionally fewer nodes (at least
      // min_piece_nodes): the tangent breaks of many overlapping components cut the circle into
      // many small pieces, on each of which the integrand is smooth.
      int nodes = std::max(1, o.angle_nodes);
      if (o.min_piece_nodes > 0) {
        const int scaled = static_cast<int>(std::ceil(nodes * (a1 - a0) / base - 1e-9));
        nodes = std::clamp(scaled, std::min(o.min_piece_nodes, nodes), nodes);
      }
      const GaussLegendre& gl = gaussLegendre(nodes);
      for (std::size_t g = 0; g < gl.x.size(); ++g) {
        const double th = mid + half * gl.x[g];
        const Eigen::Vector2d e(std::cos(th), std::sin(th));
        double rho_max = 0.0;
        for (const auto& el : ellipses) {
          double lo, hi;
          if (chord(el, e, lo, hi)) rho_max = std::max(rho_max, hi);
        }
        if (!(rho_max > 0.0)) continue;
        for (std::size_t i = 0; i < K; ++i) {
          const Eigen::Vector2d me = m[i] * e;
          terms[i] = {comps[i].a, e.dot(me), c[i].dot(me), c[i].dot(m[i] * c[i])};
        }
        pj += gl.w[g] * half * rayMass(terms.data(), K, log_t, rho_max, o.merge_cut_widths);
      }
    }
    total += cj.w * pj / kTwoPi;
  }
  return std::clamp(total, 0.0, 1.0);
}

double level(const core::GaussianMixture2& mixture, const Eigen::Vector2d& p,
             const HdrOptions& options, bool force_general) {
  if (!p.allFinite()) throw Error("hdrLevel: the point is not finite");
  const auto& cs = mixture.components();
  if (cs.size() == 1 && !force_general) {
    return -std::expm1(-0.5 * cs.front().gaussian.mahalanobisSq(p));
  }
  const auto comps = componentsOf(mixture);
  const double t = density(comps, p);
  if (!(t > 0.0)) return 1.0;  // farther out than double precision resolves
  if (!force_general && sameMeans(comps)) {
    // Proportional covariances: the density is a function of one Mahalanobis distance.
    const Eigen::Matrix2d& s0 = cs.front().gaussian.cov();
    bool proportional = true;
    std::vector<double> scale(cs.size());
    for (std::size_t j = 0; j < cs.size() && proportional; ++j) {
      const Eigen::Matrix2d& sj = cs[j].gaussian.cov();
      scale[j] = sj.trace() / s0.trace();
      proportional = (sj - scale[j] * s0).norm() <= 1e-10 * sj.norm();
    }
    if (proportional) {
      const double d2 = cs.front().gaussian.mahalanobisSq(p);
      double u = 0.0;
      for (std::size_t j = 0; j < cs.size(); ++j) {
        u += cs[j].weight * -std::expm1(-0.5 * d2 / scale[j]);
      }
      return std::clamp(u, 0.0, 1.0);
    }
    return concentricLevel(comps, t, options.concentric_angles);
  }
  return generalLevel(comps, t, options);
}

}  // namespace

double hdrLevel(const core::GaussianMixture2& mixture, const Eigen::Vector2d& p_world,
                const HdrOptions& options) {
  return level(mixture, p_world, options, false);
}

double hdrLevelGeneral(const core::GaussianMixture2& mixture, const Eigen::Vector2d& p_world,
                       const HdrOptions& options) {
  return level(mixture, p_world, options, true);
}

}  // namespace covnav::prediction
