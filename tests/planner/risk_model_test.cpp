// Tests of the risk models behind planner::RiskModel: the registry's specs and answers for the
// built-in models, and a model added by this file alone (registered here, no edit elsewhere)
// that CrowdRisk and the planner use.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "covnav/collision/plan_risk.h"
#include "covnav/core/error.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/planner/risk_model.h"

namespace covnav::planner {
namespace {

core::PredictedTrajectory walker(int id, const Eigen::Vector2d& p0, const Eigen::Vector2d& v,
                                 double sigma) {
  core::PredictedTrajectory p;
  p.agent_id = id;
  p.t0_s = 0.0;
  p.dt_s = 0.4;
  for (int k = 1; k <= 12; ++k) {
    const double s = sigma * (1.0 + 0.2 * k);
    p.steps.emplace_back(core::Gaussian2(p0 + 0.4 * k * v, s * s * Eigen::Matrix2d::Identity()));
  }
  return p;
}

// A constant-inflation variant of the margin model, "inflate:M": every predicted mean inflated by
// M metres (the covariance ignored), written with the public building blocks of risk_model.h
// alone. It has no field in CrowdRiskOptions: its spec carries its parameter.
class InflatedMeanModel final : public RiskModel {
 public:
  InflatedMeanModel(const CrowdRiskOptions& o, double inflation_m)
      : spec_(o.model_spec),
        disc_{inflation_m},
        contact_radius_m_(o.robot_radius_m + o.pedestrian_radius_m),
        max_pedestrian_speed_mps_(o.max_pedestrian_speed_mps) {}
  std::string name() const override { return spec_; }
  RiskPromise promise() const override { return RiskPromise::kNone; }
  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const override {
    return booleIntervalBound(crowd, contact_radius_m_, max_pedestrian_speed_mps_, t1_s, t2_s,
                              p_mid, robot_travel_m, disc_);
  }
  double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                      const RiskEvent&) const override {
    return intervalBound(crowd, iv.t1_s, iv.t2_s, iv.p_mid_m, iv.travel_m);
  }
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const override {
    return booleInstantRisk(crowd, contact_radius_m_, t_s, p_world, disc_);
  }

 private:
  struct Disc {
    double inflation_m;
    double operator()(const std::vector<RiskComponent>& comps, const Eigen::Vector2d& p,
                      double radius) const {
      return mixtureRisk(comps, [&](const RiskComponent& c) {
        const double dx = p.x() - c.mx, dy = p.y() - c.my;
        const double r = radius + inflation_m;
        return dx * dx + dy * dy <= r * r ? 1.0 : 0.0;
      });
    }
  };
  std::string spec_;
  Disc disc_;
  double contact_radius_m_, max_pedestrian_speed_mps_;
};

// Registers "inflate:M" once per process (tests may run in any order, or repeated).
void registerInflatedMeanModel() {
  static const bool registered = [] {
    RiskModelEntry e;
    e.name = "inflate";
    e.usage = "inflate:M";
    e.make = [](const CrowdRiskOptions& o) -> std::unique_ptr<const RiskModel> {
      const std::string number = o.model_spec.substr(std::string("inflate:").size());
      std::size_t used = 0;
      double m = -1.0;
      try {
        m = std::stod(number, &used);
      } catch (const std::exception&) {
      }
      if (used != number.size() || !(m >= 0.0 && m <= 100.0))
        throw Error("risk model '" + o.model_spec + "': the inflation must be in [0, 100] m");
      return std::make_unique<InflatedMeanModel>(o, m);
    };
    registerRiskModel(std::move(e));
    return true;
  }();
  (void)registered;
}

TEST(RiskModel, TheBuiltInsAnswerThroughTheRegistry) {
  EXPECT_EQ(knownRiskModels().rfind("chance, margin:M, set:A", 0), 0u) << knownRiskModels();
  CrowdRiskOptions o;
  auto m = makeRiskModel(o);
  EXPECT_EQ(m->name(), "chance");
  EXPECT_EQ(m->promise(), RiskPromise::kPerPlan);
  EXPECT_TRUE(m->usesTemporalModel());
  EXPECT_EQ(m->predictorAlpha(), 0.0);
  o.parseModel("margin:0.25");
  m = makeRiskModel(o);
  EXPECT_EQ(m->name(), "margin:0.25");
  EXPECT_EQ(m->promise(), RiskPromise::kNone);
  EXPECT_FALSE(m->usesTemporalModel());
  o.parseModel("set:0.02");
  m = makeRiskModel(o);
  EXPECT_EQ(m->name(), "set:0.02");
  EXPECT_EQ(m->promise(), RiskPromise::kPerInstant);
  EXPECT_EQ(m->predictorAlpha(), 0.02);
  // A spec is NAME or NAME:PARAMETERS of one entry; the others are unknown, as before.
  EXPECT_EQ(findRiskModel("margin:1")->name, "margin");
  EXPECT_EQ(findRiskModel("marginal"), nullptr);
  for (const char* bad : {"chance:1", "margin", "set", "", "chance "}) {
    try {
      o.parseModel(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("unknown risk model"), std::string::npos) << e.what();
    }
  }
  // A registered kind without a registered spec is not usable.
  CrowdRiskOptions none;
  none.kind = RiskModelKind::kRegistered;
  none.model_spec = "nothing:1";
  EXPECT_NE(none.validate().find("unknown risk model 'nothing:1'"), std::string::npos);
  EXPECT_THROW(makeRiskModel(none), Error);
  EXPECT_THROW(CrowdRisk({}, none), Error);
}

TEST(RiskModel, RegistryRefusesATakenOrEmptyName) {
  RiskModelEntry e;
  e.name = "margin";
  e.make = [](const CrowdRiskOptions& o) { return makeRiskModel(o); };
  EXPECT_THROW(registerRiskModel(e), Error);
  e.name = "";
  EXPECT_THROW(registerRiskModel(e), Error);
  e.name = "with:colon";
  EXPECT_THROW(registerRiskModel(e), Error);
  e.name = "nomake";
  e.make = nullptr;
  EXPECT_THROW(registerRiskModel(e), Error);
}

// The model of this file answers CrowdRisk's queries exactly as the margin model with the same
// clearance does, and round-trips through its spec.
TEST(RiskModel, ARegisteredModelAnswersCrowdRiskQueries) {
  registerInflatedMeanModel();
  EXPECT_NE(knownRiskModels().find("inflate:M"), std::string::npos);
  CrowdRiskOptions inflate, margin;
  inflate.parseModel("inflate:0.3");
  margin.parseModel("margin:0.3");
  EXPECT_EQ(inflate.kind, RiskModelKind::kRegistered);
  EXPECT_EQ(inflate.modelName(), "inflate:0.3");
  EXPECT_TRUE(inflate.validate().empty()) << inflate.validate();
  EXPECT_THROW(inflate.parseModel("inflate:-1"), Error);
  EXPECT_THROW(inflate.parseModel("inflate:x"), Error);
  EXPECT_EQ(inflate.modelName(), "inflate:0.3");  // unchanged by the failed parses
  const std::vector<core::PredictedTrajectory> crowd = {walker(1, {2.0, 1.0}, {0.0, -0.8}, 0.2),
                                                        walker(2, {4.0, -1.0}, {-0.5, 0.3}, 0.3)};
  const CrowdRisk a(crowd, inflate), b(crowd, margin);
  EXPECT_EQ(a.model().name(), "inflate:0.3");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 5.0), t(0.0, 4.4);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng) - 2.0), q(u(rng), u(rng) - 2.0);
    const double t1 = t(rng), t2 = t1 + 0.2;
    EXPECT_EQ(a.instantRisk(t1, p), b.instantRisk(t1, p));
    EXPECT_EQ(a.intervalRisk(t1, t2, p, 0.1), b.intervalRisk(t1, t2, p, 0.1));
    const RobotInterval iv = chordInterval(t1, t2, p, 0.5 * (p + q));
    RiskEvent ea, eb;
    EXPECT_EQ(a.intervalRisk(iv, RiskEvent{}, &ea), b.intervalRisk(iv, RiskEvent{}, &eb));
    EXPECT_TRUE(ea.valid());
    hits += a.instantRisk(t1, p) > 0.0;
  }
  EXPECT_GT(hits, 20);
  EXPECT_EQ(a.setBound(0.0, 4.0), 0.0);
}

// The planner plans with the registered model: the plan keeps its clearance from every mean, and
// a clearance that covers the whole scene leaves no safe plan.
TEST(RiskModel, ThePlannerPlansWithARegisteredModel) {
  registerInflatedMeanModel();
  const auto ped = walker(1, {5.0, 2.0}, {0.0, -0.8}, 0.2);
  const PlanningWorld world({-2.0, -5.0}, {12.0, 5.0}, {});
  PlannerOptions o;
  o.iterations = 5000;
  o.delta = 0.05;
  o.risk.parseModel("inflate:0.3");
  const PlanResult r =
      RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {ped}, world, o);
  ASSERT_TRUE(r.safe()) << r.message;
  EXPECT_EQ(r.risk_model, "inflate:0.3");
  for (const auto& s : r.trajectory) {
    const auto mean = collision::interpolatePrediction(ped, std::min(s.t_s, ped.timeOf(11))).mean();
    EXPECT_GT((s.position() - mean).norm(), 0.6 + 0.3 - 1e-9);
  }
  o.risk.parseModel("inflate:30");
  o.iterations = 300;
  const PlanResult blocked =
      RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {ped}, world, o);
  EXPECT_FALSE(blocked.safe()) << planStatusName(blocked.status);
}

}  // namespace
}  // namespace covnav::planner
