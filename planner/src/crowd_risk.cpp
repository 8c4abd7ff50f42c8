#include "covnav/planner/crowd_risk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/normal_tail.h"
#include "covnav/core/error.h"

namespace covnav::planner {

void CrowdRiskOptions::parseModel(const std::string& spec) {
  if (spec == "chance") {
    kind = RiskModelKind::kChance;
    return;
  }
  const std::string prefix = "margin:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string number = spec.substr(prefix.size());
    std::size_t used = 0;
    double m = std::numeric_limits<double>::quiet_NaN();
    try {
      m = std::stod(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != number.size() || number.empty() || !(m >= 0.0) || !std::isfinite(m) || m > 100.0)
      throw Error("risk model '" + spec.substr(0, 40) +
                  "': the margin must be a number of metres in [0, 100] (e.g. margin:0.3)");
    kind = RiskModelKind::kMargin;
    margin_m = m;
    return;
  }
  throw Error("unknown risk model '" + spec.substr(0, 40) + "' (known: chance, margin:M)");
}

std::string CrowdRiskOptions::modelName() const {
  if (kind == RiskModelKind::kChance) return "chance";
  std::ostringstream os;
  os << "margin:" << margin_m;
  return os.str();
}

std::string CrowdRiskOptions::validate() const {
  std::ostringstream os;
  if (!(robot_radius_m >= 0.0) || !std::isfinite(robot_radius_m))
    os << "robot radius must be finite and >= 0, got " << robot_radius_m;
  else if (!(pedestrian_radius_m >= 0.0) || !std::isfinite(pedestrian_radius_m))
    os << "pedestrian radius must be finite and >= 0, got " << pedestrian_radius_m;
  else if (!(max_pedestrian_speed_mps >= 0.0) || !std::isfinite(max_pedestrian_speed_mps))
    os << "max pedestrian speed must be finite and >= 0, got " << max_pedestrian_speed_mps;
  else if (!(margin_m >= 0.0) || !std::isfinite(margin_m))
    os << "margin must be finite and >= 0, got " << margin_m;
  else if (!(screen_probability >= 0.0) || !(screen_probability < 1e-3))
    os << "screen probability must be in [0, 1e-3), got " << screen_probability;
  return os.str();
}

CrowdRisk::CrowdRisk(const std::vector<core::PredictedTrajectory>& predictions,
                     const CrowdRiskOptions& options)
    : options_(options),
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

double CrowdRisk::discRisk(const std::vector<Component>& comps, const Eigen::Vector2d& p,
                           double radius) const {
  double total = 0.0, weight_sum = 0.0;
  for (const auto& c : comps) weight_sum += c.w;
  for (const auto& c : comps) {
    const double w = c.w / weight_sum;
    const double dx = p.x() - c.mx, dy = p.y() - c.my;
    const double d2 = dx * dx + dy * dy;
    if (options_.kind == RiskModelKind::kMargin) {
      // Deterministic: certain collision inside the inflated disc around the mean, none outside.
      const double r = radius + options_.margin_m;
      if (d2 <= r * r) total += w;
      continue;
    }
    const double d = std::sqrt(d2);
    if (d > radius) {
      // Half-plane bound: the disc lies in {x : n.(x - p) >= -R}, n = (p - mu) / d.
      const double nx = dx / d, ny = dy / d;
      const double s2 = c.sxx * nx * nx + 2.0 * c.sxy * nx * ny + c.syy * ny * ny;
      const double bound = collision::normalUpperTail((d - radius) / std::sqrt(s2));
      if (bound < options_.screen_probability) {
        total += w * bound;
        continue;
      }
    }
    Eigen::Matrix2d cov;
    cov << c.sxx, c.sxy, c.sxy, c.syy;
    total += w * collision::discProbability(core::Gaussian2({c.mx, c.my}, cov), p, radius);
  }
  return total;
}

double CrowdRisk::intervalRisk(double t1_s, double t2_s, const Eigen::Vector2d& p_mid,
                               double robot_travel_m) const {
  const double tm = 0.5 * (t1_s + t2_s);
  const double radius = options_.robot_radius_m + options_.pedestrian_radius_m +
                        std::max(0.0, robot_travel_m) +
                        options_.max_pedestrian_speed_mps * 0.5 * std::abs(t2_s - t1_s);
  thread_local std::vector<Component> comps;
  double total = 0.0;
  for (const auto& a : agents_) {
    componentsAt(a, tm, &comps);
    total += discRisk(comps, p_mid, radius);
    if (total >= 1.0) return 1.0;
  }
  return std::min(total, 1.0);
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

}  // namespace covnav::planner
