#include "covnav/scenarios/closed_loop/runner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/prediction/folders.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/plan_once.h"
#include "crowd_motion.h"
#include "tracker_model.h"

namespace covnav::scenarios {

using navigation::ClosestApproach;
using navigation::closestApproach;
using navigation::NavigationCycle;
using navigation::NavigationLoop;
using navigation::NavigationLoopOptions;
using navigation::positionAt;

std::string pedestrianMotionName(PedestrianMotion motion) {
  switch (motion) {
    case PedestrianMotion::kReplay:
      return "replay";
    case PedestrianMotion::kReactive:
      return "reactive";
    case PedestrianMotion::kSampled:
      return "sampled";
  }
  return "?";
}

PedestrianMotion parsePedestrianMotion(const std::string& name) {
  for (auto m :
       {PedestrianMotion::kReplay, PedestrianMotion::kReactive, PedestrianMotion::kSampled})
    if (pedestrianMotionName(m) == name) return m;
  throw Error("unknown pedestrian motion '" + name.substr(0, 40) +
              "' (known: replay, reactive, sampled)");
}

std::string episodeStatusName(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kSuccess:
      return "success";
    case EpisodeStatus::kCollision:
      return "collision";
    case EpisodeStatus::kTimeout:
      return "timeout";
    case EpisodeStatus::kLeftMap:
      return "left_map";
    case EpisodeStatus::kError:
      return "error";
  }
  return "?";
}

EpisodeStatus parseEpisodeStatus(const std::string& name) {
  for (auto s : {EpisodeStatus::kSuccess, EpisodeStatus::kCollision, EpisodeStatus::kTimeout,
                 EpisodeStatus::kLeftMap, EpisodeStatus::kError})
    if (episodeStatusName(s) == name) return s;
  throw Error("unknown episode status '" + name.substr(0, 40) + "'");
}

std::string ClosedLoopOptions::validate() const {
  std::ostringstream os;
  // The planner's, the period's and the budget's rules are the loop's (one rule, one place).
  NavigationLoopOptions loop;
  loop.planner = planner;
  loop.period_s = replan_period_s;
  loop.risk_budget = risk_budget;
  loop.budget_pace = budget_pace;
  loop.budget_plan_delta = budget_plan_delta;
  loop.controller = controller;
  const std::string p = loop.validate();
  if (!p.empty())
    os << p;
  else if (predictor.empty())
    os << "no predictor given";
  else if (!(watch_s >= 0.0 && watch_s <= 600.0))
    os << "the watch before a drive must be in [0, 600] s, got " << watch_s;
  else if (!(control_step_s > 0.0 && control_step_s <= replan_period_s))
    os << "the control step must be in (0, replanning period], got " << control_step_s;
  else if (!(time_limit_factor >= 1.0 && time_limit_factor <= 100.0))
    os << "the time limit factor must be in [1, 100], got " << time_limit_factor;
  else if (!(oracle_sigma_m > 0.0 && oracle_sigma_m <= 1.0))
    os << "the oracle's sigma must be in (0, 1] m, got " << oracle_sigma_m;
  else if (!(stopped_speed_mps >= 0.0 && stopped_speed_mps < 1.0))
    os << "the stopped speed must be in [0, 1) m/s, got " << stopped_speed_mps;
  else if (const std::string t = tracker.validate(); !t.empty())
    os << t;
  else if (tracker.active() && readsTheReplayedFuture(predictor))
    os << "the oracle sees the future, not a tracker's output: no tracker with it";
  return os.str();
}

ClosedLoopOptions closedLoopOptionsFor(const Scenario& s) {
  ClosedLoopOptions o;
  o.predictor = s.predictor;
  o.model_set = s.model_set;
  o.planner = s.planner;
  o.planner.robot = s.robot;
  o.risk_budget = s.risk_budget;
  o.budget_pace = s.budget_pace;
  o.budget_plan_delta = s.budget_plan_delta;
  o.controller = s.controller;
  o.tracker = s.tracker;
  return o;
}

std::string recordedRiskModel(const ClosedLoopOptions& o) {
  if (o.controller.name != "planner") return "none";
  std::string name = o.planner.risk.modelName();
  if (planner::makeRiskModel(o.planner.risk)->usesTemporalModel() &&
      o.planner.risk.temporal != planner::TemporalModel::kAny)
    name += " " + o.planner.risk.temporalName();
  if (o.risk_budget > 0.0) {
    name += " per-drive";
    // A plan delta (the default since session 19) is named: the rows made before it, and with
    // 0, held the whole plan within the allocation.
    if (o.budget_plan_delta > 0.0) {
      std::ostringstream plan;
      plan << " plan " << o.budget_plan_delta;
      name += plan.str();
    }
    // A pace other than the default is a row of its own (the default spends all that is left).
    if (o.budget_pace != navigation::RiskBudget::kDefaultPace) {
      std::ostringstream pace;
      pace << " pace " << o.budget_pace;
      name += pace.str();
    }
  }
  // What an online predictor watched before the drive (the same label for any predictor, so that
  // a row says how it was run; one that does not learn is unchanged by it).
  if (o.watch_s > 0.0) {
    std::ostringstream watch;
    watch << " watch " << o.watch_s << "s";
    name += watch.str();
  }
  if (o.reveal_each_step) name += " each-step";
  return name;
}

namespace {

/// FNV-1a of the scenario name mixed with the seed and episode index (splitmix64 finaliser):
/// stable across platforms and runs.
std::uint64_t episodeSeed(std::uint32_t seed, const std::string& name, std::size_t episode) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ULL;
  std::uint64_t z = h ^ (static_cast<std::uint64_t>(seed) << 32) ^ episode;
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The knots of a point moving linearly between them, cut at time t_cut (the position at
/// t_cut closes the list); empty when the motion starts after t_cut.
void cutAt(double t_cut, std::vector<double>* t_s, std::vector<Eigen::Vector2d>* p_m) {
  if (t_s->empty() || t_s->back() <= t_cut) return;
  if (t_s->front() > t_cut) {
    t_s->clear();
    p_m->clear();
    return;
  }
  const Eigen::Vector2d end = positionAt(*t_s, *p_m, t_cut);
  std::size_t k = 0;
  while (k < t_s->size() && (*t_s)[k] < t_cut) ++k;
  t_s->resize(k);
  p_m->resize(k);
  t_s->push_back(t_cut);
  p_m->push_back(end);
}

RobotSample sampleOf(const planner::RobotState& s, const planner::RobotOptions& robot) {
  RobotSample r;
  r.t_s = s.t_s;
  r.x_m = s.x_m;
  r.y_m = s.y_m;
  r.v_mps = s.speed();
  r.theta_rad = robot.kind == planner::RobotKind::kUnicycle ? s.theta_rad
                : r.v_mps > 1e-9                            ? std::atan2(s.vy_mps, s.vx_mps)
                                                            : 0.0;
  return r;
}

bool braking(planner::PlanStatus s) {
  return s == planner::PlanStatus::kFallback || s == planner::PlanStatus::kInfeasible ||
         s == planner::PlanStatus::kTimeout;
}

}  // namespace

ClosedLoopRunner::ClosedLoopRunner(Scenario scenario, ClosedLoopOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  const std::string problem = options_.validate();
  if (!problem.empty()) throw Error("closed loop: " + problem);
  const bool recorded = scenario_.crowd.kind == CrowdSource::Kind::kRecorded;
  if (readsTheReplayedFuture(options_.predictor) && options_.motion != PedestrianMotion::kReplay)
    throw Error("closed loop: " + options_.predictor +
                " knows the future of replayed pedestrians only (motion " +
                pedestrianMotionName(options_.motion) + ")");
  if (options_.predictor == kNoPredictorName && options_.motion == PedestrianMotion::kSampled)
    throw Error("closed loop: sampled pedestrians need a predictor to sample from (not 'none')");
  if (options_.predictor != kNoPredictorName && options_.predictor != FuturePredictor::kName)
    if (const std::string problem = modelSetProblem(scenario_, options_.model_set);
        !problem.empty())
      throw Error("closed loop: " + problem);
  crowd_ = loadCrowd(scenario_, recorded ? options_.data_root : std::string());
  checkEpisodeTimes(scenario_, crowd_, static_cast<std::size_t>(-1), -1.0,
                    options_.time_limit_factor);
  world_ =
      std::make_unique<planner::PlanningWorld>(scenario_.lo_m, scenario_.hi_m, scenario_.obstacles);
  const std::string set =
      options_.model_set.empty() ? defaultModelSet(scenario_) : options_.model_set;
  if (options_.predictor == FuturePredictor::kName)
    predictor_ = std::make_unique<FuturePredictor>(options_.oracle_sigma_m);
  else
    predictor_ = makeLoopPredictor(options_.predictor, options_.models_dir, set,
                                   predictorOptionsFor(options_.planner.risk));
}

ClosedLoopRunner::~ClosedLoopRunner() = default;

namespace {

/// One control step of the robot: its path (the RK4 sub-steps, linear between them), the states
/// at that path's knots and the state at the step's end.
struct StepMotion {
  detail::RobotMotion rm;
  std::vector<planner::RobotState> knots;  ///< the states at rm's knots
  planner::RobotState next;
};

StepMotion propagateStep(const planner::RobotOptions& robot, const planner::RobotState& s,
                         const planner::RobotControl& u, double dt, double integration_step_s) {
  StepMotion m;
  std::vector<planner::RobotState> samples;
  m.next = planner::propagate(robot, s, u, dt, integration_step_s, &samples);
  m.rm.t_s.push_back(s.t_s);
  m.rm.p_m.push_back(s.position());
  m.knots = {s};
  for (const auto& q : samples) {
    if (q.t_s <= m.rm.t_s.back() + 1e-12) continue;
    m.rm.t_s.push_back(q.t_s);
    m.rm.p_m.push_back(q.position());
    m.knots.push_back(q);
  }
  m.rm.v_start_mps = {s.vx_mps, s.vy_mps};
  return m;
}

/// The first instant of contact (not the deepest) of a robot path and a pedestrian path whose
/// closest approach, at ca_t_s, is below contact_m: bisection on the segments from t0_s.
double firstContact(const std::vector<double>& robot_t, const std::vector<Eigen::Vector2d>& robot_p,
                    const detail::PedestrianPath& p, double t0_s, double ca_t_s, double contact_m) {
  double lo_t = p.t_s.front() > t0_s ? p.t_s.front() : t0_s;
  double hi_t = ca_t_s;
  auto gap = [&](double tq) {
    return (positionAt(robot_t, robot_p, tq) - positionAt(p.t_s, p.p_m, tq)).norm();
  };
  if (gap(lo_t) < contact_m) return lo_t;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo_t + hi_t);
    (gap(mid) < contact_m ? hi_t : lo_t) = mid;
  }
  return hi_t;
}

/// The robot's state at t_stop inside a step (linear between the RK4 sub-steps, as the contact
/// check sees it).
planner::RobotState stateInsideStep(const StepMotion& m, double t_stop) {
  const auto& rm = m.rm;
  std::size_t j = 1;
  while (j + 1 < rm.t_s.size() && rm.t_s[j] < t_stop) ++j;
  const planner::RobotState& q0 = m.knots[j - 1];
  const planner::RobotState& q1 = m.knots[std::min(j, m.knots.size() - 1)];
  const double span = q1.t_s - q0.t_s;
  const double a = span > 0.0 ? std::clamp((t_stop - q0.t_s) / span, 0.0, 1.0) : 0.0;
  planner::RobotState at_end = q0;
  const Eigen::Vector2d p_end = positionAt(rm.t_s, rm.p_m, t_stop);
  at_end.x_m = p_end.x();
  at_end.y_m = p_end.y();
  at_end.v_mps = q0.v_mps + a * (q1.v_mps - q0.v_mps);
  at_end.vx_mps = q0.vx_mps + a * (q1.vx_mps - q0.vx_mps);
  at_end.vy_mps = q0.vy_mps + a * (q1.vy_mps - q0.vy_mps);
  at_end.theta_rad = q0.theta_rad + a * std::remainder(q1.theta_rad - q0.theta_rad, 2 * M_PI);
  at_end.t_s = t_stop;
  return at_end;
}

/// The earliest events of one control step: the goal reached, a static contact, the map left,
/// a pedestrian's first contact (infinity: none), and where the step stops.
struct StepEvents {
  double t_goal = std::numeric_limits<double>::infinity();
  double t_static = std::numeric_limits<double>::infinity();
  double t_left = std::numeric_limits<double>::infinity();
  double t_hit = std::numeric_limits<double>::infinity();
  int hit_agent = -1;
  double t_stop = 0.0;  ///< the first event, else the step's end
};

/// One closed-loop episode (ClosedLoopRunner::run), driven cycle by cycle: each cycle observes,
/// predicts and plans (NavigationLoop), then executes its plan control step by control step
/// with the checks of the runner's contract.
class EpisodeDrive final {
 public:
  EpisodeDrive(const Scenario& scenario, const ClosedLoopOptions& options, const core::Scene& crowd,
               const planner::PlanningWorld& world, prediction::Predictor* predictor,
               std::size_t index);
  EpisodeResult drive();

 private:
  void startResult();
  NavigationLoopOptions loopOptions();
  void makeLoop(prediction::Predictor* predictor, const NavigationLoopOptions& lo);
  void prepareCrowd();
  void watchBefore(const core::Scene& episode_crowd);
  bool cycleOnce();
  CycleRecord cycleRecord(const NavigationCycle& c, double t);
  void traceCycle(const NavigationCycle& c, const CycleRecord& rec, double t);
  void step(const NavigationCycle& c, const planner::CrowdRisk* crowd_risk, double plan_end,
            double cycle_end, CycleRecord& rec, double& unplanned_bound);
  void traceFirstFrame(const std::vector<detail::PedestrianPath>& peds, double tc);
  StepEvents stepEvents(const detail::RobotMotion& rm,
                        const std::vector<detail::PedestrianPath>& peds, double tc, double dt);
  void stepRisk(const detail::RobotMotion& rm, const planner::CrowdRisk* crowd_risk, double tc,
                double t_stop, double plan_end, CycleRecord& rec, double& unplanned_bound) const;
  void endAtEvent(const StepMotion& m, const StepEvents& ev);
  void finish();
  void record(const planner::RobotState& st, const std::vector<detail::PedestrianPath>& peds,
              double t);
  Eigen::Vector2d robotAt(double tq) const;

  const Scenario& scenario_;
  const ClosedLoopOptions& options_;
  const core::Scene& crowd_;
  const planner::PlanningWorld& world_;
  const std::size_t index_;
  const Episode& e_;
  const planner::RobotOptions& robot_;
  const std::uint64_t seed_;
  std::mt19937_64 rng_;
  EpisodeResult r_;
  std::optional<detail::TrackerModel> tracker_;
  std::unique_ptr<NavigationLoop> loop_;
  core::Scene replaced_crowd_;
  std::unique_ptr<detail::CrowdMotion> motion_;
  NavigationLoop::FutureLookup future_;
  double keep_s_ = 0.0;  ///< history the tracker keeps
  planner::RobotState s_;
  planner::PlanGoal goal_;
  double t_end_ = 0.0;
  double contact_m_ = 0.0;
  planner::CrowdRiskOptions risk_options_;
  std::vector<Eigen::Vector2d> velocities_;
  double union_bound_ = 0.0;
  bool ended_ = false;
  /// When a cycle first observed each agent, and the robot's speed then.
  std::map<int, std::pair<double, double>> first_seen_;
};

EpisodeDrive::EpisodeDrive(const Scenario& scenario, const ClosedLoopOptions& options,
                           const core::Scene& crowd, const planner::PlanningWorld& world,
                           prediction::Predictor* predictor, std::size_t index)
    : scenario_(scenario),
      options_(options),
      crowd_(crowd),
      world_(world),
      index_(index),
      e_(scenario.episodes[index]),
      robot_(options.planner.robot),
      seed_(episodeSeed(options.seed, scenario.name, index)) {
  planner::restartRandomSeed(static_cast<std::uint32_t>(seed_ >> 33) | 1u);
  rng_.seed(seed_);
  startResult();
  const NavigationLoopOptions lo = loopOptions();
  // History the tracker keeps: the predictor's window plus the largest gap it interpolates over.
  keep_s_ = lo.prediction_dt_s * lo.history_steps + 2.5;
  makeLoop(predictor, lo);
  prepareCrowd();
  s_ = episodeStartState(scenario_, index_, e_.start_time_s);
  goal_ = {e_.goal_m, scenario_.goal_tolerance_m};
  t_end_ = e_.start_time_s + r_.time_limit_s;
  contact_m_ = robot_.radius_m + options_.planner.risk.pedestrian_radius_m;
  risk_options_ = options_.planner.risk;
  risk_options_.robot_radius_m = robot_.radius_m;  // as the planner does
  velocities_ = {Eigen::Vector2d(s_.vx_mps, s_.vy_mps)};
  r_.robot.push_back(sampleOf(s_, robot_));
}

/// The episode's fields known before it runs.
void EpisodeDrive::startResult() {
  EpisodeResult& r = r_;
  r.scenario = scenario_.name;
  r.recorded = scenario_.crowd.kind == CrowdSource::Kind::kRecorded;
  r.episode = index_;
  r.replaces_agent = e_.replaces_agent;
  r.predictor = options_.predictor;
  r.risk_model = recordedRiskModel(options_);
  r.oracle = isOracleLoopPredictor(options_.predictor);
  r.motion = pedestrianMotionName(options_.motion);
  r.tracker = options_.tracker.describe();
  // The set model promises alpha per agent and grid instant instead of delta per plan.
  const planner::RiskPromise promise = planner::makeRiskModel(options_.planner.risk)->promise();
  r.controller = options_.controller.name;
  r.has_promise = promise != planner::RiskPromise::kNone &&
                  options_.predictor != kNoPredictorName && r.controller == "planner";
  if (r.has_promise && promise == planner::RiskPromise::kPerPlan) r.delta = options_.planner.delta;
  if (r.has_promise && options_.risk_budget > 0.0) r.delta = r.risk_budget = options_.risk_budget;
  r.start_time_s = e_.start_time_s;
  r.straight_line_m = (e_.goal_m - e_.start_m).norm();
  r.time_limit_s = options_.time_limit_factor * r.straight_line_m / robot_.max_speed_mps;
}

/// The loop's options; makes the tracker (which holds tracks longer).
NavigationLoopOptions EpisodeDrive::loopOptions() {
  NavigationLoopOptions lo;
  lo.planner = options_.planner;
  lo.period_s = options_.replan_period_s;
  lo.risk_budget = options_.risk_budget;
  lo.budget_pace = options_.budget_pace;
  lo.budget_plan_delta = options_.budget_plan_delta;
  lo.controller = options_.controller;
  lo.track_noise_m = options_.tracker.inflate_m;
  lo.reveal_each_step = options_.reveal_each_step;
  // A tracker holds an agent for one step of its own rate (biwi_eth: 0.667 s).
  lo.presence_s = std::max(lo.prediction_dt_s, crowd_.dt_s) + 1e-6;
  // Through a tracker: its newest detection is its latency older, and a track is held through
  // two missed detections.
  if (options_.tracker.active()) {
    tracker_.emplace(options_.tracker, seed_ ^ 0x7472616b6572ULL, crowd_.dt_s);
    lo.presence_s +=
        tracker_->extraHistoryS() + (options_.tracker.dropout > 0.0 ? 2.0 * crowd_.dt_s : 0.0);
  }
  return lo;
}

void EpisodeDrive::makeLoop(prediction::Predictor* predictor, const NavigationLoopOptions& lo) {
  // An online-adaptive predictor starts every episode fresh and learns from what that episode
  // reveals (so an episode's result does not depend on the episodes run before it).
  auto* online = dynamic_cast<prediction::OnlinePredictor*>(predictor);
  if (online != nullptr) online->reset();
  loop_ = online != nullptr ? std::make_unique<NavigationLoop>(world_, online, lo)
                            : std::make_unique<NavigationLoop>(world_, predictor, lo);
}

/// What the robot watched before the drive (ClosedLoopOptions::watch_s): the recording's tracks
/// at every replanning period of the watch_s seconds before the start, from the earliest on.
void EpisodeDrive::watchBefore(const core::Scene& episode_crowd) {
  if (!(options_.watch_s > 0.0)) return;
  const auto past = detail::makeCrowdMotion(PedestrianMotion::kReplay, episode_crowd,
                                            e_.start_time_s, scenario_.obstacles);
  const double period = options_.replan_period_s;
  const auto steps = static_cast<int>(std::floor(options_.watch_s / period + 1e-9));
  for (int k = steps; k >= 1; --k) {
    const double t = e_.start_time_s - k * period;
    loop_->watch(past->tracks(t, keep_s_), t);
  }
}

/// The episode's crowd (without a replaced pedestrian), what the robot knew of the place before
/// the drive, and the crowd's motion.
void EpisodeDrive::prepareCrowd() {
  // The replace-a-pedestrian protocol: the replaced pedestrian leaves the crowd.
  if (e_.replaces_agent >= 0) {
    replaced_crowd_ = crowd_;
    auto& agents = replaced_crowd_.agents;
    const auto it = std::find_if(agents.begin(), agents.end(), [&](const core::AgentTrack& a) {
      return a.id == e_.replaces_agent;
    });
    if (it == agents.end())
      throw Error("scenario " + scenario_.path + ", episode " + std::to_string(index_) +
                  ": the replaced pedestrian " + std::to_string(e_.replaces_agent) +
                  " is not in the crowd");
    agents.erase(it);
  }
  const core::Scene& episode_crowd = e_.replaces_agent >= 0 ? replaced_crowd_ : crowd_;
  // What the robot knew of the place before the drive: where the tracks that began before it
  // began (the recording's past only), over the time since the recording's first sample.
  std::vector<Eigen::Vector2d> births;
  double first_s = e_.start_time_s;
  for (const auto& a : episode_crowd.agents) {
    if (a.t_s.empty() || a.t_s.front() >= e_.start_time_s) continue;
    births.push_back(a.p_world.front());
    first_s = std::min(first_s, a.t_s.front());
  }
  loop_->rememberAppearances(births, e_.start_time_s - first_s);
  watchBefore(episode_crowd);
  motion_ =
      detail::makeCrowdMotion(options_.motion, episode_crowd, e_.start_time_s, scenario_.obstacles);
  detail::CrowdMotion* motion = motion_.get();
  future_ = [motion](int id, double t) { return motion->futureOf(id, t); };
}

EpisodeResult EpisodeDrive::drive() {
  while (!ended_)
    if (!cycleOnce()) break;
  finish();
  return std::move(r_);
}

/// One cycle: observe, predict, plan, then execute the plan for one period. False when the
/// episode ended before the cycle's plan (the time limit, an error).
bool EpisodeDrive::cycleOnce() {
  const double t = s_.t_s;
  if (t >= t_end_ - 1e-9) {
    r_.status = EpisodeStatus::kTimeout;
    r_.message = "the goal was not reached within the time limit";
    return false;
  }
  NavigationCycle c;
  try {
    const detail::TrackerModel::RobotAt robot_at = [this](double tq) { return robotAt(tq); };
    c = tracker_ ? loop_->cycle(
                       tracker_->observe(motion_->tracks(t, keep_s_ + tracker_->extraHistoryS()), t,
                                         robot_at),
                       s_, goal_, future_)
                 : loop_->cycle(motion_->tracks(t, keep_s_), s_, goal_, future_);
  } catch (const Error& err) {
    r_.status = EpisodeStatus::kError;
    r_.message = err.what();
    return false;
  }
  motion_->beginCycle(t, c.predictions, risk_options_, rng_);
  for (const auto& a : c.observation.agents)
    first_seen_.emplace(a.id, std::make_pair(t, s_.speed()));
  std::unique_ptr<planner::CrowdRisk> crowd_risk;
  if (r_.has_promise && !c.predictions.empty())
    crowd_risk = std::make_unique<planner::CrowdRisk>(c.predictions, risk_options_);
  CycleRecord rec = cycleRecord(c, t);
  traceCycle(c, rec, t);

  // Execute the plan for one period, control step by control step. Past the plan's end (an
  // approximate plan that stops short) the robot brakes, and that part's risk is bounded here
  // as the planner bounds its steps (CrowdRisk::intervalRisk), so the promise covers all that
  // was executed.
  const double plan_end = c.plan.trajectory.size() > 1 ? c.plan.trajectory.back().t_s
                                                       : -std::numeric_limits<double>::infinity();
  double unplanned_bound = 0.0;
  // The next cycle comes after the period, or sooner when the plan runs out (an approximate
  // plan that stops short): the robot replans instead of braking blind.
  const double cycle_end = std::min(
      {t + options_.replan_period_s, t_end_, std::max(plan_end, t + options_.control_step_s)});
  while (s_.t_s < cycle_end - 1e-9 && !ended_)
    step(c, crowd_risk.get(), plan_end, cycle_end, rec, unplanned_bound);
  // The promise of what was executed (the loop's accounting, which a risk budget spends):
  // every plan step that began before execution stopped, and the braking past a plan's end.
  rec.risk_bound = loop_->settle(s_.t_s, unplanned_bound);
  // The set model: every agent's set at every grid instant the executed span was checked at.
  if (crowd_risk) rec.risk_bound += crowd_risk->setBound(t, s_.t_s);
  if (r_.has_promise) {
    union_bound_ += rec.risk_bound;
    r_.promised_risk_estimate = std::max(r_.promised_risk_estimate, rec.risk_estimate);
  }
  r_.cycle_log.push_back(rec);
  return true;
}

/// The cycle's record before execution; counts the cycle.
CycleRecord EpisodeDrive::cycleRecord(const NavigationCycle& c, double t) {
  CycleRecord rec;
  rec.t_s = t;
  rec.status = planner::planStatusName(c.plan.status);
  rec.pedestrians = static_cast<int>(c.observation.agents.size());
  rec.prediction_ms = c.prediction_ms;
  rec.planning_ms = c.plan.timings.total_ms;
  rec.refine_ms = c.plan.timings.refine_ms;
  rec.iterations = c.plan.iterations;
  rec.plan_risk = c.plan.risk_joint;
  rec.allocation = c.allocation;
  if (!c.plan.trajectory.empty())
    rec.plan_duration_s = c.plan.trajectory.back().t_s - c.plan.trajectory.front().t_s;
  ++r_.cycles;
  r_.revealed_predictions = static_cast<int>(loop_->revealedPredictions());
  if (braking(c.plan.status)) ++r_.fallback_cycles;
  return rec;
}

void EpisodeDrive::traceCycle(const NavigationCycle& c, const CycleRecord& rec, double t) {
  if (!options_.record_trace) return;
  EpisodeTrace::Cycle tc;
  tc.t_s = t;
  tc.status = rec.status;
  tc.risk_joint = c.plan.risk_joint;
  for (const auto& st : c.plan.trajectory) tc.plan.push_back(st.position());
  tc.predictions = c.predictions;
  r_.trace.cycles.push_back(std::move(tc));
}

/// One control step of the cycle's plan: the robot and the crowd move, then the step's events,
/// distance, risk and the episode's end if one came.
void EpisodeDrive::step(const NavigationCycle& c, const planner::CrowdRisk* crowd_risk,
                        double plan_end, double cycle_end, CycleRecord& rec,
                        double& unplanned_bound) {
  const double tc = s_.t_s;
  const double dt = std::min(options_.control_step_s, cycle_end - tc);
  const planner::RobotControl u = loop_->controlAt(c.plan, tc, s_);
  const StepMotion m = propagateStep(robot_, s_, u, dt, options_.planner.integration_step_s);
  const detail::RobotMotion& rm = m.rm;
  const auto peds = motion_->advance(tc, tc + dt, rm);
  if (options_.record_trace && r_.trace.steps.empty()) traceFirstFrame(peds, tc);
  const StepEvents ev = stepEvents(rm, peds, tc, dt);
  // Driven distance up to the end of the step (or the event).
  for (std::size_t i = 1; i < rm.t_s.size(); ++i) {
    if (rm.t_s[i - 1] >= ev.t_stop) break;
    const double b = std::min(rm.t_s[i], ev.t_stop);
    r_.path_length_m += (positionAt(rm.t_s, rm.p_m, b) - rm.p_m[i - 1]).norm();
  }
  stepRisk(rm, crowd_risk, tc, ev.t_stop, plan_end, rec, unplanned_bound);
  endAtEvent(m, ev);
  if (ended_ && ev.t_stop < tc + dt - 1e-12) {
    // The episode ended inside the step: the robot's state at that instant.
    r_.robot.push_back(sampleOf(stateInsideStep(m, ev.t_stop), robot_));
  } else {
    r_.robot.push_back(sampleOf(m.next, robot_));
  }
  s_ = m.next;
  velocities_.emplace_back(s_.vx_mps, s_.vy_mps);
  record(s_, peds, s_.t_s);
  if (ended_) {
    s_.t_s = ev.t_stop;
    s_.x_m = r_.robot.back().x_m;
    s_.y_m = r_.robot.back().y_m;
  }
}

/// The replay's first frame: everyone where the first step starts.
void EpisodeDrive::traceFirstFrame(const std::vector<detail::PedestrianPath>& peds, double tc) {
  EpisodeTrace::Step step;
  step.t_s = tc;
  step.robot = s_;
  for (const auto& p : peds) {
    if (p.t_s.front() > tc + 1e-9) continue;
    step.ids.push_back(p.id);
    step.positions.push_back(p.p_m.front());
  }
  r_.trace.steps.push_back(std::move(step));
}

/// Goal, static obstacles and pedestrians over the step, the earliest event first; updates the
/// clearance.
StepEvents EpisodeDrive::stepEvents(const detail::RobotMotion& rm,
                                    const std::vector<detail::PedestrianPath>& peds, double tc,
                                    double dt) {
  StepEvents ev;
  for (std::size_t i = 0; i < rm.t_s.size(); ++i) {
    if (!std::isfinite(ev.t_goal) && (rm.p_m[i] - goal_.position_m).norm() <= goal_.tolerance_m)
      ev.t_goal = rm.t_s[i];
    if (!std::isfinite(ev.t_static) && world_.world().inCollision(rm.p_m[i], robot_.radius_m))
      ev.t_static = rm.t_s[i];
    if (!std::isfinite(ev.t_left) && !world_.inBounds(rm.p_m[i])) ev.t_left = rm.t_s[i];
  }
  // Pedestrians are compared only up to the step's first other event (the goal reached, a
  // static contact, the map left): the episode ends there, and what the robot would have met
  // after it is neither a contact nor a clearance of this episode.
  const double t_event = std::min({ev.t_goal, ev.t_static, ev.t_left});
  std::vector<double> robot_t = rm.t_s;
  std::vector<Eigen::Vector2d> robot_p = rm.p_m;
  cutAt(t_event, &robot_t, &robot_p);
  for (const auto& path : peds) {
    detail::PedestrianPath p = path;
    cutAt(t_event, &p.t_s, &p.p_m);
    if (p.t_s.empty() || robot_t.empty()) continue;
    const ClosestApproach ca = closestApproach(robot_t, robot_p, p.t_s, p.p_m);
    if (!std::isfinite(ca.distance_m)) continue;
    r_.min_clearance_m = std::min(r_.min_clearance_m, ca.distance_m - contact_m_);
    if (ca.distance_m < contact_m_) {
      const double hit = firstContact(robot_t, robot_p, p, rm.t_s.front(), ca.t_s, contact_m_);
      if (hit < ev.t_hit) {
        ev.t_hit = hit;
        ev.hit_agent = p.id;
      }
    }
  }
  ev.t_stop = std::min({ev.t_goal, ev.t_static, ev.t_hit, ev.t_left, tc + dt});
  return ev;
}

/// The step's risk: the bound of braking past the plan's end, the largest instant estimate.
void EpisodeDrive::stepRisk(const detail::RobotMotion& rm, const planner::CrowdRisk* crowd_risk,
                            double tc, double t_stop, double plan_end, CycleRecord& rec,
                            double& unplanned_bound) const {
  if (crowd_risk == nullptr) return;
  if (tc >= plan_end - 1e-9) {
    const double t_mid = 0.5 * (tc + t_stop);
    const Eigen::Vector2d p_mid = positionAt(rm.t_s, rm.p_m, t_mid);
    double travel = 0.0;
    for (std::size_t i = 0; i < rm.t_s.size() && rm.t_s[i] <= t_stop + 1e-12; ++i)
      travel = std::max(travel, (rm.p_m[i] - p_mid).norm());
    travel = std::max(travel, (positionAt(rm.t_s, rm.p_m, t_stop) - p_mid).norm());
    unplanned_bound += crowd_risk->intervalRisk(tc, t_stop, p_mid, travel);
  }
  for (std::size_t i = 0; i < rm.t_s.size(); ++i) {
    if (rm.t_s[i] > t_stop + 1e-12) break;
    rec.risk_estimate = std::max(rec.risk_estimate, crowd_risk->instantRisk(rm.t_s[i], rm.p_m[i]));
  }
}

/// Ends the episode at the step's first event, if one came: a pedestrian contact, a static one,
/// the map left, the goal.
void EpisodeDrive::endAtEvent(const StepMotion& m, const StepEvents& ev) {
  const auto& rm = m.rm;
  EpisodeResult& r = r_;
  if (std::isfinite(ev.t_hit) && ev.t_hit <= std::min(ev.t_goal, ev.t_static)) {
    const double t_hit = ev.t_hit;
    r.status = EpisodeStatus::kCollision;
    r.collision = true;
    r.collision_agent = ev.hit_agent;
    r.collision_time_s = t_hit;
    // The robot's speed when the contact began (linear between sub-steps).
    std::size_t j = 1;
    while (j + 1 < rm.t_s.size() && rm.t_s[j] < t_hit) ++j;
    const double span = rm.t_s[j] - rm.t_s[j - 1];
    const double a = span > 0.0 ? std::clamp((t_hit - rm.t_s[j - 1]) / span, 0.0, 1.0) : 0.0;
    const double v_hit = m.knots[j - 1].speed() + a * (m.knots[j].speed() - m.knots[j - 1].speed());
    r.collision_robot_stopped = v_hit <= options_.stopped_speed_mps;
    const auto seen = first_seen_.find(ev.hit_agent);
    // Seen too late: from the first cycle that observed the pedestrian (a recording that
    // starts beside the robot), one replanning period of reaction plus full braking from the
    // robot's speed then would not have stopped the robot before the contact.
    r.collision_unobserved =
        seen == first_seen_.end() ||
        t_hit - seen->second.first <
            options_.replan_period_s + seen->second.second / robot_.max_accel_mps2 - 1e-9;
    std::ostringstream os;
    os << "pedestrian " << ev.hit_agent << " at t = " << t_hit << " s (robot "
       << (r.collision_robot_stopped ? "standing" : "moving") << ", " << v_hit << " m/s"
       << (r.collision_unobserved ? "; seen too late to stop for" : "") << ")";
    r.message = os.str();
    ended_ = true;
  } else if (std::isfinite(ev.t_static) && ev.t_static <= ev.t_goal) {
    r.status = EpisodeStatus::kCollision;
    r.static_collision = true;
    r.collision_time_s = ev.t_static;
    r.message = "static obstacle at t = " + std::to_string(ev.t_static) + " s";
    ended_ = true;
  } else if (std::isfinite(ev.t_left) && ev.t_left < ev.t_goal) {
    r.status = EpisodeStatus::kLeftMap;
    r.message = "the robot left the map at t = " + std::to_string(ev.t_left) + " s";
    ended_ = true;
  } else if (std::isfinite(ev.t_goal)) {
    r.status = EpisodeStatus::kSuccess;
    r.success = true;
    r.time_to_goal_s = ev.t_goal - e_.start_time_s;
    r.message = "goal reached";
    ended_ = true;
  }
}

/// The episode's totals: the promise, duration, distance left and RMS jerk.
void EpisodeDrive::finish() {
  r_.promised_risk = std::min(1.0, union_bound_);
  r_.duration_s = s_.t_s - e_.start_time_s;
  r_.final_distance_m = (s_.position() - goal_.position_m).norm();
  // RMS jerk from the velocity at each control step.
  double jerk2 = 0.0;
  int n_jerk = 0;
  const double h = options_.control_step_s;
  for (std::size_t i = 2; i < velocities_.size(); ++i) {
    const Eigen::Vector2d j =
        (velocities_[i] - 2.0 * velocities_[i - 1] + velocities_[i - 2]) / (h * h);
    jerk2 += j.squaredNorm();
    ++n_jerk;
  }
  r_.jerk_rms_mps3 = n_jerk > 0 ? std::sqrt(jerk2 / n_jerk) : 0.0;
}

/// A replay's frame after a control step (ClosedLoopOptions::record_trace).
void EpisodeDrive::record(const planner::RobotState& st,
                          const std::vector<detail::PedestrianPath>& peds, double t) {
  if (!options_.record_trace) return;
  EpisodeTrace::Step step;
  step.t_s = t;
  step.robot = st;
  for (const auto& p : peds) {
    if (p.t_s.back() < t - 1e-9) continue;
    step.ids.push_back(p.id);
    step.positions.push_back(p.p_m.back());
  }
  r_.trace.steps.push_back(std::move(step));
}

/// Where the robot was at a time (the tracker's range), linear between its recorded samples.
Eigen::Vector2d EpisodeDrive::robotAt(double tq) const {
  const auto& q = r_.robot;
  if (tq <= q.front().t_s) return Eigen::Vector2d(q.front().x_m, q.front().y_m);
  std::size_t j = 1;
  while (j + 1 < q.size() && q[j].t_s < tq) ++j;
  if (j >= q.size()) return Eigen::Vector2d(q.back().x_m, q.back().y_m);
  const double span = q[j].t_s - q[j - 1].t_s;
  const double a = span > 0.0 ? std::clamp((tq - q[j - 1].t_s) / span, 0.0, 1.0) : 1.0;
  return Eigen::Vector2d(q[j - 1].x_m + a * (q[j].x_m - q[j - 1].x_m),
                         q[j - 1].y_m + a * (q[j].y_m - q[j - 1].y_m));
}

}  // namespace

EpisodeResult ClosedLoopRunner::run(std::size_t index) const {
  if (index >= scenario_.episodes.size())
    throw Error("scenario " + scenario_.path + " has " + std::to_string(scenario_.episodes.size()) +
                " episodes; episode " + std::to_string(index) + " does not exist");
  return EpisodeDrive(scenario_, options_, crowd_, *world_, predictor_.get(), index).drive();
}

}  // namespace covnav::scenarios
