#include "covnav/scenarios/soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/core/quantile.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/scenarios/synthetic_crowd.h"

namespace covnav::scenarios {

using navigation::CycleFault;

std::string SoakOptions::validate() const {
  std::ostringstream os;
  if (cycles < 1 || cycles > 10000000)
    os << "the soak's cycles must be in [1, 1e7], got " << cycles;
  else if (!(fault_rate >= 0.0 && fault_rate <= 1.0))
    os << "the fault rate must be in [0, 1], got " << fault_rate;
  else if (pedestrians < 0 || pedestrians > 1000)
    os << "pedestrians must be in [0, 1000], got " << pedestrians;
  else if (iterations < 1 || iterations > 1000000)
    os << "iterations must be in [1, 1e6], got " << iterations;
  else if (!(cycle_budget_ms > 0.0 && overrun_ms > cycle_budget_ms && overrun_ms <= 10000.0))
    os << "need 0 < cycle budget < overrun <= 10000 ms, got " << cycle_budget_ms << " and "
       << overrun_ms;
  return os.str();
}

navigation::CycleFault expectedCycleFault(SoakFault fault) {
  switch (fault) {
    case SoakFault::kBadSample:
      return CycleFault::kBadSample;
    case SoakFault::kOutOfOrder:
      return CycleFault::kOutOfOrder;
    case SoakFault::kFutureSample:
      return CycleFault::kFutureSample;
    case SoakFault::kDuplicateId:
      return CycleFault::kDuplicateId;
    case SoakFault::kOffMap:
      return CycleFault::kOffMap;
    case SoakFault::kNoTracks:
      return CycleFault::kNoTracks;
    case SoakFault::kBadRobotState:
    case SoakFault::kClockBackwards:
      return CycleFault::kBadRobotState;
    case SoakFault::kBadGoal:
      return CycleFault::kBadGoal;
    case SoakFault::kPredictorThrows:
    case SoakFault::kPredictorBadOutput:
      return CycleFault::kPredictorFailed;
    case SoakFault::kOverrun:
      return CycleFault::kOverrun;
  }
  return CycleFault::kBadSample;
}

std::string soakFaultName(SoakFault fault) {
  switch (fault) {
    case SoakFault::kClockBackwards:
      return "clock_backwards";
    case SoakFault::kPredictorThrows:
      return "predictor_throws";
    case SoakFault::kPredictorBadOutput:
      return "predictor_bad_output";
    default:
      return navigation::cycleFaultName(expectedCycleFault(fault));
  }
}

std::string SoakReport::text() const {
  std::ostringstream os;
  os << "cycles " << cycles << " (" << drives << " drives, " << clean_cycles
     << " with nothing injected)\n";
  os << "exceptions escaped " << exceptions << "\n";
  os << "commands checked " << commands_checked << ", over the limits " << commands_over_limits
     << "\n";
  for (int i = 0; i < kSoakFaultCount; ++i)
    os << "fault " << soakFaultName(static_cast<SoakFault>(i)) << ": injected " << injected[i]
       << ", not named " << unnamed[i] << "\n";
  os << "braking cycles " << braking_cycles << ", continued " << continued_cycles << "\n";
  os << "peak RSS first quarter " << rss_first_quarter_kib << " KiB, last quarter "
     << rss_last_quarter_kib << " KiB ("
     << 100.0 * (rss_last_quarter_kib / rss_first_quarter_kib - 1.0) << " %)\n";
  os << "cycle latency p50 " << latency_p50_ms << " ms, p99 " << latency_p99_ms << " ms, max "
     << latency_max_ms << " ms (wall clock); p99 of the cycles with nothing injected "
     << clean_latency_p99_ms << " ms\n";
  os << "cycle thread CPU time p99 " << cpu_latency_p99_ms << " ms; with nothing injected "
     << clean_cpu_latency_p99_ms << " ms\n";
  return os.str();
}

namespace {

/// The cv predictor, failing when told to.
class FaultInjectingPredictor final : public prediction::Predictor {
 public:
  enum class Mode { kFine, kThrows, kBadOutput, kSlow };
  explicit FaultInjectingPredictor(double slow_ms) : slow_ms_(slow_ms) {}
  std::string name() const override { return "cv_faulty"; }
  void setMode(Mode mode, int variant) {
    mode_ = mode;
    variant_ = variant;
  }
  std::vector<core::PredictedTrajectory> predict(const prediction::Observation& o) const override {
    if (mode_ == Mode::kThrows) {
      if (variant_ % 2 == 0) throw Error("soak: the predictor failed");
      throw std::runtime_error("soak: a library below the predictor failed");
    }
    if (mode_ == Mode::kSlow) {
      const double c0 = core::threadCpuMs();
      volatile double x = 0.0;
      while (core::threadCpuMs() - c0 < slow_ms_) x = x + 1.0;
    }
    auto out = cv_.predict(o);
    if (mode_ == Mode::kBadOutput && !out.empty()) {
      switch (variant_ % 3) {
        case 0:
          out.pop_back();
          break;
        case 1:
          out.front().t0_s = std::numeric_limits<double>::quiet_NaN();
          break;
        default:
          out.front().steps.pop_back();
      }
    }
    return out;
  }

 private:
  prediction::KinematicPredictor cv_{prediction::KinematicOptions{}};
  double slow_ms_;
  Mode mode_ = Mode::kFine;
  int variant_ = 0;
};

double residentKib() {
  std::ifstream in("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  in >> size >> resident;
  return resident * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1024.0;
}

/// One soak: the loop, the crowd of the current drive and the robot, driven cycle by cycle with
/// faults drawn at random (in a fixed order of draws, so a seed gives one run).
class SoakRun {
 public:
  explicit SoakRun(const SoakOptions& o)
      : o_(o),
        crowd_(makeSyntheticCrowd(crowdOptions(o))),
        world_(crowd_.lo_m, crowd_.hi_m, {}),
        predictor_(o.overrun_ms),
        lo_(loopOptions(o)),
        loop_(world_, &predictor_, lo_),
        rng_(o.seed) {
    crowd_options_ = crowdOptions(o);
    latency_ms_.reserve(o.cycles);
    newDrive();
  }

  /// One cycle: the tracks, the faults, the loop's cycle, its check and one period driven.
  void cycle(std::size_t cycle) {
    std::vector<core::AgentTrack> tracks = perfectTracks();
    drawFaults();
    injectTrackFaults(&tracks);
    planner::RobotState seen = robot_;
    planner::PlanGoal goal{crowd_.goal_m, 0.3};
    injectInputFaults(cycle, &seen, &goal);
    const navigation::NavigationCycle c = timedCycle(tracks, seen, goal);
    checkNamed(c);
    drive(c);
    t_ = robot_.t_s;
    ++drive_cycles_;
    const bool arrived = (robot_.position() - crowd_.goal_m).norm() <= 0.3;
    if (arrived || drive_cycles_ >= 60 || !world_.inBounds(robot_.position())) newDrive();
    if (cycle % 50 == 0 || cycle + 1 == o_.cycles) rss_.emplace_back(cycle, residentKib());
    ++rep_.cycles;
  }

  /// The report: memory by quarter and the latency quantiles.
  SoakReport finish() {
    SoakReport& rep = rep_;
    for (const auto& [k, kib] : rss_) {
      if (k < o_.cycles / 4) rep.rss_first_quarter_kib = std::max(rep.rss_first_quarter_kib, kib);
      if (k >= o_.cycles - o_.cycles / 4)
        rep.rss_last_quarter_kib = std::max(rep.rss_last_quarter_kib, kib);
    }
    rep.latency_p50_ms = core::quantile(latency_ms_, 0.5, core::QuantileRule::kNearestRank);
    rep.latency_p99_ms = core::quantile(latency_ms_, 0.99, core::QuantileRule::kNearestRank);
    rep.latency_max_ms = *std::max_element(latency_ms_.begin(), latency_ms_.end());
    rep.cpu_latency_p99_ms = core::quantile(cpu_ms_, 0.99, core::QuantileRule::kNearestRank);
    if (!clean_ms_.empty()) {
      rep.clean_latency_p99_ms = core::quantile(clean_ms_, 0.99, core::QuantileRule::kNearestRank);
      rep.clean_cpu_latency_p99_ms =
          core::quantile(clean_cpu_ms_, 0.99, core::QuantileRule::kNearestRank);
    }
    return rep;
  }

 private:
  static constexpr double kPeriodS = 0.4, kFrameS = 0.4, kControlS = 0.1;
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  static SyntheticCrowdOptions crowdOptions(const SoakOptions& o) {
    SyntheticCrowdOptions c;
    c.pedestrians = o.pedestrians;
    return c;
  }
  static navigation::NavigationLoopOptions loopOptions(const SoakOptions& o) {
    navigation::NavigationLoopOptions lo;
    lo.planner.iterations = o.iterations;
    lo.planner.refine = false;
    lo.cycle_budget_ms = o.cycle_budget_ms;
    return lo;
  }

  /// A new drive through a new crowd (its ids apart from the last drives'), from the crowd's
  /// start at the current time.
  void newDrive() {
    crowd_options_.seed = o_.seed * 1000003u + rep_.drives;
    crowd_options_.t0_s = t_;
    crowd_ = makeSyntheticCrowd(crowd_options_);
    for (auto& w : crowd_.walkers) w.id += static_cast<int>(100000 * (rep_.drives % 1000));
    robot_ = planner::RobotState{};
    robot_.x_m = crowd_.start_m.x();
    robot_.y_m = crowd_.start_m.y();
    robot_.t_s = t_;
    drive_t0_ = t_;
    drive_cycles_ = 0;
    ++rep_.drives;
  }

  /// What a perfect tracker holds: every walker on the map's neighbourhood, last 3.2 s.
  std::vector<core::AgentTrack> perfectTracks() const {
    const double t = t_, drive_t0 = drive_t0_;
    const auto& crowd = crowd_;
    const auto& world = world_;
    std::vector<core::AgentTrack> tracks;
    for (const auto& w : crowd.walkers) {
      core::AgentTrack a;
      a.id = w.id;
      for (int j = 7; j >= 0; --j) {
        const double tk = t - j * kFrameS;
        const Eigen::Vector2d p = w.p0_m + (tk - drive_t0) * w.v_mps;
        if ((p.array() < world.lo().array() - 2.0).any() ||
            (p.array() > world.hi().array() + 2.0).any())
          continue;
        a.t_s.push_back(tk);
        a.p_world.push_back(p);
      }
      if (!a.empty()) tracks.push_back(std::move(a));
    }
    return tracks;
  }

  /// Draws which faults this cycle injects, each at the fault rate.
  void drawFaults() {
    inject_ = {};
    n_injected_ = 0;
    for (int i = 0; i < kSoakFaultCount; ++i) {
      inject_[i] = u_(rng_) < o_.fault_rate;
      n_injected_ += inject_[i] ? 1 : 0;
      if (inject_[i]) ++rep_.injected[i];
    }
  }
  bool has(SoakFault f) const { return inject_[static_cast<int>(f)]; }
  /// A random track of at least min_size samples, or null.
  core::AgentTrack* pick(std::vector<core::AgentTrack>& tracks, std::size_t min_size) {
    std::vector<core::AgentTrack*> ok;
    for (auto& a : tracks)
      if (a.size() >= min_size) ok.push_back(&a);
    return ok.empty() ? nullptr : ok[static_cast<std::size_t>(u_(rng_) * ok.size())];
  }
  /// A fault with nothing to act on (no track of two samples) is not injected.
  void drop(SoakFault f) {
    inject_[static_cast<int>(f)] = false;
    --rep_.injected[static_cast<int>(f)];
    --n_injected_;
  }

  /// The faults of the tracks: bad samples, order, the future, duplicates, off the map, none.
  void injectTrackFaults(std::vector<core::AgentTrack>* tracks_out) {
    std::vector<core::AgentTrack>& tracks = *tracks_out;
    const double t = t_;
    if (has(SoakFault::kBadSample)) {
      if (core::AgentTrack* a = pick(tracks, 1)) {
        // A NaN or an absurd coordinate, or a time that is not finite.
        const std::size_t k = static_cast<std::size_t>(u_(rng_) * a->size());
        const double r = u_(rng_);
        if (r < 0.25)
          a->p_world[k].x() = kNaN;
        else if (r < 0.5)
          a->p_world[k].y() = 1e12;
        else
          a->t_s[k] = r < 0.75 ? kNaN : std::numeric_limits<double>::infinity();
      } else {
        drop(SoakFault::kBadSample);
      }
    }
    if (has(SoakFault::kOutOfOrder)) {
      if (core::AgentTrack* a = pick(tracks, 2)) {
        const std::size_t k = static_cast<std::size_t>(u_(rng_) * (a->size() - 1));
        std::swap(a->t_s[k], a->t_s[k + 1]);
      } else {
        drop(SoakFault::kOutOfOrder);
      }
    }
    if (has(SoakFault::kFutureSample)) {
      if (core::AgentTrack* a = pick(tracks, 1)) {
        a->t_s.push_back(t + 0.1 + u_(rng_));
        a->p_world.push_back(a->p_world.back());
      } else {
        drop(SoakFault::kFutureSample);
      }
    }
    if (has(SoakFault::kDuplicateId)) {
      if (core::AgentTrack* a = pick(tracks, 1)) {
        core::AgentTrack copy = *a;
        for (auto& p : copy.p_world) p.x() += 1.0;
        tracks.push_back(std::move(copy));
      } else {
        drop(SoakFault::kDuplicateId);
      }
    }
    if (has(SoakFault::kOffMap)) {
      core::AgentTrack far;
      far.id = -1;
      far.t_s = {t - 0.4, t};
      far.p_world = {{1e4, 1e4}, {1e4 + 0.5, 1e4}};
      tracks.push_back(std::move(far));
    }
    if (has(SoakFault::kNoTracks)) {
      tracks.clear();
      // The faults of tracks are then not seen.
      for (const SoakFault f :
           {SoakFault::kBadSample, SoakFault::kOutOfOrder, SoakFault::kFutureSample,
            SoakFault::kDuplicateId, SoakFault::kOffMap})
        if (has(f)) drop(f);
    }
  }

  /// The faults of the robot's state, its clock, the goal and the predictor.
  void injectInputFaults(std::size_t cycle, planner::RobotState* seen, planner::PlanGoal* goal) {
    if (has(SoakFault::kBadRobotState)) (u_(rng_) < 0.5 ? seen->x_m : seen->v_mps) = kNaN;
    // Back before the last valid cycle (within 2 s unless five cycles in a row were bad).
    if (has(SoakFault::kClockBackwards) && cycle == 0) drop(SoakFault::kClockBackwards);
    if (has(SoakFault::kClockBackwards)) seen->t_s -= 2.0 + u_(rng_);
    if (has(SoakFault::kBadGoal))
      (u_(rng_) < 0.5 ? goal->position_m.y() : goal->tolerance_m) = kNaN;
    const int variant = static_cast<int>(u_(rng_) * 6);
    predictor_.setMode(has(SoakFault::kPredictorThrows) ? FaultInjectingPredictor::Mode::kThrows
                       : has(SoakFault::kPredictorBadOutput)
                           ? FaultInjectingPredictor::Mode::kBadOutput
                       : has(SoakFault::kOverrun) ? FaultInjectingPredictor::Mode::kSlow
                                                  : FaultInjectingPredictor::Mode::kFine,
                       variant);
    if (n_injected_ == 0) ++rep_.clean_cycles;
  }

  /// The loop's cycle, timed on the wall and the thread's CPU clock; an exception is counted.
  navigation::NavigationCycle timedCycle(const std::vector<core::AgentTrack>& tracks,
                                         const planner::RobotState& seen,
                                         const planner::PlanGoal& goal) {
    navigation::NavigationCycle c;
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = core::threadCpuMs();
    try {
      c = loop_.cycle(tracks, seen, goal);
    } catch (...) {
      ++rep_.exceptions;
    }
    latency_ms_.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    cpu_ms_.push_back(core::threadCpuMs() - c0);
    if (n_injected_ == 0) {
      clean_ms_.push_back(latency_ms_.back());
      clean_cpu_ms_.push_back(cpu_ms_.back());
    }
    return c;
  }

  /// Counts the braking and continued cycles, and a single injected fault the status does not
  /// name.
  void checkNamed(const navigation::NavigationCycle& c) {
    if (c.status.action == navigation::CycleAction::kBraking) ++rep_.braking_cycles;
    if (c.status.action == navigation::CycleAction::kContinued) ++rep_.continued_cycles;
    if (n_injected_ == 1) {
      for (int i = 0; i < kSoakFaultCount; ++i) {
        if (!inject_[i]) continue;
        const auto f = static_cast<SoakFault>(i);
        const bool predicts = !c.observation.agents.empty();
        const bool applies = (f != SoakFault::kPredictorThrows &&
                              f != SoakFault::kPredictorBadOutput && f != SoakFault::kOverrun) ||
                             predicts;
        if (applies && !c.status.has(expectedCycleFault(f))) ++rep_.unnamed[i];
      }
    }
  }

  /// The robot executes the plan for one period, checking every command it gets.
  void drive(const navigation::NavigationCycle& c) {
    const planner::RobotOptions& limits = lo_.planner.robot;
    for (double dt = 0.0; dt < kPeriodS - 1e-9; dt += kControlS) {
      const double tc = robot_.t_s;
      const navigation::VelocityCommand cmd = loop_.commandAt(c.plan, tc);
      const planner::RobotControl ctl = loop_.controlAt(c.plan, tc, robot_);
      rep_.commands_checked += 2;
      const bool cmd_ok = std::isfinite(cmd.v_mps) && std::isfinite(cmd.omega_rps) &&
                          cmd.v_mps >= -1e-9 && cmd.v_mps <= limits.max_speed_mps + 1e-9 &&
                          std::abs(cmd.omega_rps) <= limits.max_yaw_rate_rps + 1e-9;
      const bool ctl_ok = std::isfinite(ctl.u0) && std::isfinite(ctl.u1) &&
                          std::abs(ctl.u0) <= limits.max_accel_mps2 + 1e-9 &&
                          std::abs(ctl.u1) <= limits.max_yaw_rate_rps + 1e-9;
      rep_.commands_over_limits += (cmd_ok ? 0 : 1) + (ctl_ok ? 0 : 1);
      robot_ = planner::propagate(limits, robot_, ctl, kControlS, lo_.planner.integration_step_s);
    }
  }

  const SoakOptions& o_;
  SyntheticCrowdOptions crowd_options_;
  SyntheticCrowd crowd_;                // the current drive's; its map is every drive's
  const planner::PlanningWorld world_;  // the map of every drive
  FaultInjectingPredictor predictor_;
  navigation::NavigationLoopOptions lo_;
  navigation::NavigationLoop loop_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  SoakReport rep_;
  std::vector<double> latency_ms_, clean_ms_, cpu_ms_, clean_cpu_ms_;
  std::vector<std::pair<std::size_t, double>> rss_;  // (cycle, KiB)
  planner::RobotState robot_;
  double t_ = 100.0, drive_t0_ = 100.0;
  int drive_cycles_ = 0;
  std::array<bool, kSoakFaultCount> inject_{};
  int n_injected_ = 0;
};

}  // namespace

SoakReport runSoak(const SoakOptions& o) {
  if (const std::string p = o.validate(); !p.empty()) throw Error("soak: " + p);
  SoakRun run(o);
  for (std::size_t cycle = 0; cycle < o.cycles; ++cycle) run.cycle(cycle);
  return run.finish();
}

}  // namespace covnav::scenarios
