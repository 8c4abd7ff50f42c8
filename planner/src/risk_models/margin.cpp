// The margin model: each predicted mean inflated by a fixed clearance, the covariance ignored; a
// robot disc that meets an inflated disc is a certain collision, one that does not, none.
#include <memory>
#include <sstream>
#include <string>

#include "covnav/planner/crowd_risk.h"
#include "risk_models.h"

namespace covnav::planner {
namespace {

class MarginModel final : public RiskModel {
 public:
  explicit MarginModel(const CrowdRiskOptions& o)
      : margin_m_(o.margin_m),
        contact_radius_m_(o.robot_radius_m + o.pedestrian_radius_m),
        max_pedestrian_speed_mps_(o.max_pedestrian_speed_mps) {}
  std::string name() const override {
    std::ostringstream os;
    os << "margin:" << margin_m_;
    return os.str();
  }
  RiskPromise promise() const override { return RiskPromise::kNone; }
  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const override {
    return booleIntervalBound(crowd, contact_radius_m_, max_pedestrian_speed_mps_, t1_s, t2_s,
                              p_mid, robot_travel_m, disc());
  }
  double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                      const RiskEvent&) const override {
    return booleIntervalBound(crowd, contact_radius_m_, max_pedestrian_speed_mps_, iv.t1_s, iv.t2_s,
                              iv.p_mid_m, iv.travel_m, disc());
  }
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const override {
    return booleInstantRisk(crowd, contact_radius_m_, t_s, p_world, disc());
  }

 private:
  // A mixture's risk: the weighted share of components whose inflated disc the robot meets.
  struct Disc {
    double margin_m;
    double operator()(const std::vector<RiskComponent>& comps, const Eigen::Vector2d& p,
                      double radius) const {
      return mixtureRisk(comps, [&](const RiskComponent& c) {
        const double dx = p.x() - c.mx, dy = p.y() - c.my;
        const double d2 = dx * dx + dy * dy;
        const double r = radius + margin_m;
        return d2 <= r * r ? 1.0 : 0.0;
      });
    }
  };
  Disc disc() const { return {margin_m_}; }

  double margin_m_, contact_radius_m_, max_pedestrian_speed_mps_;
};

}  // namespace

RiskModelEntry marginRiskModel() {
  RiskModelEntry e;
  e.name = "margin";
  e.usage = "margin:M";
  e.kind = RiskModelKind::kMargin;
  e.parse = [](const std::string& spec, CrowdRiskOptions* o) {
    if (spec.rfind("margin:", 0) != 0) throw detail::unknownRiskModel(spec);
    const double m = detail::numberAfter(spec, "margin:");
    if (!(m >= 0.0 && m <= 100.0))
      throw Error("risk model '" + spec.substr(0, 40) +
                  "': the margin must be a number of metres in [0, 100] (e.g. margin:0.3)");
    o->kind = RiskModelKind::kMargin;
    o->margin_m = m;
  };
  e.make = [](const CrowdRiskOptions& o) -> std::unique_ptr<const RiskModel> {
    return std::make_unique<MarginModel>(o);
  };
  return e;
}

}  // namespace covnav::planner
