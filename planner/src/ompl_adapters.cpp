#include "ompl_adapters.h"

#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace covnav::planner::detail {

namespace {

// Subspace indices of the compound space.
constexpr int kPose = 0;    // SE2 (unicycle) or R2 position (double integrator)
constexpr int kSpeed = 1;   // R1 speed (unicycle) or R2 velocity (double integrator)
constexpr int kTime = 2;    // R1 time, seconds
constexpr int kBudget = 3;  // R10: risk spent, effort spent, the last RiskEvent (7), contingency

double* realValues(ob::State* s, int index) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(index)->values;
}
const double* realValues(const ob::State* s, int index) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(index)->values;
}

class XYProjection final : public ob::ProjectionEvaluator {
 public:
  XYProjection(const ob::StateSpace* space, RobotKind kind)
      : ob::ProjectionEvaluator(space), kind_(kind) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {0.5, 0.5}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    if (kind_ == RobotKind::kUnicycle) {
      const auto* se2 = state->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(kPose);
      projection(0) = se2->getX();
      projection(1) = se2->getY();
    } else {
      const double* p = realValues(state, kPose);
      projection(0) = p[0];
      projection(1) = p[1];
    }
  }

 private:
  RobotKind kind_;
};

std::shared_ptr<ob::RealVectorStateSpace> realSpace(unsigned dim, double lo, double hi) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
  space->setBounds(lo, hi);
  return space;
}

/// OMPL 1.5.2's SST with its witness leak closed: a witness is built with its own state and
/// control (Witness(si) allocates both) but SST::freeMemory() only deletes the witness object,
/// so every plan() leaked about 150 kB at 300 iterations (heaptrack: SST::findClosestWitness), a
/// replanning robot hundreds of MB an hour. The witnesses' state and control are freed here
/// before SST deletes them; everything else is SST's.
class WitnessFreeingSst final : public oc::SST {
 public:
  using oc::SST::SST;
  ~WitnessFreeingSst() override { releaseWitnessMemory(); }
  void clear() override {
    releaseWitnessMemory();
    oc::SST::clear();
  }

 private:
  void releaseWitnessMemory() {
    if (!witnesses_) return;
    std::vector<Motion*> witnesses;
    witnesses_->list(witnesses);
    for (Motion* w : witnesses) {
      if (w->state_) si_->freeState(w->state_);
      if (w->control_) siC_->freeControl(w->control_);
      w->state_ = nullptr;
      w->control_ = nullptr;
    }
  }
};

}  // namespace

ob::StateSpacePtr makeStateSpace(const Problem& problem) {
  const RobotOptions& robot = problem.options->robot;
  const Eigen::Vector2d lo = problem.world->lo(), hi = problem.world->hi();
  auto space = std::make_shared<ob::CompoundStateSpace>();
  ob::RealVectorBounds xy(2);
  xy.setLow(0, lo.x());
  xy.setLow(1, lo.y());
  xy.setHigh(0, hi.x());
  xy.setHigh(1, hi.y());
  if (robot.kind == RobotKind::kUnicycle) {
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    se2->setBounds(xy);
    space->addSubspace(se2, 1.0);
    space->addSubspace(realSpace(1, 0.0, robot.max_speed_mps), 0.3);
  } else {
    auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
    r2->setBounds(xy);
    space->addSubspace(r2, 1.0);
    space->addSubspace(realSpace(2, -robot.max_speed_mps, robot.max_speed_mps), 0.3);
  }
  // Time up to the horizon plus one longest control (a motion may overshoot the horizon end).
  const double t_hi = problem.t_end +
                      problem.options->max_control_steps * problem.options->propagation_step_s +
                      1e-6;
  space->addSubspace(realSpace(1, problem.t_start, t_hi), 0.5);
  // Weight 0: the budget and the chain's memory take no part in distances.
  auto budget = std::make_shared<ob::RealVectorStateSpace>(10);
  ob::RealVectorBounds b(10);
  // The chain's memory (the last interval's RiskEvent: two times, two points, a slack) is not
  // bounded by the map or the plan's times: an unset event is (0, 0, origin, origin, -1), which a
  // plan starting at t = 5 s or in a map away from the origin must still accept (a start state
  // out of bounds made every closed-loop plan after the first second invalid).
  constexpr double kFar = 1e9;
  const double lows[10] = {0.0, 0.0, -kFar, -kFar, -kFar, -kFar, -kFar, -kFar, -1.0, 0.0};
  const double highs[10] = {kInvalidRisk + 1.0, 1e6, kFar, kFar, kFar, kFar, kFar, kFar, 1e3,
                            kNoContingency};
  for (int i = 0; i < 10; ++i) {
    b.setLow(i, lows[i]);
    b.setHigh(i, highs[i]);
  }
  budget->setBounds(b);
  space->addSubspace(budget, 0.0);
  space->lock();
  space->registerDefaultProjection(std::make_shared<XYProjection>(space.get(), robot.kind));
  return space;
}

// OMPL's seed and log level are process-wide; the seed only takes effect before OMPL's first
// generator exists, so it is applied once.
void initOmplOnce(std::uint32_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    if (seed != 0) ompl::RNG::setSeed(seed);
  });
}

oc::SpaceInformationPtr makeSpaceInformation(const Problem& problem) {
  const PlannerOptions& options = *problem.options;
  const ob::StateSpacePtr space = makeStateSpace(problem);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  const double u1_max = options.robot.kind == RobotKind::kUnicycle ? options.robot.max_yaw_rate_rps
                                                                   : options.robot.max_accel_mps2;
  cb.setLow(0, -options.robot.max_accel_mps2);
  cb.setHigh(0, options.robot.max_accel_mps2);
  cb.setLow(1, -u1_max);
  cb.setHigh(1, u1_max);
  cspace->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  si->setStatePropagator(std::make_shared<RiskPropagator>(si, problem));
  si->setStateValidityChecker(std::make_shared<ChanceConstraintChecker>(si, problem));
  si->setPropagationStepSize(options.propagation_step_s);
  si->setMinMaxControlDuration(options.min_control_steps, options.max_control_steps);
  si->setup();
  return si;
}

ob::ProblemDefinitionPtr makeProblemDefinition(const oc::SpaceInformationPtr& si,
                                               const Problem& problem, const FullState& start) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(si->getStateSpace());
  writeState(problem.options->robot, start, s.get());
  pdef->addStartState(s);
  pdef->setGoal(std::make_shared<GoalOrHorizon>(si, problem));
  pdef->setOptimizationObjective(std::make_shared<RiskTimeObjective>(si, problem));
  return pdef;
}

ob::PlannerPtr makePlanner(const std::string& name, const oc::SpaceInformationPtr& si,
                           const PlannerOptions& opt) {
  if (name == "sst") {
    auto p = std::make_shared<WitnessFreeingSst>(si);
    p->setGoalBias(opt.goal_bias);
    p->setSelectionRadius(0.6);
    p->setPruningRadius(0.2);
    return p;
  }
  if (name == "rrt") {
    auto p = std::make_shared<oc::RRT>(si);
    p->setGoalBias(opt.goal_bias);
    return p;
  }
  auto p = std::make_shared<oc::KPIECE1>(si);
  p->setGoalBias(opt.goal_bias);
  return p;
}

void readState(const RobotOptions& robot, const ob::State* s, FullState* out) {
  RobotState& r = out->robot;
  if (robot.kind == RobotKind::kUnicycle) {
    const auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(kPose);
    r.x_m = se2->getX();
    r.y_m = se2->getY();
    r.theta_rad = se2->getYaw();
    r.v_mps = realValues(s, kSpeed)[0];
    r.vx_mps = r.v_mps * std::cos(r.theta_rad);
    r.vy_mps = r.v_mps * std::sin(r.theta_rad);
  } else {
    const double* p = realValues(s, kPose);
    const double* v = realValues(s, kSpeed);
    r.x_m = p[0];
    r.y_m = p[1];
    r.vx_mps = v[0];
    r.vy_mps = v[1];
    r.v_mps = std::hypot(v[0], v[1]);
    r.theta_rad = r.v_mps > 1e-9 ? std::atan2(v[1], v[0]) : 0.0;
  }
  r.t_s = realValues(s, kTime)[0];
  const double* budget = realValues(s, kBudget);
  out->risk = budget[0];
  out->blocked = out->risk >= kInvalidRisk;
  out->effort = budget[1];
  out->last.t1_s = budget[2];
  out->last.t2_s = budget[3];
  out->last.p1_m = {budget[4], budget[5]};
  out->last.p2_m = {budget[6], budget[7]};
  out->last.slack_m = budget[8];
  out->contingency = budget[9];
}

void writeState(const RobotOptions& robot, const FullState& in, ob::State* s) {
  const RobotState& r = in.robot;
  if (robot.kind == RobotKind::kUnicycle) {
    auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(kPose);
    se2->setXY(r.x_m, r.y_m);
    se2->setYaw(r.theta_rad);
    realValues(s, kSpeed)[0] = r.v_mps;
  } else {
    double* p = realValues(s, kPose);
    double* v = realValues(s, kSpeed);
    p[0] = r.x_m;
    p[1] = r.y_m;
    v[0] = r.vx_mps;
    v[1] = r.vy_mps;
  }
  realValues(s, kTime)[0] = r.t_s;
  double* budget = realValues(s, kBudget);
  budget[0] = in.risk;
  budget[1] = in.effort;
  budget[2] = in.last.t1_s;
  budget[3] = in.last.t2_s;
  budget[4] = in.last.p1_m.x();
  budget[5] = in.last.p1_m.y();
  budget[6] = in.last.p2_m.x();
  budget[7] = in.last.p2_m.y();
  budget[8] = in.last.slack_m;
  budget[9] = std::min(in.contingency, kNoContingency);
}

namespace {

// The control effort after `effort`: u's inputs over their limits, squared, for duration_s.
double effortAfter(const RobotOptions& robot, double effort, const RobotControl& u,
                   double duration_s) {
  const double u1_max =
      robot.kind == RobotKind::kUnicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
  return effort + duration_s * ((u.u0 * u.u0) / (robot.max_accel_mps2 * robot.max_accel_mps2) +
                                (u.u1 * u.u1) / (u1_max * u1_max));
}

// Whether a sub-step leaves the map or its disc of radius_m (inflated by the caller) meets a
// static obstacle.
bool hitsStatic(const Problem& problem, const std::vector<RobotState>& samples, double radius_m) {
  for (const RobotState& s : samples) {
    const Eigen::Vector2d p = s.position();
    if (!problem.world->inBounds(p) || problem.world->world().inCollision(p, radius_m)) return true;
  }
  return false;
}

// The robot's position at time t (linear between the samples around it), from p1 at t1.
Eigen::Vector2d positionAt(const Eigen::Vector2d& p1, double t1,
                           const std::vector<RobotState>& samples, double t) {
  Eigen::Vector2d prev = p1;
  double prev_t = t1;
  for (const RobotState& s : samples) {
    if (s.t_s >= t - 1e-12) {
      const double a = s.t_s > prev_t ? (t - prev_t) / (s.t_s - prev_t) : 0.0;
      return Eigen::Vector2d(prev + a * (s.position() - prev));
    }
    prev = s.position();
    prev_t = s.t_s;
  }
  return prev;
}

// The chance-constraint interval [t1, t2] (midpoint tm) of a step from p1 through `samples`,
// `gap` the travel between samples.
RobotInterval intervalOf(const Eigen::Vector2d& p1, const std::vector<RobotState>& samples,
                         double t1, double t2, double tm, double gap) {
  RobotInterval iv;
  iv.t1_s = t1;
  iv.t2_s = t2;
  iv.p1_m = p1;
  iv.p2_m = positionAt(p1, t1, samples, t2);
  iv.p_mid_m = positionAt(p1, t1, samples, tm);
  // The largest distance from the midpoint position and from the even-speed chord over the
  // samples, plus the travel between samples.
  iv.travel_m = (iv.p1_m - iv.p_mid_m).norm();
  iv.slack_m = 0.0;
  for (const RobotState& s : samples) {
    if (s.t_s > t2 + 1e-12) break;
    iv.travel_m = std::max(iv.travel_m, (s.position() - iv.p_mid_m).norm());
    const double f = (s.t_s - t1) / (t2 - t1);
    iv.slack_m = std::max(iv.slack_m, (s.position() - (iv.p1_m + f * (iv.p2_m - iv.p1_m))).norm());
  }
  iv.travel_m += gap;
  iv.slack_m += gap;
  return iv;
}

// Charges the crowd's risk over [t1, t2] to `to` (and, at the committed segment's end, its
// contingency); the interval's bound and the instant estimate at its midpoint into the outputs.
void chargeInterval(const Problem& problem, const FullState& from,
                    const std::vector<RobotState>& samples, double t1, double t2, double gap,
                    FullState* to, double* interval_risk, double* instant_estimate) {
  const double tm = 0.5 * (t1 + t2);
  const RobotInterval iv = intervalOf(from.robot.position(), samples, t1, t2, tm, gap);
  const double r = problem.risk->intervalRisk(iv, from.last, &to->last);
  to->risk = from.risk + r;
  // Commit mode: past the committed segment the bounds only enter the cost; the sum is capped
  // below the blocked marker (a plan whose tail sums to 1.5 is as bad as it gets).
  if (problem.committing()) to->risk = std::min(to->risk, 0.75 * kInvalidRisk);
  // At the committed segment's end: the risk so far plus braking from there (the contingency
  // that stands in for whatever the plan does next; stateValid).
  if (problem.committing() && std::abs(to->robot.t_s - problem.t_commit) <= 1e-6 &&
      to->robot.t_s < problem.t_end - 1e-9)
    to->contingency = std::min(kNoContingency, to->risk + brakingRiskFrom(problem, *to));
  if (interval_risk) *interval_risk = r;
  if (instant_estimate) *instant_estimate = problem.risk->instantRisk(tm, iv.p_mid_m);
}

}  // namespace

FullState stepState(const Problem& problem, const FullState& from, const RobotControl& u_in,
                    double duration_s, double* interval_risk, double* instant_estimate) {
  const PlannerOptions& opt = *problem.options;
  const RobotOptions& robot = opt.robot;
  const RobotControl u = clampControl(robot, u_in);
  thread_local std::vector<RobotState> samples;
  FullState to;
  to.robot = propagate(robot, from.robot, u, duration_s, opt.integration_step_s, &samples);
  to.effort = effortAfter(robot, from.effort, u, duration_s);
  to.risk = from.risk;
  to.last = from.last;
  to.contingency = from.contingency;
  if (interval_risk) *interval_risk = 0.0;
  if (instant_estimate) *instant_estimate = 0.0;
  if (from.blocked) {
    to.risk = kInvalidRisk;
    to.blocked = true;
    return to;
  }
  // Static obstacles and map bounds at every sub-step, the disc inflated by half the largest
  // sub-step travel so that nothing is missed between sub-steps.
  const double h = samples.size() > 0 ? duration_s / static_cast<double>(samples.size()) : 0.0;
  const double gap = 0.5 * robot.max_speed_mps * h;
  if (hitsStatic(problem, samples, robot.radius_m + gap)) {
    to.risk = kInvalidRisk;
    to.blocked = true;
    return to;
  }
  // The chance-constraint interval: [t1, t2] cut to the horizon; nothing after it is promised.
  const double t1 = from.robot.t_s, t2 = std::min(to.robot.t_s, problem.t_end);
  if (t2 > t1 + 1e-12 && problem.risk->size() > 0)
    chargeInterval(problem, from, samples, t1, t2, gap, &to, interval_risk, instant_estimate);
  return to;
}

double appearanceExposure(const Problem& problem, const RobotState& a, const RobotState& b) {
  const PlannerOptions& opt = *problem.options;
  if (problem.appearances == nullptr || !(opt.appearance.weight_s > 0.0)) return 0.0;
  const double dt = std::min(b.t_s, problem.t_end) - a.t_s;
  if (!(dt > 0.0)) return 0.0;
  const double v = std::max(a.speed(), b.speed());
  // Contact distance, what a walker covers in the reaction time, the robot's braking distance.
  const double reach = opt.robot.radius_m + opt.risk.pedestrian_radius_m +
                       opt.appearance.pedestrian_speed_mps * opt.appearance.reaction_s +
                       0.5 * v * v / opt.robot.max_accel_mps2;
  return dt * problem.appearances->rate(0.5 * (a.position() + b.position()), reach);
}

double proximityExposure(const Problem& problem, const RobotState& a, const RobotState& b) {
  const PlannerOptions& opt = *problem.options;
  if (!(opt.proximity.weight_s > 0.0) || problem.risk == nullptr) return 0.0;
  const double t_end = std::min(b.t_s, problem.t_end);
  const double dt = t_end - a.t_s;
  if (!(dt > 0.0)) return 0.0;
  const double tm = 0.5 * (a.t_s + t_end);
  const Eigen::Vector2d p = 0.5 * (a.position() + b.position());
  const double contact = opt.robot.radius_m + opt.risk.pedestrian_radius_m;
  double sum = 0.0;
  for (std::size_t i = 0; i < problem.risk->size(); ++i) {
    const double gap = (p - problem.risk->meanAt(i, tm)).norm() - contact;
    sum += std::exp(-std::max(0.0, gap) / opt.proximity.range_m);
  }
  return dt * sum;
}

double brakingRiskFrom(const Problem& problem, const FullState& s) {
  const PlannerOptions& opt = *problem.options;
  const double step = opt.propagation_step_s;
  FullState x = s;
  x.risk = 0.0;
  double sum = 0.0;
  // Until the robot stands (passive safety: a pedestrian who walks into the standing robot is
  // not a collision the robot caused) or the horizon ends.
  while (x.robot.t_s < problem.t_end - 1e-9 && x.robot.speed() > 1e-6) {
    RobotControl u = brakingControl(opt.robot, x.robot);
    if (opt.robot.kind == RobotKind::kDoubleIntegrator &&
        x.robot.speed() <= opt.robot.max_accel_mps2 * step)
      u = {-x.robot.vx_mps / step, -x.robot.vy_mps / step};
    double r = 0.0;
    x = stepState(problem, x, u, step, &r);
    if (x.blocked) return std::numeric_limits<double>::infinity();
    sum += r;
  }
  return sum;
}

bool stateValid(const Problem& problem, const FullState& s) {
  if (s.blocked || !s.robot.finite()) return false;
  const double t = s.robot.t_s;
  if (!problem.committing() || t <= problem.t_commit + 1e-9) {
    if (!(s.risk <= problem.options->delta)) return false;
  }
  // The executed part: what the loop charges against its allocation.
  if (t <= problem.t_executed + 1e-9 && !(s.risk <= problem.options->executed_delta)) return false;
  const Eigen::Vector2d p = s.robot.position();
  if (!problem.world->inBounds(p)) return false;
  if (problem.world->world().inCollision(p, problem.options->robot.radius_m)) return false;
  // Commit mode, past the committed segment: a contingency within delta from its end, braking
  // or the rest of this plan (the next cycle then has a move within budget under these
  // predictions: the braking, or this plan's continuation).
  if (problem.committing() && t > problem.t_commit + 1e-9)
    return s.contingency <= problem.options->delta || s.risk <= problem.options->delta;
  return true;
}

void RiskPropagator::propagate(const ob::State* state, const oc::Control* control, double duration,
                               ob::State* result) const {
  const RobotOptions& robot = problem_.options->robot;
  FullState from;
  readState(robot, state, &from);
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  const FullState to = stepState(problem_, from, {u[0], u[1]}, duration);
  writeState(robot, to, result);
}

bool ChanceConstraintChecker::isValid(const ob::State* state) const {
  FullState s;
  readState(problem_.options->robot, state, &s);
  return stateValid(problem_, s);
}

RiskTimeObjective::RiskTimeObjective(const ob::SpaceInformationPtr& si, const Problem& problem)
    : ob::OptimizationObjective(si), problem_(problem) {
  description_ = "risk + time + effort with a distance-to-goal potential";
  // Never "good enough": an anytime planner keeps improving until its budget ends.
  setCostThreshold(ob::Cost(-1.0));
}

double RiskTimeObjective::potential(const FullState& s) const {
  return problem_.toGoal(s.robot.position()) / problem_.options->robot.max_speed_mps;
}

ob::Cost RiskTimeObjective::stateCost(const ob::State*) const { return ob::Cost(0.0); }

ob::Cost RiskTimeObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const RobotOptions& robot = problem_.options->robot;
  FullState a, b;
  readState(robot, s1, &a);
  readState(robot, s2, &b);
  const PlannerOptions& opt = *problem_.options;
  double c = opt.risk_weight * (b.risk - a.risk) + (b.robot.t_s - a.robot.t_s) +
             opt.effort_weight * (b.effort - a.effort) + potential(b) - potential(a);
  if (problem_.appearances != nullptr)
    c += opt.appearance.weight_s * appearanceExposure(problem_, a.robot, b.robot);
  if (opt.proximity.weight_s > 0.0)
    c += opt.proximity.weight_s * proximityExposure(problem_, a.robot, b.robot);
  return ob::Cost(std::max(0.0, c));
}

GoalOrHorizon::GoalOrHorizon(const ob::SpaceInformationPtr& si, const Problem& problem)
    : ob::GoalSampleableRegion(si), problem_(problem) {
  setThreshold(0.0);
}

double GoalOrHorizon::distanceGoal(const ob::State* st) const {
  FullState s;
  readState(problem_.options->robot, st, &s);
  if (s.robot.t_s >= problem_.t_end - 1e-9) return 0.0;
  // Either way out of the problem, in metres: the goal region's distance, or the time still to
  // survive until the horizon at full speed. Zero exactly on the goal or horizon, as before; an
  // approximate solution (SST keeps the node of least distance) is then the one that gets
  // closest to either: the longest-lived plan, not only the one of most progress, since a plan
  // that ends early leaves the robot where the next cycle may find nothing within delta.
  const double to_goal =
      (s.robot.position() - problem_.goal.position_m).norm() <= problem_.goal.tolerance_m
          ? 0.0
          : std::max(1e-9, problem_.toGoal(s.robot.position()) - problem_.goal.tolerance_m);
  const double to_horizon =
      problem_.options->robot.max_speed_mps * std::max(0.0, problem_.t_end - s.robot.t_s);
  return std::min(to_goal, to_horizon);
}

bool GoalOrHorizon::isSatisfied(const ob::State* st) const { return isSatisfied(st, nullptr); }

bool GoalOrHorizon::isSatisfied(const ob::State* st, double* distance) const {
  const double d = distanceGoal(st);
  if (distance) *distance = d;
  const bool ok = d <= 0.0;
  if (ok && problem_.first_solution_ms.load() < 0.0) {
    const double ms = problem_.clock->elapsedMs();
    problem_.first_solution_ms.store(ms);
  }
  return ok;
}

void GoalOrHorizon::sampleGoal(ob::State* st) const {
  const RobotOptions& robot = problem_.options->robot;
  FullState s;
  const double r = problem_.goal.tolerance_m * std::sqrt(rng_.uniform01());
  const double a = rng_.uniformReal(-M_PI, M_PI);
  s.robot.x_m = problem_.goal.position_m.x() + r * std::cos(a);
  s.robot.y_m = problem_.goal.position_m.y() + r * std::sin(a);
  s.robot.theta_rad = rng_.uniformReal(-M_PI, M_PI);
  s.robot.v_mps = rng_.uniformReal(0.0, robot.max_speed_mps);
  s.robot.vx_mps = s.robot.v_mps * std::cos(s.robot.theta_rad);
  s.robot.vy_mps = s.robot.v_mps * std::sin(s.robot.theta_rad);
  s.robot.t_s = rng_.uniformReal(problem_.t_start, problem_.t_end);
  writeState(robot, s, st);
}

}  // namespace covnav::planner::detail
