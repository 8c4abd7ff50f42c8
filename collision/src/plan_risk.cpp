#include "covnav/collision/plan_risk.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::collision {

namespace {

constexpr double kTimeTol = 1e-9;

using Components = std::vector<core::GaussianMixture2::Component>;

core::GaussianMixture2 blend(const core::GaussianMixture2& m0, const core::GaussianMixture2& m1,
                             double a) {
  Components out;
  out.reserve(m0.size());
  for (std::size_t i = 0; i < m0.size(); ++i) {
    const auto& c0 = m0.components()[i];
    const auto& c1 = m1.components()[i];
    const Eigen::Vector2d mean = (1.0 - a) * c0.gaussian.mean() + a * c1.gaussian.mean();
    Eigen::Matrix2d cov = (1.0 - a) * c0.gaussian.cov() + a * c1.gaussian.cov();
    cov(1, 0) = cov(0, 1);
    out.push_back({(1.0 - a) * c0.weight + a * c1.weight, core::Gaussian2(mean, cov)});
  }
  return core::GaussianMixture2(std::move(out));
}

}  // namespace

core::GaussianMixture2 interpolatePrediction(const core::PredictedTrajectory& prediction,
                                             double t_s) {
  const std::size_t n = prediction.horizon();
  if (n == 0) {
    throw Error("interpolatePrediction: agent " + std::to_string(prediction.agent_id) +
                " has an empty prediction");
  }
  const double t_first = prediction.timeOf(0), t_last = prediction.timeOf(n - 1);
  if (!std::isfinite(t_s) || t_s < prediction.t0_s - kTimeTol || t_s > t_last + kTimeTol) {
    std::ostringstream os;
    os << "interpolatePrediction: t = " << t_s << " s is outside agent " << prediction.agent_id
       << "'s prediction [" << prediction.t0_s << ", " << t_last << "] s";
    throw Error(os.str());
  }
  if (t_s <= t_first) {
    const auto& first = prediction.steps.front();
    if (n < 2 || first.size() != prediction.steps[1].size() || t_s >= t_first) return first;
    // Extrapolate each component's mean back along steps 0 -> 1; keep step 0's covariance.
    const double back = (t_first - t_s) / prediction.dt_s;
    Components out;
    for (std::size_t i = 0; i < first.size(); ++i) {
      const auto& c0 = first.components()[i];
      const auto& c1 = prediction.steps[1].components()[i];
      const Eigen::Vector2d mean =
          c0.gaussian.mean() - back * (c1.gaussian.mean() - c0.gaussian.mean());
      out.push_back({c0.weight, core::Gaussian2(mean, c0.gaussian.cov())});
    }
    return core::GaussianMixture2(std::move(out));
  }
  const double u = std::min((t_s - t_first) / prediction.dt_s, static_cast<double>(n - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(u), n - 1);
  if (k + 1 >= n) return prediction.steps.back();
  const double a = u - static_cast<double>(k);
  const auto& m0 = prediction.steps[k];
  const auto& m1 = prediction.steps[k + 1];
  if (a <= 0.0) return m0;
  if (m0.size() != m1.size()) return a < 0.5 ? m0 : m1;
  return blend(m0, m1, a);
}

std::string PlanRiskOptions::validate() const {
  std::ostringstream os;
  if (!(robot_radius_m >= 0.0) || !std::isfinite(robot_radius_m)) {
    os << "robot_radius_m must be finite and >= 0, got " << robot_radius_m;
  } else if (!(pedestrian_radius_m >= 0.0) || !std::isfinite(pedestrian_radius_m)) {
    os << "pedestrian_radius_m must be finite and >= 0, got " << pedestrian_radius_m;
  } else if (!(time_resolution_s > 0.0) || !std::isfinite(time_resolution_s)) {
    os << "time_resolution_s must be finite and > 0, got " << time_resolution_s;
  }
  return os.str();
}

PlanRisk evaluatePlanRisk(const CollisionRisk& risk, const std::vector<TimedPosition>& plan,
                          const std::vector<core::PredictedTrajectory>& agents,
                          const PlanRiskOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("evaluatePlanRisk: " + problem);
  if (plan.empty()) throw Error("evaluatePlanRisk: the plan has no sample");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!std::isfinite(plan[i].t_s) || !plan[i].p_world.allFinite()) {
      throw Error("evaluatePlanRisk: plan sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(plan[i].t_s > plan[i - 1].t_s)) {
      throw Error("evaluatePlanRisk: plan times must increase strictly (sample " +
                  std::to_string(i) + ")");
    }
  }
  const double radius = options.robot_radius_m + options.pedestrian_radius_m;
  const double t_start = plan.front().t_s, t_end = plan.back().t_s;
  PlanRisk out;
  const auto steps = static_cast<std::size_t>(
      std::floor((t_end - t_start) / options.time_resolution_s + kTimeTol));
  for (std::size_t i = 0; i <= steps; ++i) {
    out.t_s.push_back(
        std::min(t_end, t_start + static_cast<double>(i) * options.time_resolution_s));
  }
  if (out.t_s.back() < t_end - kTimeTol) out.t_s.push_back(t_end);
  std::size_t seg = 0;
  for (const double t : out.t_s) {
    while (seg + 1 < plan.size() && plan[seg + 1].t_s < t) ++seg;
    Eigen::Vector2d p = plan[seg].p_world;
    if (seg + 1 < plan.size()) {
      const double a =
          std::clamp((t - plan[seg].t_s) / (plan[seg + 1].t_s - plan[seg].t_s), 0.0, 1.0);
      p = (1.0 - a) * plan[seg].p_world + a * plan[seg + 1].p_world;
    }
    double step_risk = 0.0;
    for (const auto& agent : agents) {
      step_risk += risk.probability(interpolatePrediction(agent, t), p, radius);
    }
    out.risk_per_step.push_back(std::min(step_risk, 1.0));
  }
  double joint = 0.0;
  for (std::size_t i = 0; i < out.risk_per_step.size(); ++i) {
    joint += out.risk_per_step[i];
    if (out.risk_per_step[i] > out.risk_per_step[out.worst_step]) out.worst_step = i;
  }
  out.risk_joint = std::min(joint, 1.0);
  return out;
}

}  // namespace covnav::collision
