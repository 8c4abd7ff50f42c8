// The chance model: the Gaussian disc probability of each agent, its interval inflated by the
// robot's travel and the pedestrian's speed bound (CrowdRisk's class comment), and its registry
// entry, which picks the temporal model: `any` here (Boole over intervals), `shared-draw` in
// chance_shared_draw.cpp.
#include <memory>
#include <string>

#include "chance_bound.h"
#include "covnav/planner/crowd_risk.h"
#include "risk_models.h"

namespace covnav::planner {
namespace {

/// The chance model with TemporalModel::kAny: each interval's bound by itself.
class ChanceAnyModel final : public RiskModel {
 public:
  explicit ChanceAnyModel(const CrowdRiskOptions& o) : disc_(o) {}
  std::string name() const override { return "chance"; }
  RiskPromise promise() const override { return RiskPromise::kPerPlan; }
  bool usesTemporalModel() const override { return true; }
  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const override {
    return disc_.intervalBound(crowd, t1_s, t2_s, p_mid, robot_travel_m);
  }
  double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                      const RiskEvent&) const override {
    return disc_.intervalBound(crowd, iv.t1_s, iv.t2_s, iv.p_mid_m, iv.travel_m);
  }
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const override {
    return disc_.instantRisk(crowd, t_s, p_world);
  }

 private:
  detail::ChanceDisc disc_;
};

}  // namespace

RiskModelEntry chanceRiskModel() {
  RiskModelEntry e;
  e.name = "chance";
  e.usage = "chance";
  e.kind = RiskModelKind::kChance;
  e.parse = [](const std::string& spec, CrowdRiskOptions* o) {
    if (spec != "chance") throw detail::unknownRiskModel(spec);
    o->kind = RiskModelKind::kChance;
  };
  e.make = [](const CrowdRiskOptions& o) -> std::unique_ptr<const RiskModel> {
    if (o.temporal == TemporalModel::kSharedDraw) return detail::makeSharedDrawChance(o);
    return std::make_unique<ChanceAnyModel>(o);
  };
  return e;
}

}  // namespace covnav::planner
