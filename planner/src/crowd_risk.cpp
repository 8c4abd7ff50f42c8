#include "covnav/planner/crowd_risk.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "covnav/core/error.h"
#include "risk_models/risk_models.h"

namespace covnav::planner {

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

std::vector<RiskComponent>& threadComponents() {
  thread_local std::vector<RiskComponent> comps;
  return comps;
}

namespace {
// The temporal models by name (CrowdRiskOptions::temporal).
struct TemporalName {
  const char* name;
  TemporalModel model;
};
constexpr TemporalName kTemporalNames[] = {{"any", TemporalModel::kAny},
                                           {"shared-draw", TemporalModel::kSharedDraw}};
std::atomic<std::uint64_t> next_instance_id{1};
}  // namespace

void CrowdRiskOptions::parseModel(const std::string& spec) {
  const RiskModelEntry* entry = findRiskModel(spec);
  if (!entry) throw detail::unknownRiskModel(spec);
  if (entry->parse) {
    entry->parse(spec, this);
    return;
  }
  CrowdRiskOptions parsed = *this;
  parsed.kind = RiskModelKind::kRegistered;
  parsed.model_spec = spec;
  entry->make(parsed);  // throws for wrong parameters
  *this = std::move(parsed);
}

void CrowdRiskOptions::parseTemporal(const std::string& spec) {
  for (const auto& t : kTemporalNames) {
    if (spec == t.name) {
      temporal = t.model;
      return;
    }
  }
  throw Error("unknown temporal risk model '" + spec.substr(0, 40) + "' (known: any, shared-draw)");
}

CrowdRiskOptions plannerRiskDefaults() {
  CrowdRiskOptions o;
  o.temporal = TemporalModel::kSharedDraw;
  return o;
}

std::string CrowdRiskOptions::temporalName() const {
  for (const auto& t : kTemporalNames)
    if (temporal == t.model) return t.name;
  return "shared-draw";
}

std::string CrowdRiskOptions::modelName() const {
  if (kind == RiskModelKind::kRegistered) return model_spec;
  return makeRiskModel(*this)->name();
}

namespace {
// What the model options name finds wrong with them (empty: nothing).
std::string modelProblem(const CrowdRiskOptions& o) {
  const RiskModelEntry* entry = riskModelEntryOf(o);
  if (!entry) return detail::unknownRiskModel(o.model_spec).what();
  return entry->validate ? entry->validate(o) : std::string();
}
}  // namespace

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
  else if (const std::string m = modelProblem(*this); !m.empty())
    os << m;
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
  model_ = makeRiskModel(options_);
  crowd_.id = next_instance_id.fetch_add(1);
  crowd_.agents.reserve(predictions.size());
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
    AgentPrediction a;
    a.id = p.agent_id;
    a.t0_s = p.t0_s;
    a.dt_s = p.dt_s;
    for (const auto& m : p.steps) {
      std::vector<RiskComponent> comps;
      for (const auto& c : m.components()) {
        const auto& g = c.gaussian;
        comps.push_back(
            {c.weight, g.mean().x(), g.mean().y(), g.cov()(0, 0), g.cov()(0, 1), g.cov()(1, 1)});
      }
      a.steps.push_back(std::move(comps));
    }
    horizon_start_s_ = std::max(horizon_start_s_, a.t0_s);
    horizon_end_s_ = std::min(horizon_end_s_, p.timeOf(p.steps.size() - 1));
    crowd_.agents.push_back(std::move(a));
  }
}

double CrowdRisk::intervalRisk(double t1_s, double t2_s, const Eigen::Vector2d& p_mid,
                               double robot_travel_m) const {
  return model_->intervalBound(crowd_, t1_s, t2_s, p_mid, robot_travel_m);
}

double CrowdRisk::intervalRisk(const RobotInterval& iv, const RiskEvent& previous_in,
                               RiskEvent* event) const {
  const RiskEvent previous = previous_in;  // event may alias previous_in
  if (event) *event = RiskEvent{iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, std::max(0.0, iv.slack_m)};
  return model_->intervalRisk(crowd_, iv, previous);
}

double CrowdRisk::setBound(double t1_s, double t2_s) const {
  return model_->setBound(crowd_, t1_s, t2_s);
}

double CrowdRisk::instantRisk(double t_s, const Eigen::Vector2d& p_world) const {
  return model_->instantRisk(crowd_, t_s, p_world);
}

core::GaussianMixture2 CrowdRisk::distributionAt(std::size_t agent, double t_s) const {
  std::vector<RiskComponent> comps;
  crowd_.agents.at(agent).componentsAt(t_s, &comps);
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
  thread_local std::vector<RiskComponent> comps;
  crowd_.agents.at(agent).componentsAt(t_s, &comps);
  double w = 0.0, x = 0.0, y = 0.0;
  for (const auto& c : comps) {
    w += c.w;
    x += c.w * c.mx;
    y += c.w * c.my;
  }
  return w > 0.0 ? Eigen::Vector2d(x / w, y / w) : Eigen::Vector2d::Zero();
}

}  // namespace covnav::planner
