// The set model: the robot disc must not meet any agent's prediction set, the ellipse
// {x : (x - mu)' Sigma^-1 (x - mu) <= -2 ln alpha} of each component at the grid instant nearest
// the interval (for `<base>_conf` built at the same alpha, exactly its conformal set). Meeting a
// set is as bad as a certain collision; the promise is alpha per agent and grid instant used
// (Boole), setBound().
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "covnav/planner/crowd_risk.h"
#include "risk_models.h"

namespace covnav::planner {
namespace {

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

// The step k in 1..steps whose grid instant t0 + k dt is nearest t (agent a's set holds at grid
// instants only).
double setStep(const AgentPrediction& a, double t_s) {
  return std::clamp(std::round((t_s - a.t0_s) / a.dt_s), 1.0, static_cast<double>(a.steps.size()));
}

class SetModel final : public RiskModel {
 public:
  explicit SetModel(const CrowdRiskOptions& o)
      : alpha_(o.set_alpha),
        c2_(-2.0 * std::log(o.set_alpha)),
        robot_radius_m_(o.robot_radius_m),
        pedestrian_radius_m_(o.pedestrian_radius_m),
        max_pedestrian_speed_mps_(o.max_pedestrian_speed_mps) {}
  std::string name() const override {
    std::ostringstream os;
    os << "set:" << alpha_;
    return os.str();
  }
  RiskPromise promise() const override { return RiskPromise::kPerInstant; }
  double predictorAlpha() const override { return alpha_; }
  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const override {
    // The set is calibrated at the grid instants only: check the one nearest the midpoint, the
    // pedestrian's reach inflated to the interval's farther end from it.
    const double tm = 0.5 * (t1_s + t2_s);
    std::vector<RiskComponent>& comps = threadComponents();
    for (const auto& a : crowd.agents) {
      const double tk = a.t0_s + setStep(a, tm) * a.dt_s;
      const double reach = std::max(std::abs(t1_s - tk), std::abs(t2_s - tk));
      const double r = robot_radius_m_ + pedestrian_radius_m_ + std::max(0.0, robot_travel_m) +
                       max_pedestrian_speed_mps_ * reach;
      a.componentsAt(tk, &comps);
      if (meetsSets(comps, p_mid, r) > 0.0) return 1.0;
    }
    return 0.0;
  }
  double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                      const RiskEvent&) const override {
    return intervalBound(crowd, iv.t1_s, iv.t2_s, iv.p_mid_m, iv.travel_m);
  }
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const override {
    return booleInstantRisk(
        crowd, robot_radius_m_ + pedestrian_radius_m_, t_s, p_world,
        [this](const std::vector<RiskComponent>& comps, const Eigen::Vector2d& p, double radius) {
          return meetsSets(comps, p, radius);
        });
  }
  double setBound(const CrowdPredictions& crowd, double t1_s, double t2_s) const override {
    if (!(t2_s >= t1_s)) return 0.0;
    double instants = 0.0;
    for (const auto& a : crowd.agents) instants += setStep(a, t2_s) - setStep(a, t1_s) + 1.0;
    return std::min(1.0, alpha_ * instants);
  }

 private:
  // 1 when the disc meets the union of the components' sets, else 0.
  double meetsSets(const std::vector<RiskComponent>& comps, const Eigen::Vector2d& p,
                   double radius) const {
    for (const auto& c : comps)
      if (discMeetsEllipse(c.mx, c.my, c.sxx, c.sxy, c.syy, c2_, p, radius)) return 1.0;
    return 0.0;
  }

  double alpha_, c2_, robot_radius_m_, pedestrian_radius_m_, max_pedestrian_speed_mps_;
};

}  // namespace

RiskModelEntry setRiskModel() {
  RiskModelEntry e;
  e.name = "set";
  e.usage = "set:A";
  e.kind = RiskModelKind::kSet;
  e.parse = [](const std::string& spec, CrowdRiskOptions* o) {
    if (spec.rfind("set:", 0) != 0) throw detail::unknownRiskModel(spec);
    const double a = detail::numberAfter(spec, "set:");
    if (!(a > 0.0 && a < 1.0))
      throw Error("risk model '" + spec.substr(0, 40) +
                  "': the set's miscoverage must be a number in (0, 1) (e.g. set:0.0111)");
    o->kind = RiskModelKind::kSet;
    o->set_alpha = a;
    o->temporal = TemporalModel::kAny;  // the set model combines instants by Boole's bound only
  };
  e.validate = [](const CrowdRiskOptions& o) -> std::string {
    if (o.temporal != TemporalModel::kAny)
      return "the set model combines instants by Boole's bound: temporal model 'any' only";
    return {};
  };
  e.make = [](const CrowdRiskOptions& o) -> std::unique_ptr<const RiskModel> {
    return std::make_unique<SetModel>(o);
  };
  return e;
}

}  // namespace covnav::planner
