#include "covnav/scenarios/plan_once.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/resampling.h"
#include "covnav/scenarios/synthetic_crowd.h"
#include "svg_map.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;

core::Scene loadCrowd(const Scenario& s, const std::string& data_root) {
  if (s.crowd.kind == CrowdSource::Kind::kSynthetic) {
    CrowdSimulationOptions o;
    o.pattern = s.crowd.pattern;
    o.pedestrians = s.crowd.pedestrians;
    o.seed = s.crowd.seed;
    o.duration_s = s.crowd.duration_s;
    o.entry = s.crowd.entry;
    return simulateCrowd(s.lo_m, s.hi_m, s.obstacles, o);
  }
  if (data_root.empty())
    throw Error("scenario " + s.path + " replays " + s.crowd.file +
                ": set the data folder (ETH/UCY root)");
  prediction::DatasetFormat format;
  format.dt_s = s.crowd.step_s;  // real time
  const std::string path = (fs::path(data_root) / s.crowd.file).string();
  const prediction::RecordedScene rec = prediction::readTrajectoryFile(path, format);
  core::Scene out;
  out.name = rec.scene.name;
  out.dt_s = s.crowd.step_s;
  const double t_lo = s.crowd.first_frame == std::numeric_limits<std::int64_t>::min()
                          ? -1e300
                          : rec.timeOf(s.crowd.first_frame) - 1e-9;
  const double t_hi = s.crowd.last_frame == std::numeric_limits<std::int64_t>::max()
                          ? 1e300
                          : rec.timeOf(s.crowd.last_frame) + 1e-9;
  for (const auto& a : rec.scene.agents) {
    core::AgentTrack tr;
    tr.id = a.id;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a.t_s[i] >= t_lo && a.t_s[i] <= t_hi) tr.append(a.t_s[i], a.p_world[i]);
    if (!tr.empty()) out.agents.push_back(std::move(tr));
  }
  return out;
}

void checkEpisodeTimes(const Scenario& s, const core::Scene& crowd, std::size_t episode,
                       double time_s, double time_limit_factor) {
  if (s.crowd.kind != CrowdSource::Kind::kRecorded) return;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const auto& a : crowd.agents)
    if (!a.t_s.empty()) {
      t0 = std::min(t0, a.t_s.front());
      t1 = std::max(t1, a.t_s.back());
    }
  const std::string file = s.crowd.file;
  if (!(t0 <= t1))
    throw Error(s.path + ": 'crowd': the recording " + file +
                " has no pedestrian in its frame window; widen 'frames'");
  auto text = [](double x) {
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
  };
  for (std::size_t i = 0; i < s.episodes.size(); ++i) {
    if (episode < s.episodes.size() && i != episode) continue;
    const Episode& e = s.episodes[i];
    const double start = time_s >= 0.0 ? time_s : e.start_time_s;
    // The drive: from its start for its time limit (runner.h: the factor x the straight line at
    // the robot's top speed).
    const double end =
        start + time_limit_factor * (e.goal_m - e.start_m).norm() / s.robot.max_speed_mps;
    if (start <= t1 + 1e-9 && end >= t0 - 1e-9) continue;
    const std::string where =
        (time_s >= 0.0 ? s.path + ": the plan at "
                       : s.path + ":" + std::to_string(e.line) + ": episode " + std::to_string(i) +
                             "'s drive from ") +
        text(start) + " s to its time limit at " + text(end) + " s";
    throw Error(where + " misses the recording " + file + " (" + text(t0) + " .. " + text(t1) +
                " s on its real clock): the robot would drive through an empty crowd; give a "
                "start time within it");
  }
}

prediction::Observation observeAt(const core::Scene& crowd, double t, double dt, int history,
                                  int horizon) {
  // Present: seen within the last step (a tracker still holds it); then the one resampling rule
  // of covnav (prediction::resampleObservation) puts each track on the predictor's grid.
  std::vector<core::AgentTrack> present;
  for (const auto& a : crowd.agents) {
    const core::AgentTrack upto = a.until(t);
    if (upto.empty() || upto.t_s.back() < t - dt - 1e-9) continue;
    present.push_back(upto);
  }
  prediction::GridOptions grid;
  grid.dt_s = dt;
  grid.obs_len = history;
  grid.horizon_steps = horizon;
  return prediction::resampleObservation(present, t, grid);
}

prediction::PredictorOptions predictorOptionsFor(const planner::CrowdRiskOptions& risk) {
  prediction::PredictorOptions o;
  if (const double alpha = planner::makeRiskModel(risk)->predictorAlpha(); alpha > 0.0)
    o.alpha = alpha;
  return o;
}

PlanOnceReport planOnce(const Scenario& s, const PlanOnceOptions& o) {
  if (o.episode >= s.episodes.size())
    throw Error("scenario " + s.path + " has " + std::to_string(s.episodes.size()) +
                " episodes; episode " + std::to_string(o.episode) + " does not exist");
  const Episode& e = s.episodes[o.episode];
  const double t = o.time_s >= 0.0 ? o.time_s : e.start_time_s;
  PlanOnceReport r;
  const core::Scene crowd = loadCrowd(s, o.data_root);
  checkEpisodeTimes(s, crowd, o.episode, o.time_s);
  r.observation = observeAt(crowd, t);
  const std::string name = o.predictor.empty() ? s.predictor : o.predictor;
  const std::string set = o.model_set.empty() ? defaultModelSet(s) : o.model_set;
  const auto t0 = std::chrono::steady_clock::now();
  const auto predictor =
      prediction::makePredictor(name, o.models_dir, set, predictorOptionsFor(s.planner.risk));
  if (!r.observation.agents.empty()) r.predictions = predictor->predict(r.observation);
  r.prediction_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // The episode's own initial speed when it sets one (until session 14 always the scenario's).
  r.start = episodeStartState(s, o.episode, t);
  r.goal = {e.goal_m, s.goal_tolerance_m};
  const planner::PlanningWorld world(s.lo_m, s.hi_m, s.obstacles);
  r.result = planner::RiskAwarePlanner().plan(r.start, r.goal, r.predictions, world, s.planner);
  return r;
}

namespace {

using detail::MapFrame;

void ellipse(std::ostringstream& os, const MapFrame& f, const core::Gaussian2& g, double k,
             const char* style) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(g.cov());
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  const double angle = -std::atan2(major.y(), major.x()) * 180.0 / M_PI;  // SVG y points down
  const Eigen::Vector2d c = f.px(g.mean());
  os << "<ellipse cx='" << c.x() << "' cy='" << c.y() << "' rx='" << k * ev(1) * f.scale << "' ry='"
     << k * ev(0) * f.scale << "' transform='rotate(" << angle << " " << c.x() << " " << c.y()
     << ")' " << style << "/>\n";
}

}  // namespace

void writePlanSvg(const std::string& path, const Scenario& s, const PlanOnceReport& r) {
  const MapFrame f = MapFrame::fit(s.lo_m, s.hi_m);
  const double chart_height = 140.0;
  std::ostringstream os;
  os.precision(5);
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << f.width << "' height='"
     << f.height + chart_height << "' font-family='sans-serif' font-size='12'>\n";
  os << "<rect x='0' y='0' width='" << f.width << "' height='" << f.height + chart_height
     << "' fill='white'/>\n";
  detail::drawMap(os, f, s.obstacles);
  for (const auto& a : r.observation.agents) {
    detail::drawPolyline(os, f, a.p_world, "stroke='#2a7' stroke-width='2'");
    const Eigen::Vector2d q = f.px(a.p_world.back());
    os << "<circle cx='" << q.x() << "' cy='" << q.y() << "' r='" << 0.3 * f.scale
       << "' fill='#2a7' fill-opacity='0.5'/>\n";
  }
  for (const auto& p : r.predictions) {
    std::vector<Eigen::Vector2d> means;
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
      means.push_back(p.steps[k].mean());
      // 1-sigma ellipses every third step (1.2 s), the 3-sigma ellipse at 1.2 s and at the
      // horizon: the picture stays readable in a crowd.
      if (k % 3 != 2) continue;
      for (const auto& c : p.steps[k].components()) {
        ellipse(os, f, c.gaussian, 1.0, "fill='#e80' fill-opacity='0.12' stroke='#e80'");
        if (k == 2 || k + 1 == p.steps.size())
          ellipse(os, f, c.gaussian, 3.0,
                  "fill='none' stroke='#e80' stroke-opacity='0.5' stroke-dasharray='3,3'");
      }
    }
    detail::drawPolyline(os, f, means, "stroke='#e80' stroke-width='1.5'");
  }
  auto positions = [](const std::vector<planner::RobotState>& traj) {
    std::vector<Eigen::Vector2d> out;
    for (const auto& st : traj) out.push_back(st.position());
    return out;
  };
  detail::drawPolyline(os, f, positions(r.result.trajectory_before_refinement),
                       "stroke='#36c' stroke-width='2' stroke-dasharray='6,4'");
  detail::drawPolyline(os, f, positions(r.result.trajectory), "stroke='#12a' stroke-width='3'");
  const Eigen::Vector2d g = f.px(r.goal.position_m), st = f.px(r.start.position());
  os << "<circle cx='" << g.x() << "' cy='" << g.y() << "' r='" << r.goal.tolerance_m * f.scale
     << "' fill='none' stroke='#c22' stroke-width='2'/>\n";
  os << "<circle cx='" << st.x() << "' cy='" << st.y() << "' r='" << s.robot.radius_m * f.scale
     << "' fill='#12a' fill-opacity='0.6'/>\n";
  // Risk strip chart.
  const double y0 = f.height + 10.0, h = chart_height - 40.0, w = f.width - 80.0;
  os << "<text x='10' y='" << y0 + 10 << "'>" << planner::planStatusName(r.result.status)
     << ", risk bound " << r.result.risk_joint << " (delta " << r.result.delta << "), estimate "
     << r.result.risk_estimate << ", " << r.predictions.size() << " pedestrians</text>\n";
  double max_r = 1e-12;
  for (double v : r.result.risk_per_step) max_r = std::max(max_r, v);
  const std::size_t n = r.result.risk_per_step.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double bh = h * r.result.risk_per_step[i] / max_r;
    os << "<rect x='" << 60.0 + w * i / std::max<std::size_t>(n, 1) << "' y='" << y0 + 20 + h - bh
       << "' width='" << std::max(1.0, w / std::max<std::size_t>(n, 1) - 1.0) << "' height='" << bh
       << "' fill='#c22'/>\n";
  }
  os << "<text x='10' y='" << y0 + 30 << "'>" << max_r << "</text>\n";
  os << "<text x='10' y='" << y0 + 20 + h << "'>0</text>\n";
  os << "<text x='60' y='" << y0 + h + 36 << "'>risk bound per " << s.planner.propagation_step_s
     << " s step over the plan</text>\n";
  os << "</svg>\n";
  core::writeFileAtomic(path, os.str());
}

}  // namespace covnav::scenarios
