#include "covnav/planner/crowd_risk.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/normal_tail.h"
#include "covnav/collision/shared_draw.h"
#include "covnav/core/error.h"

namespace covnav::planner {

namespace {
// Chain terms whose screening bound is below this use the bound (cheap) instead of the chain's
// quadrature: at most 1e-6 per agent and interval more than the chain would give.
constexpr double kChainFloor = 1e-6;
// The chain quadrature's absolute tolerance floor (its error estimate is added to each term).
constexpr double kChainTolerance = 1e-7;
// The chain quadrature's tolerance relative to the term itself (until session 14: 1e-3 of the
// term's screening bound, often many times the term).
constexpr double kChainRelativeTolerance = 1e-2;
std::atomic<std::uint64_t> next_instance_id{1};

// Whether the disc of `radius` about p meets the ellipse {x : (x - mu)' S^-1 (x - mu) <= c2}
// (S = [sxx sxy; sxy syy] positive definite; a degenerate S is treated as its mean point
// inflated by the larger axis). The distance from p to the ellipse is found in its principal
// frame by bisection on the Lagrange multiplier of the nearest point (monotone, 80 halvings:
// far below a micrometre).
bool discMeetsEllipse(double mx, double my, double sxx, double sxy, double syy, double c2,
                      const Eigen::Vector2d& p, double radius) {
  const double dx = p.x() - mx, dy = p.y() - my;
  const double d = std::hypot(dx, dy);
  if (d <= radius) return true;
  const double half_tr = 0.5 * (sxx + syy);
  const double root = std::hypot(0.5 * (sxx - syy), sxy);
  const double l1 = half_tr + root, l2 = std::max(0.0, half_tr - root);
  const double a = std::sqrt(c2 * std::max(0.0, l1)), b = std::sqrt(c2 * l2);
  if (d - a > radius) return false;  // beyond the major axis
  // Principal direction of l1.
  double ex = 1.0, ey = 0.0;
  if (root > 0.0) {
    ex = l1 - syy;
    ey = sxy;
    if (std::abs(ex) + std::abs(ey) == 0.0) {
      ex = sxy;
      ey = l1 - sxx;
    }
    const double n = std::hypot(ex, ey);
    ex /= n;
    ey /= n;
  }
  const double u = std::abs(ex * dx + ey * dy), v = std::abs(-ey * dx + ex * dy);
  if (!(b > 0.0)) {
    // A segment of half-length a along the major axis.
    return std::hypot(std::max(0.0, u - a), v) <= radius;
  }
  if ((u / a) * (u / a) + (v / b) * (v / b) <= 1.0) return true;  // p inside the set
  const double a2 = a * a, b2 = b * b;
  double lo = 0.0, hi = std::sqrt(a2 * u * u + b2 * v * v);
  for (int i = 0; i < 80; ++i) {
    const double t = 0.5 * (lo + hi);
    const double fu = a * u / (t + a2), fv = b * v / (t + b2);
    (fu * fu + fv * fv > 1.0 ? lo : hi) = t;
  }
  const double t = 0.5 * (lo + hi);
  const double x = a2 * u / (t + a2), y = b2 * v / (t + b2);
  return std::hypot(u - x, v - y) <= radius;
}
}  // namespace

RobotInterval chordInterval(double t1_s, double t2_s, const Eigen::Vector2d& p1_m,
                            const Eigen::Vector2d& p2_m, double slack_m) {
  RobotInterval iv;
  iv.t1_s = t1_s;
  iv.t2_s = t2_s;
  iv.p1_m = p1_m;
  iv.p2_m = p2_m;
  iv.p_mid_m = 0.5 * (p1_m + p2_m);
  iv.slack_m = std::max(0.0, slack_m);
  iv.travel_m = 0.5 * (p2_m - p1_m).norm() + iv.slack_m;
  return iv;
}

namespace {
// The number after `prefix` in spec ("margin:0.3" -> 0.3), NaN when the rest is not one whole
// number.
double numberAfter(const std::string& spec, const std::string& prefix) {
  const std::string number = spec.substr(prefix.size());
  std::size_t used = 0;
  double x = std::numeric_limits<double>::quiet_NaN();
  try {
    x = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  return used == number.size() && !number.empty() ? x : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

void CrowdRiskOptions::parseModel(const std::string& spec) {
  if (spec == "chance") {
    kind = RiskModelKind::kChance;
    return;
  }
  if (spec.rfind("margin:", 0) == 0) {
    const double m = numberAfter(spec, "margin:");
    if (!(m >= 0.0 && m <= 100.0))
      throw Error("risk model '" + spec.substr(0, 40) +
                  "': the margin must be a number of metres in [0, 100] (e.g. margin:0.3)");
    kind = RiskModelKind::kMargin;
    margin_m = m;
    return;
  }
  if (spec.rfind("set:", 0) == 0) {
    const double a = numberAfter(spec, "set:");
    if (!(a > 0.0 && a < 1.0))
      throw Error("risk model '" + spec.substr(0, 40) +
                  "': the set's miscoverage must be a number in (0, 1) (e.g. set:0.0111)");
    kind = RiskModelKind::kSet;
    set_alpha = a;
    temporal = TemporalModel::kAny;  // the set model combines instants by Boole's bound only
    return;
  }
  throw Error("unknown risk model '" + spec.substr(0, 40) + "' (known: chance, margin:M, set:A)");
}

void CrowdRiskOptions::parseTemporal(const std::string& spec) {
  if (spec == "any") {
    temporal = TemporalModel::kAny;
  } else if (spec == "shared-draw") {
    temporal = TemporalModel::kSharedDraw;
  } else {
    throw Error("unknown temporal risk model '" + spec.substr(0, 40) +
                "' (known: any, shared-draw)");
  }
}

CrowdRiskOptions plannerRiskDefaults() {
  CrowdRiskOptions o;
  o.temporal = TemporalModel::kSharedDraw;
  return o;
}

std::string CrowdRiskOptions::temporalName() const {
  return temporal == TemporalModel::kAny ? "any" : "shared-draw";
}

std::string CrowdRiskOptions::modelName() const {
  if (kind == RiskModelKind::kChance) return "chance";
  std::ostringstream os;
  if (kind == RiskModelKind::kSet)
    os << "set:" << set_alpha;
  else
    os << "margin:" << margin_m;
  return os.str();
}

std::string CrowdRiskOptions::validate() const {
  std::ostringstream os;
  if (!(robot_radius_m >= 0.0) || !std::isfinite(robot_radius_m))
    os << "robot radius must be finite and >= 0, got " << robot_radius_m;
  else if (!(pedestrian_radius_m >= 0.0) || !(pedestrian_radius_m <= kMaxPedestrianRadiusM))
    os << "pedestrian radius must be in [0, " << kMaxPedestrianRadiusM << "] m, got "
       << pedestrian_radius_m;
  else if (!(max_pedestrian_speed_mps >= 0.0) ||
           !(max_pedestrian_speed_mps <= kMaxPedestrianSpeedMps))
    os << "max pedestrian speed must be in [0, " << kMaxPedestrianSpeedMps << "] m/s, got "
       << max_pedestrian_speed_mps;
  else if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    os << "margin must be finite and >= 0, got " << margin_m;
  else if (!(set_alpha > 0.0 && set_alpha < 1.0))
    os << "set miscoverage must be in (0, 1), got " << set_alpha;
  else if (kind == RiskModelKind::kSet && temporal != TemporalModel::kAny)
    os << "the set model combines instants by Boole's bound: temporal model 'any' only";
  else if (!(screen_probability >= 0.0) || !(screen_probability < 1e-3))
    os << "screen probability must be in [0, 1e-3), got " << screen_probability;
  return os.str();
}

CrowdRisk::CrowdRisk(const std::vector<core::PredictedTrajectory>& predictions,
                     const CrowdRiskOptions& options)
    : options_(options),
      id_(next_instance_id.fetch_add(1)),
      horizon_start_s_(-std::numeric_limits<double>::infinity()),
      horizon_end_s_(std::numeric_limits<double>::infinity()) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("CrowdRisk: " + problem);
  agents_.reserve(predictions.size());
  for (const auto& p : predictions) {
    if (p.steps.empty()) {
      throw Error("CrowdRisk: agent " + std::to_string(p.agent_id) + " has an empty prediction");
    }
    if (!(p.dt_s > 0.0) || !std::isfinite(p.dt_s) || !std::isfinite(p.t0_s)) {
      std::ostringstream os;
      os << "CrowdRisk: agent " << p.agent_id << " has t0 " << p.t0_s << " s and dt " << p.dt_s
         << " s (need finite values and dt > 0)";
      throw Error(os.str());
    }
    Agent a;
    a.id = p.agent_id;
    a.t0 = p.t0_s;
    a.dt = p.dt_s;
    for (const auto& m : p.steps) {
      std::vector<Component> comps;
      for (const auto& c : m.components()) {
        const auto& g = c.gaussian;
        comps.push_back(
            {c.weight, g.mean().x(), g.mean().y(), g.cov()(0, 0), g.cov()(0, 1), g.cov()(1, 1)});
      }
      a.steps.push_back(std::move(comps));
    }
    horizon_start_s_ = std::max(horizon_start_s_, a.t0);
    horizon_end_s_ = std::min(horizon_end_s_, p.timeOf(p.steps.size() - 1));
    agents_.push_back(std::move(a));
  }
}

void CrowdRisk::componentsAt(const Agent& a, double t, std::vector<Component>* out) const {
  out->clear();
  const std::size_t n = a.steps.size();
  const double t_first = a.t0 + a.dt, t_last = a.t0 + static_cast<double>(n) * a.dt;
  t = std::clamp(t, a.t0, t_last);
  if (t <= t_first) {
    const auto& first = a.steps.front();
    if (n < 2 || first.size() != a.steps[1].size() || t >= t_first) {
      *out = first;
      return;
    }
    const double back = (t_first - t) / a.dt;
    for (std::size_t i = 0; i < first.size(); ++i) {
      Component c = first[i];
      c.mx -= back * (a.steps[1][i].mx - first[i].mx);
      c.my -= back * (a.steps[1][i].my - first[i].my);
      out->push_back(c);
    }
    return;
  }
  const double u = std::min((t - t_first) / a.dt, static_cast<double>(n - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(u), n - 1);
  if (k + 1 >= n) {
    *out = a.steps.back();
    return;
  }
  const double f = u - static_cast<double>(k);
  const auto& m0 = a.steps[k];
  const auto& m1 = a.steps[k + 1];
  if (f <= 0.0) {
    *out = m0;
    return;
  }
  if (m0.size() != m1.size()) {
    *out = f < 0.5 ? m0 : m1;
    return;
  }
  const double g = 1.0 - f;
  for (std::size_t i = 0; i < m0.size(); ++i) {
    const Component& c0 = m0[i];
    const Component& c1 = m1[i];
    out->push_back({g * c0.w + f * c1.w, g * c0.mx + f * c1.mx, g * c0.my + f * c1.my,
                    g * c0.sxx + f * c1.sxx, g * c0.sxy + f * c1.sxy, g * c0.syy + f * c1.syy});
  }
}

double CrowdRisk::componentDiscRisk(const Component& c, const Eigen::Vector2d& p,
                                    double radius) const {
  const double dx = p.x() - c.mx, dy = p.y() - c.my;
  const double d2 = dx * dx + dy * dy;
  if (options_.kind == RiskModelKind::kMargin) {
    // Deterministic: certain collision inside the inflated disc around the mean, none outside.
    const double r = radius + options_.margin_m;
    return d2 <= r * r ? 1.0 : 0.0;
  }
  if (options_.kind == RiskModelKind::kSet) {
    // A constraint: meeting the set is as bad as a certain collision.
    return discMeetsEllipse(c.mx, c.my, c.sxx, c.sxy, c.syy, -2.0 * std::log(options_.set_alpha), p,
                            radius)
               ? 1.0
               : 0.0;
  }
  const double bound = screenBound(c, p, radius);
  if (bound < options_.screen_probability) return bound;
  Eigen::Matrix2d cov;
  cov << c.sxx, c.sxy, c.sxy, c.syy;
  return collision::discProbability(core::Gaussian2({c.mx, c.my}, cov), p, radius);
}

double CrowdRisk::discRisk(const std::vector<Component>& comps, const Eigen::Vector2d& p,
                           double radius) const {
  if (options_.kind == RiskModelKind::kSet) {
    // The union of the components' sets.
    for (const auto& c : comps)
      if (componentDiscRisk(c, p, radius) > 0.0) return 1.0;
    return 0.0;
  }
  double total = 0.0, weight_sum = 0.0;
  for (const auto& c : comps) weight_sum += c.w;
  for (const auto& c : comps) total += c.w / weight_sum * componentDiscRisk(c, p, radius);
  return total;
}

double CrowdRisk::screenBound(const Component& c, const Eigen::Vector2d& p, double radius) {
  const double dx = p.x() - c.mx, dy = p.y() - c.my;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > radius)) return 1.0;
  // Half-plane bound: the disc lies in {x : n.(x - p) >= -R}, n = (p - mu) / d.
  const double nx = dx / d, ny = dy / d;
  const double s2 = c.sxx * nx * nx + 2.0 * c.sxy * nx * ny + c.syy * ny * ny;
  return collision::normalUpperTail((d - radius) / std::sqrt(s2));
}

double CrowdRisk::intervalRisk(double t1_s, double t2_s, const Eigen::Vector2d& p_mid,
                               double robot_travel_m) const {
  const double tm = 0.5 * (t1_s + t2_s);
  thread_local std::vector<Component> comps;
  if (options_.kind == RiskModelKind::kSet) {
    // The set is calibrated at the grid instants only: check the one nearest the midpoint, the
    // pedestrian's reach inflated to the interval's farther end from it.
    for (const auto& a : agents_) {
      const double tk = a.t0 + setStep(a, tm) * a.dt;
      const double reach = std::max(std::abs(t1_s - tk), std::abs(t2_s - tk));
      const double r = options_.robot_radius_m + options_.pedestrian_radius_m +
                       std::max(0.0, robot_travel_m) + options_.max_pedestrian_speed_mps * reach;
      componentsAt(a, tk, &comps);
      if (discRisk(comps, p_mid, r) > 0.0) return 1.0;
    }
    return 0.0;
  }
  const double radius = options_.robot_radius_m + options_.pedestrian_radius_m +
                        std::max(0.0, robot_travel_m) +
                        options_.max_pedestrian_speed_mps * 0.5 * std::abs(t2_s - t1_s);
  double total = 0.0;
  for (const auto& a : agents_) {
    componentsAt(a, tm, &comps);
    total += discRisk(comps, p_mid, radius);
    if (total >= 1.0) return 1.0;
  }
  return std::min(total, 1.0);
}

namespace {

struct Chol {
  double l00, l10, l11;
  bool ok;
};

Chol cholesky(double sxx, double sxy, double syy) {
  Chol c{0.0, 0.0, 0.0, false};
  if (!(sxx > 0.0)) return c;
  c.l00 = std::sqrt(sxx);
  c.l10 = sxy / c.l00;
  const double r = syy - c.l10 * c.l10;
  if (!(r > 0.0)) return c;
  c.l11 = std::sqrt(r);
  c.ok = true;
  return c;
}

// Spectral norm of (L_t - L_m) L_m^-1 for lower-triangular factors.
double relativeChange(const Chol& t, const Chol& m) {
  // L_m^-1 = [1/a, 0; -b/(a c), 1/c] for L_m = [a, 0; b, c].
  const double i00 = 1.0 / m.l00, i10 = -m.l10 / (m.l00 * m.l11), i11 = 1.0 / m.l11;
  const double d00 = t.l00 - m.l00, d10 = t.l10 - m.l10, d11 = t.l11 - m.l11;
  // D = [d00, 0; d10, d11] * [i00, 0; i10, i11]
  const double a = d00 * i00, b = 0.0, c = d10 * i00 + d11 * i10, d = d11 * i11;
  const double fro2 = a * a + b * b + c * c + d * d, det = a * d - b * c;
  return std::sqrt(0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4.0 * det * det))));
}

}  // namespace

double CrowdRisk::scaleOf(const Component& ref, const Component& x, const Component& ref_y,
                          const Component& y, const Component& ref_z, const Component& z) {
  if (!(ref.sxx > 0.0)) return -1.0;
  const double c = x.sxx / ref.sxx;
  const auto times = [c](const Component& r, const Component& v) {
    const double tol = 1e-12 * (std::abs(v.sxx) + std::abs(v.syy));
    return std::abs(v.sxx - c * r.sxx) <= tol && std::abs(v.syy - c * r.syy) <= tol &&
           std::abs(v.sxy - c * r.sxy) <= tol;
  };
  return c > 0.0 && times(ref, x) && times(ref_y, y) && times(ref_z, z) ? c : -1.0;
}

void CrowdRisk::modelEvents(const Agent& a, double t1, double t2, const Eigen::Vector2d& p1,
                            const Eigen::Vector2d& p2, double slack,
                            std::vector<ModelEvent>* out) const {
  thread_local std::vector<Component> c1, c2, cm;
  const double tm = 0.5 * (t1 + t2);
  componentsAt(a, t1, &c1);
  componentsAt(a, t2, &c2);
  componentsAt(a, tm, &cm);
  out->clear();
  const double r0 = options_.robot_radius_m + options_.pedestrian_radius_m;
  // A grid time strictly inside the interval, where the mean's linear pieces meet.
  double t_kink = -1.0;
  const double k = std::ceil((t1 - a.t0) / a.dt + 1e-9);
  if (k >= 0.0 && a.t0 + k * a.dt < t2 - 1e-9 && k <= static_cast<double>(a.steps.size()))
    t_kink = a.t0 + k * a.dt;
  thread_local std::vector<Component> ck;
  if (t_kink >= 0.0) componentsAt(a, t_kink, &ck);
  const bool same =
      c1.size() == cm.size() && c2.size() == cm.size() && (t_kink < 0.0 || ck.size() == cm.size());
  double kappa_first = 1.0;
  for (std::size_t i = 0; i < cm.size(); ++i) {
    const Component& m = cm[i];
    const Component& a1 = same ? c1[i] : m;
    const Component& a2 = same ? c2[i] : m;
    const Eigen::Vector2d mu1(a1.mx, a1.my), mu2(a2.mx, a2.my), mum(m.mx, m.my);
    const Eigen::Vector2d q1 = p1 - mu1, q2 = p2 - mu2;
    double h = std::max(0.0, slack);
    if (same && t_kink >= 0.0) {
      const double f = (t_kink - t1) / (t2 - t1);
      h += (Eigen::Vector2d(ck[i].mx, ck[i].my) - (mu1 + f * (mu2 - mu1))).norm();
    }
    // Relative change of the covariance factor over the interval. It does not change with the
    // covariance's scale: a component whose three covariances are the first one's times one
    // factor (a Gaussian scale mixture's members) takes the first one's value.
    double kappa = 1.0;
    if (i > 0 && same && scaleOf(cm[0], m, c1[0], a1, c2[0], a2) > 0.0) {
      kappa = kappa_first;
    } else {
      const Chol lm = cholesky(m.sxx, m.sxy, m.syy);
      if (lm.ok && same) {
        const Chol l1 = cholesky(a1.sxx, a1.sxy, a1.syy), l2 = cholesky(a2.sxx, a2.sxy, a2.syy);
        if (l1.ok && l2.ok) kappa = std::max(relativeChange(l1, lm), relativeChange(l2, lm));
      }
    }
    if (i == 0) kappa_first = kappa;
    if (kappa < 0.5) {
      // x(tm) within R + h + kappa |x(tm) - mu(tm)| of the relative chord, moved to mu(tm).
      const double q_far = std::max(q1.norm(), q2.norm());
      const double radius = r0 + h + kappa * (q_far + r0 + h) / (1.0 - kappa);
      out->push_back({m, {mum + q1, mum + q2, radius}});
    } else {
      // The covariance changes too fast within the interval for the model's event: the
      // any-model inflation (pedestrian speed bound) about the robot's midpoint instead.
      const double radius = r0 + 0.5 * (p2 - p1).norm() + std::max(0.0, slack) +
                            options_.max_pedestrian_speed_mps * 0.5 * (t2 - t1);
      const Eigen::Vector2d c = 0.5 * (p1 + p2);
      out->push_back({m, {c, c, radius}});
    }
  }
}

double CrowdRisk::agentChainRisk(const std::vector<ModelEvent>& now, const ModelEvent* before,
                                 double weight_sum, double screen_probability) {
  // Screening: for each component the disc about its capsule's middle that holds the capsule,
  // by the half-plane bound (an upper bound on P(A_k), so also on P(A_k and not A_k-1)); below
  // kChainFloor the bound itself is used (the quadrature costs microseconds).
  thread_local std::vector<double> screen;
  thread_local std::vector<std::size_t> exact;
  screen.resize(now.size());
  exact.clear();
  double total = 0.0;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const ModelEvent& e = now[i];
    const Eigen::Vector2d mid = 0.5 * (e.capsule.a_m + e.capsule.b_m);
    const double hull = e.capsule.radius_m + 0.5 * (e.capsule.b_m - e.capsule.a_m).norm();
    screen[i] = screenBound(e.at_mid, mid, hull);
    if (screen[i] >= std::max(screen_probability, kChainFloor))
      exact.push_back(i);
    else
      total += e.at_mid.w / weight_sum * screen[i];
  }
  const collision::Capsule none{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), -1.0};
  const auto covOf = [](const Component& c) {
    Eigen::Matrix2d cov;
    cov << c.sxx, c.sxy, c.sxy, c.syy;
    return cov;
  };
  // The components left for the quadrature, taken in scale families: those that share the first
  // one's mean, capsule (and, chained, its previous mean and capsule) and whose covariances are
  // that one's times one scale at both ends (a Gaussian scale mixture) share one quadrature
  // (collision::sharedDrawDifferenceScaled); the others get their own. A family's term is the
  // lesser of its weighted screening bounds' sum and its chain value.
  thread_local std::vector<collision::ScaleComponent> members;
  thread_local std::vector<std::size_t> family, rest;
  while (!exact.empty()) {
    const std::size_t r = exact.front();
    const ModelEvent& er = now[r];
    const ModelEvent* br = before ? before + r : nullptr;
    family.assign(1, r);
    rest.clear();
    collision::Capsule a = er.capsule, b = br ? br->capsule : none;
    const auto close = [](double x, double y) {
      return std::abs(x - y) <= 1e-12 * (std::abs(x) + std::abs(y));
    };
    const auto proportional = [&](const Component& x, const Component& ref, double scale) {
      return close(x.sxx, scale * ref.sxx) && close(x.syy, scale * ref.syy) &&
             std::abs(x.sxy - scale * ref.sxy) <= 1e-12 * (std::abs(x.sxx) + std::abs(x.syy));
    };
    members.assign(1, {1.0, er.at_mid.w / weight_sum});
    for (std::size_t k = 1; k < exact.size(); ++k) {
      const std::size_t j = exact[k];
      const ModelEvent& ej = now[j];
      const ModelEvent* bj = before ? before + j : nullptr;
      const double scale = er.at_mid.sxx > 0.0 ? ej.at_mid.sxx / er.at_mid.sxx : -1.0;
      bool joins = scale > 0.0 && ej.at_mid.mx == er.at_mid.mx && ej.at_mid.my == er.at_mid.my &&
                   ej.capsule.a_m == er.capsule.a_m && ej.capsule.b_m == er.capsule.b_m &&
                   proportional(ej.at_mid, er.at_mid, scale);
      if (joins && br)
        joins = bj->at_mid.mx == br->at_mid.mx && bj->at_mid.my == br->at_mid.my &&
                bj->capsule.a_m == br->capsule.a_m && bj->capsule.b_m == br->capsule.b_m &&
                proportional(bj->at_mid, br->at_mid, scale);
      if (!joins) {
        rest.push_back(j);
        continue;
      }
      family.push_back(j);
      members.push_back({scale, ej.at_mid.w / weight_sum});
      // One capsule for the family: the widest now (more of A counts) and the narrowest before
      // (less of it is taken away), so that the family's value bounds each member's from above.
      a.radius_m = std::max(a.radius_m, ej.capsule.radius_m);
      if (br) b.radius_m = std::min(b.radius_m, bj->capsule.radius_m);
    }
    double bound = 0.0, weight = 0.0;
    for (std::size_t k = 0; k < family.size(); ++k) {
      bound += members[k].weight * screen[family[k]];
      weight += members[k].weight;
    }
    const double exact_value = collision::sharedDrawDifferenceScaled(
        Eigen::Vector2d(er.at_mid.mx, er.at_mid.my), covOf(er.at_mid), a,
        br ? Eigen::Vector2d(br->at_mid.mx, br->at_mid.my)
           : Eigen::Vector2d(er.at_mid.mx, er.at_mid.my),
        br ? covOf(br->at_mid) : covOf(er.at_mid), b, members.data(), members.size(),
        kChainTolerance * weight, kChainRelativeTolerance);
    total += exact_value >= 0.0 ? std::min(bound, exact_value) : bound;
    exact.swap(rest);
  }
  return total;
}

double CrowdRisk::intervalRisk(const RobotInterval& iv, const RiskEvent& previous_in,
                               RiskEvent* event) const {
  const RiskEvent previous = previous_in;  // event may alias previous_in
  if (event) *event = RiskEvent{iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, std::max(0.0, iv.slack_m)};
  if (options_.kind != RiskModelKind::kChance || options_.temporal == TemporalModel::kAny)
    return intervalRisk(iv.t1_s, iv.t2_s, iv.p_mid_m, iv.travel_m);
  // The previous interval's events are usually the ones the last call on this thread computed
  // (a rollout checks its intervals in order): kept per thread, keyed by instance and event.
  struct Cache {
    std::uint64_t owner = 0;
    RiskEvent event;
    std::vector<std::size_t> offset;  // agent a's events: [offset[a], offset[a + 1])
    std::vector<ModelEvent> events;
  };
  thread_local Cache last, next;
  const auto same = [](const RiskEvent& x, const RiskEvent& y) {
    return x.t1_s == y.t1_s && x.t2_s == y.t2_s && x.p1_m == y.p1_m && x.p2_m == y.p2_m &&
           x.slack_m == y.slack_m;
  };
  const bool chain = previous.valid();
  const bool cached = chain && last.owner == id_ && same(last.event, previous);
  next.owner = id_;
  next.event = RiskEvent{iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, std::max(0.0, iv.slack_m)};
  next.offset.assign(1, 0);
  next.events.clear();
  thread_local std::vector<ModelEvent> now, computed;
  double total = 0.0;
  for (std::size_t ai = 0; ai < agents_.size(); ++ai) {
    const Agent& a = agents_[ai];
    modelEvents(a, iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, iv.slack_m, &now);
    next.events.insert(next.events.end(), now.begin(), now.end());
    next.offset.push_back(next.events.size());
    const ModelEvent* before_begin = nullptr;
    std::size_t before_size = 0;
    if (cached) {
      before_begin = last.events.data() + last.offset[ai];
      before_size = last.offset[ai + 1] - last.offset[ai];
    } else if (chain) {
      modelEvents(a, previous.t1_s, previous.t2_s, previous.p1_m, previous.p2_m, previous.slack_m,
                  &computed);
      before_begin = computed.data();
      before_size = computed.size();
    }
    double weight_sum = 0.0;
    for (const auto& e : now) weight_sum += e.at_mid.w;
    const bool chained = chain && before_size == now.size();
    total += agentChainRisk(now, chained ? before_begin : nullptr, weight_sum,
                            options_.screen_probability);
    if (total >= 1.0) break;
  }
  if (next.offset.size() == agents_.size() + 1) std::swap(last, next);
  return std::min(total, 1.0);
}

double CrowdRisk::setStep(const Agent& a, double t_s) {
  return std::clamp(std::round((t_s - a.t0) / a.dt), 1.0, static_cast<double>(a.steps.size()));
}

double CrowdRisk::setBound(double t1_s, double t2_s) const {
  if (options_.kind != RiskModelKind::kSet || !(t2_s >= t1_s)) return 0.0;
  double instants = 0.0;
  for (const auto& a : agents_) instants += setStep(a, t2_s) - setStep(a, t1_s) + 1.0;
  return std::min(1.0, options_.set_alpha * instants);
}

double CrowdRisk::instantRisk(double t_s, const Eigen::Vector2d& p_world) const {
  const double radius = options_.robot_radius_m + options_.pedestrian_radius_m;
  thread_local std::vector<Component> comps;
  double total = 0.0;
  for (const auto& a : agents_) {
    componentsAt(a, t_s, &comps);
    total += discRisk(comps, p_world, radius);
  }
  return std::min(total, 1.0);
}

core::GaussianMixture2 CrowdRisk::distributionAt(std::size_t agent, double t_s) const {
  std::vector<Component> comps;
  componentsAt(agents_.at(agent), t_s, &comps);
  std::vector<core::GaussianMixture2::Component> out;
  double weight_sum = 0.0;
  for (const auto& c : comps) weight_sum += c.w;
  for (const auto& c : comps) {
    Eigen::Matrix2d cov;
    cov << c.sxx, c.sxy, c.sxy, c.syy;
    out.push_back({c.w / weight_sum, core::Gaussian2({c.mx, c.my}, cov)});
  }
  return core::GaussianMixture2(std::move(out));
}

Eigen::Vector2d CrowdRisk::meanAt(std::size_t agent, double t_s) const {
  thread_local std::vector<Component> comps;
  componentsAt(agents_.at(agent), t_s, &comps);
  double w = 0.0, x = 0.0, y = 0.0;
  for (const auto& c : comps) {
    w += c.w;
    x += c.w * c.mx;
    y += c.w * c.my;
  }
  return w > 0.0 ? Eigen::Vector2d(x / w, y / w) : Eigen::Vector2d::Zero();
}

}  // namespace covnav::planner
