#include "covnav/scenarios/closed_loop/results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include <zlib.h>

#include "covnav/core/error.h"
#include "covnav/core/quantile.h"

#include "../svg_plot.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ---- one field list per serialised struct --------------------------------------------------

template <class C, class V>
void cycleFields(C& c, V&& v) {
  v("t_s", c.t_s);
  v("status", c.status);
  v("pedestrians", c.pedestrians);
  v("risk_bound", c.risk_bound);
  v("risk_estimate", c.risk_estimate);
  v("prediction_ms", c.prediction_ms);
  v("planning_ms", c.planning_ms);
  v("refine_ms", c.refine_ms);
  v("iterations", c.iterations);
  v("plan_risk", c.plan_risk);
  v("plan_duration_s", c.plan_duration_s);
  v("allocation", c.allocation);
}

template <class R, class V>
void episodeFields(R& r, V&& v) {
  v("scenario", r.scenario);
  v("scenario_id", r.scenario_id);
  v("recorded", r.recorded);
  v("episode", r.episode);
  v("replaces_agent", r.replaces_agent);
  v("predictor", r.predictor);
  v("risk_model", r.risk_model);
  v("controller", r.controller);
  v("delta", r.delta);
  v("risk_budget", r.risk_budget);
  v("oracle", r.oracle);
  v("motion", r.motion);
  v("tracker", r.tracker);
  v("status", r.status);
  v("message", r.message);
  v("start_time_s", r.start_time_s);
  v("time_limit_s", r.time_limit_s);
  v("straight_line_m", r.straight_line_m);
  v("success", r.success);
  v("time_to_goal_s", r.time_to_goal_s);
  v("collision", r.collision);
  v("collision_robot_stopped", r.collision_robot_stopped);
  v("collision_unobserved", r.collision_unobserved);
  v("static_collision", r.static_collision);
  v("collision_agent", r.collision_agent);
  v("collision_time_s", r.collision_time_s);
  v("min_clearance_m", r.min_clearance_m);
  v("duration_s", r.duration_s);
  v("final_distance_m", r.final_distance_m);
  v("path_length_m", r.path_length_m);
  v("jerk_rms_mps3", r.jerk_rms_mps3);
  v("has_promise", r.has_promise);
  v("promised_risk", r.promised_risk);
  v("promised_risk_estimate", r.promised_risk_estimate);
  v("cycles", r.cycles);
  v("fallback_cycles", r.fallback_cycles);
  v("revealed_predictions", r.revealed_predictions);
  v("cycle_log", r.cycle_log);
  v("robot", r.robot);
}

/// Fields added after episode files were first committed: a missing one keeps its default
/// (older files are read as they are; their report columns show "-").
bool optionalField(const char* k) {
  const std::string name = k;
  return name == "replaces_agent" || name == "final_distance_m" || name == "robot" ||
         name == "risk_budget" || name == "allocation" || name == "controller" ||
         name == "scenario_id" || name == "tracker";
}

/// Millimetres, milliradians, mm/s, milliseconds: what a robot state needs, and a third of the
/// characters of full precision.
double milli(double x) { return std::round(x * 1000.0) / 1000.0; }

struct Writer {
  json& j;
  void operator()(const char* k, double x) const {
    j[k] = std::isfinite(x) ? json(x) : json(nullptr);
  }
  void operator()(const char* k, EpisodeStatus x) const { j[k] = episodeStatusName(x); }
  void operator()(const char* k, const std::vector<RobotSample>& x) const {
    // [[t, x, y, theta, v], ...]: compact rows (docs/closed_loop.md).
    json a = json::array();
    for (const auto& q : x)
      a.push_back(json::array(
          {milli(q.t_s), milli(q.x_m), milli(q.y_m), milli(q.theta_rad), milli(q.v_mps)}));
    j[k] = std::move(a);
  }
  void operator()(const char* k, const std::vector<CycleRecord>& x) const {
    json a = json::array();
    for (const auto& c : x) {
      json o = json::object();
      cycleFields(c, Writer{o});
      a.push_back(std::move(o));
    }
    j[k] = std::move(a);
  }
  template <class T>
  void operator()(const char* k, const T& x) const {
    j[k] = x;
  }
};

struct Reader {
  const json& j;
  const std::string& where;
  [[noreturn]] void fail(const char* k, const std::string& what) const {
    throw Error(where + ": field '" + k + "' " + what);
  }
  const json& at(const char* k) const {
    const auto it = j.find(k);
    if (it == j.end()) fail(k, "is missing");
    return *it;
  }
  /// False for an optional field that is absent (the value keeps its default).
  bool present(const char* k) const {
    if (j.find(k) != j.end()) return true;
    if (!optionalField(k)) fail(k, "is missing");
    return false;
  }
  void operator()(const char* k, std::vector<RobotSample>& x) const {
    x.clear();
    if (!present(k)) return;
    const json& n = at(k);
    if (!n.is_array()) fail(k, "is not an array");
    for (const auto& row : n) {
      if (!row.is_array() || row.size() != 5)
        fail(k, "holds a row that is not [t, x, y, theta, v]");
      for (const auto& v : row)
        if (!v.is_number()) fail(k, "holds a non-number");
      x.push_back({row[0].get<double>(), row[1].get<double>(), row[2].get<double>(),
                   row[3].get<double>(), row[4].get<double>()});
    }
  }
  void operator()(const char* k, double& x) const {
    if (!present(k)) return;
    const json& n = at(k);
    if (n.is_null()) {
      // Written for a non-finite value: the only infinite one is an empty clearance.
      x = std::string(k) == "min_clearance_m" ? std::numeric_limits<double>::infinity()
                                              : std::numeric_limits<double>::quiet_NaN();
    } else if (n.is_number()) {
      x = n.get<double>();
    } else {
      fail(k, "is not a number");
    }
  }
  void operator()(const char* k, EpisodeStatus& x) const {
    const json& n = at(k);
    if (!n.is_string()) fail(k, "is not a string");
    try {
      x = parseEpisodeStatus(n.get<std::string>());
    } catch (const Error& e) {
      fail(k, e.what());
    }
  }
  void operator()(const char* k, std::vector<CycleRecord>& x) const {
    const json& n = at(k);
    if (!n.is_array()) fail(k, "is not an array");
    x.clear();
    for (const auto& o : n) {
      if (!o.is_object()) fail(k, "holds a non-object");
      CycleRecord c;
      cycleFields(c, Reader{o, where});
      x.push_back(std::move(c));
    }
  }
  void operator()(const char* k, bool& x) const {
    const json& n = at(k);
    if (!n.is_boolean()) fail(k, "is not true or false");
    x = n.get<bool>();
  }
  void operator()(const char* k, std::string& x) const {
    if (!present(k)) return;
    const json& n = at(k);
    if (!n.is_string()) fail(k, "is not a string");
    x = n.get<std::string>();
  }
  template <class T>
  void operator()(const char* k, T& x) const {
    if (!present(k)) return;
    const json& n = at(k);
    if (!n.is_number_integer()) fail(k, "is not an integer");
    x = n.get<T>();
  }
};

/// Calls `line(text, number)` for each line of a plain or gzip-compressed text file (zlib reads
/// both).
template <class F>
void forEachLine(const fs::path& file, F&& line) {
  gzFile in = gzopen(file.c_str(), "rb");
  if (in == nullptr) throw Error("cannot read " + file.string());
  std::string text, chunk(1 << 16, '\0');
  std::size_t n = 0;
  int got = 0;
  std::string pending;
  while ((got = gzread(in, chunk.data(), static_cast<unsigned>(chunk.size()))) > 0) {
    pending.append(chunk.data(), static_cast<std::size_t>(got));
    std::size_t start = 0, end;
    while ((end = pending.find('\n', start)) != std::string::npos) {
      line(pending.substr(start, end - start), ++n);
      start = end + 1;
    }
    pending.erase(0, start);
  }
  int err = Z_OK;
  const char* what = got < 0 ? gzerror(in, &err) : nullptr;
  const std::string message = what != nullptr ? what : "";
  gzclose(in);
  if (got < 0) throw Error("cannot read " + file.string() + ": " + message);
  if (!pending.empty()) line(pending, ++n);
}

LatencySummary summarize(const std::vector<double>& v) {
  LatencySummary s;
  if (v.empty()) return s;
  s.p50_ms = core::quantile(v, 0.5, core::QuantileRule::kNearestRank);
  s.p95_ms = core::quantile(v, 0.95, core::QuantileRule::kNearestRank);
  s.max_ms = *std::max_element(v.begin(), v.end());
  return s;
}

/// P(X <= k) for X ~ Binomial(n, p).
double binomialCdf(std::size_t k, std::size_t n, double p) {
  if (p <= 0.0) return 1.0;
  if (p >= 1.0) return k >= n ? 1.0 : 0.0;
  double sum = 0.0;
  const double lp = std::log(p), lq = std::log1p(-p);
  for (std::size_t i = 0; i <= k && i <= n; ++i) {
    const double lc = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    sum += std::exp(lc + i * lp + (n - i) * lq);
  }
  return std::min(1.0, sum);
}

Interval meanCi(const std::vector<double>& v, double* mean) {
  *mean = 0.0;
  if (v.empty()) return {{0.0, 0.0}};
  for (double x : v) *mean += x;
  *mean /= static_cast<double>(v.size());
  if (v.size() < 2) return {{*mean, *mean}};
  double ss = 0.0;
  for (double x : v) ss += (x - *mean) * (x - *mean);
  const double se = std::sqrt(ss / static_cast<double>(v.size() - 1) / v.size());
  return {{*mean - 1.96 * se, *mean + 1.96 * se}};
}

std::string fmtDelta(double d) {
  if (!std::isfinite(d)) return "-";
  std::ostringstream os;
  os << d;
  return os.str();
}

using GroupKey = std::tuple<std::string, std::string, std::string, std::string, std::string>;

/// The risk model, and the controller when it is not the planner (a row of its own).
std::string modelAndController(const EpisodeResult& e) {
  return e.controller == "planner" ? e.risk_model : e.risk_model + "|" + e.controller;
}

/// The motion, and the tracker when it is not the perfect one (a row of its own).
std::string motionAndTracker(const EpisodeResult& e) {
  return e.tracker.empty() ? e.motion : e.motion + ", tracker " + e.tracker;
}

GroupKey methodKey(const EpisodeResult& e) {
  return {e.predictor, modelAndController(e), fmtDelta(e.delta), motionAndTracker(e), ""};
}

}  // namespace

std::string episodeToJson(const EpisodeResult& r) {
  json j = json::object();
  episodeFields(r, Writer{j});
  return j.dump();
}

EpisodeResult episodeFromJson(const std::string& line, const std::string& where) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {
    throw Error(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw Error(where + ": expected a JSON object");
  EpisodeResult r;
  episodeFields(r, Reader{j, where});
  if (const std::string problem = episodeProblem(r); !problem.empty())
    throw Error(where + ": " + problem);
  return r;
}

std::string episodeProblem(const EpisodeResult& r) {
  std::ostringstream os;
  auto nonNegative = [&](const char* k, double x) {
    if (os.tellp() == 0 && !(x >= 0.0 && std::isfinite(x)))
      os << "field '" << k << "' must be finite and >= 0, got " << x;
  };
  nonNegative("start_time_s", r.start_time_s);
  nonNegative("time_limit_s", r.time_limit_s);
  nonNegative("straight_line_m", r.straight_line_m);
  nonNegative("duration_s", r.duration_s);
  nonNegative("path_length_m", r.path_length_m);
  nonNegative("jerk_rms_mps3", r.jerk_rms_mps3);
  if (os.tellp() != 0) return os.str();
  if (r.success != (r.status == EpisodeStatus::kSuccess))
    return "field 'success' is " + std::string(r.success ? "true" : "false") + " with status '" +
           episodeStatusName(r.status) + "'";
  // A success is reached within its time limit (up to the step in which the limit passed).
  if (r.success && !(r.time_to_goal_s >= 0.0 && r.time_to_goal_s <= r.time_limit_s + 1.0)) {
    os << "a success with time_to_goal_s " << r.time_to_goal_s << " outside [0, time_limit_s "
       << r.time_limit_s << " + 1 s]";
    return os.str();
  }
  if (!(r.promised_risk >= 0.0 && r.promised_risk <= 1.0) ||
      !(r.promised_risk_estimate >= 0.0 && r.promised_risk_estimate <= 1.0))
    return "the promised risk and its estimate must be probabilities in [0, 1]";
  if (!std::isnan(r.delta) && !(r.delta > 0.0 && r.delta < 1.0))
    return "field 'delta' must be in (0, 1) or null";
  if (r.cycles < 0 || r.fallback_cycles < 0 || r.fallback_cycles > r.cycles)
    return "fields 'cycles' and 'fallback_cycles' need 0 <= fallback_cycles <= cycles";
  if (std::isnan(r.min_clearance_m)) return "field 'min_clearance_m' is not a number";
  return {};
}

std::string episodeKey(const EpisodeResult& r) {
  std::ostringstream os;
  os << r.scenario_id << "|" << r.scenario << "|" << r.episode << "|" << r.predictor << "|"
     << modelAndController(r) << "|" << fmtDelta(r.delta) << "|" << motionAndTracker(r);
  return os.str();
}

void forEachEpisodeInFile(const std::string& file,
                          const std::function<void(EpisodeResult&&, const std::string&)>& episode) {
  forEachLine(file, [&](const std::string& line, std::size_t n) {
    if (line.empty()) return;
    const std::string where = file + ":" + std::to_string(n);
    episode(episodeFromJson(line, where), where);
  });
}

std::vector<EpisodeResult> readEpisodeFolders(const std::vector<std::string>& folders) {
  std::vector<EpisodeResult> out;
  std::set<std::string> seen;
  // A report row is a scenario name: two different files of one name would merge in it.
  std::map<std::string, std::pair<std::string, std::string>> file_of_name;  // id, where
  for (const auto& dir : folders) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw Error("results folder " + dir + " does not exist");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const bool jsonl = name.size() > 6 && name.compare(name.size() - 6, 6, ".jsonl") == 0;
      const bool gz = name.size() > 9 && name.compare(name.size() - 9, 9, ".jsonl.gz") == 0;
      if (entry.is_regular_file() && name.rfind("episodes", 0) == 0 && (jsonl || gz))
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      forEachEpisodeInFile(f.string(), [&](EpisodeResult&& r, const std::string& where) {
        if (!r.scenario_id.empty()) {
          const auto [it, fresh] =
              file_of_name.emplace(r.scenario, std::make_pair(r.scenario_id, where));
          if (!fresh && it->second.first != r.scenario_id)
            throw Error(where + ": scenario '" + r.scenario + "' is another file (" +
                        r.scenario_id + ") than at " + it->second.second + " (" + it->second.first +
                        "): two scenario files of one name would merge in one row; give each "
                        "its own name, or report them separately");
        }
        if (seen.insert(episodeKey(r)).second) out.push_back(std::move(r));
      });
    }
  }
  return out;
}

Interval clopperPearson95(std::size_t k, std::size_t n) {
  if (n == 0) return {{0.0, 1.0}};
  const double alpha = 0.05;
  double lo = 0.0, hi = 1.0;
  if (k > 0) {
    // Lower: P(X >= k | p) = alpha / 2.
    double a = 0.0, b = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double m = 0.5 * (a + b);
      (1.0 - binomialCdf(k - 1, n, m) < alpha / 2 ? a : b) = m;
    }
    lo = 0.5 * (a + b);
  }
  if (k < n) {
    // Upper: P(X <= k | p) = alpha / 2.
    double a = 0.0, b = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double m = 0.5 * (a + b);
      (binomialCdf(k, n, m) > alpha / 2 ? a : b) = m;
    }
    hi = 0.5 * (a + b);
  }
  return {{lo, hi}};
}

namespace {

/// P(N <= k) for N ~ Poisson(mu).
double poissonCdf(std::size_t k, double mu) {
  if (mu <= 0.0) return 1.0;
  double sum = 0.0;
  for (std::size_t i = 0; i <= k; ++i)
    sum += std::exp(static_cast<double>(i) * std::log(mu) - mu - std::lgamma(i + 1.0));
  return std::min(1.0, sum);
}

}  // namespace

Interval poissonMean95(std::size_t k) {
  const double alpha = 0.05;
  const double top = 10.0 * static_cast<double>(k) + 20.0;
  double lo = 0.0, hi = 0.0;
  if (k > 0) {
    // Lower: P(N >= k | mu) = alpha / 2.
    double a = 0.0, b = top;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      (1.0 - poissonCdf(k - 1, m) < alpha / 2 ? a : b) = m;
    }
    lo = 0.5 * (a + b);
  }
  {
    // Upper: P(N <= k | mu) = alpha / 2.
    double a = 0.0, b = top;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      (poissonCdf(k, m) > alpha / 2 ? a : b) = m;
    }
    hi = 0.5 * (a + b);
  }
  return {{lo, hi}};
}

bool withinDeltaStatus(const std::string& status) {
  return status == "solved" || status == "approximate" || status == "fallback";
}

double timeBelowSpeed(const EpisodeResult& e, double speed_mps) {
  if (e.robot.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double t = 0.0;
  for (std::size_t i = 1; i < e.robot.size(); ++i)
    if (0.5 * (e.robot[i - 1].v_mps + e.robot[i].v_mps) < speed_mps)
      t += e.robot[i].t_s - e.robot[i - 1].t_s;
  return t;
}

namespace {

using EpisodeGroups = std::map<GroupKey, std::vector<const EpisodeResult*>>;

/// Groups by method (predictor, risk model, delta, motion) and scenario; the pooled groups
/// collect the recorded scenarios (crossing and replace apart), kept where two or more pool.
EpisodeGroups groupEpisodes(const std::vector<EpisodeResult>& episodes) {
  EpisodeGroups groups;
  std::map<GroupKey, std::set<std::string>> pooled_scenes;
  for (const auto& e : episodes) {
    GroupKey k = methodKey(e);
    std::get<4>(k) = e.scenario;
    groups[k].push_back(&e);
    if (e.recorded) {
      GroupKey p = methodKey(e);
      std::get<4>(p) = e.replaces_agent >= 0 ? kPooledReplace : kPooledRecorded;
      groups[p].push_back(&e);
      pooled_scenes[p].insert(e.scenario);
    }
  }
  for (const auto& [k, scenes] : pooled_scenes)
    if (scenes.size() < 2) groups.erase(k);
  return groups;
}

/// The oracle's times to goal, for pairing a row's successes with the oracle's on the same
/// episodes: keyed by (scenario, episode, motion, delta) and the risk model, so a chance row
/// pairs with the oracle under the same chance model ("chance", "chance shared-draw", "...
/// per-drive").
class OraclePairs {
 public:
  explicit OraclePairs(const std::vector<EpisodeResult>& episodes) {
    for (const auto& e : episodes) {
      if (!e.oracle || e.risk_model.rfind("chance", 0) != 0 || !e.success) continue;
      time_[{e.scenario, e.episode, e.motion, fmtDelta(e.delta), e.risk_model}] = e.time_to_goal_s;
      if (e.risk_model.find("per-drive") == std::string::npos) {
        deltas_[{e.scenario, e.motion}].insert(e.delta);
        models_[{e.scenario, e.motion, fmtDelta(e.delta)}].insert(e.risk_model);
      }
    }
  }

  /// The oracle's time on a non-oracle success's episode, or nullptr.
  const double* timeFor(const EpisodeResult& e) const {
    std::string od = fmtDelta(e.delta);
    std::string om = e.risk_model;
    if (!std::isfinite(e.delta) || om.rfind("chance", 0) != 0) {
      // Without a delta (margin, set, none): the oracle at 0.05 (or its smallest delta), under
      // the default chance model where it ran, else the first one.
      const auto it = deltas_.find({e.scenario, e.motion});
      od = it == deltas_.end()      ? "-"
           : it->second.count(0.05) ? fmtDelta(0.05)
                                    : fmtDelta(*it->second.begin());
      const auto m = models_.find({e.scenario, e.motion, od});
      om = m == models_.end()                      ? "-"
           : m->second.count("chance shared-draw") ? std::string("chance shared-draw")
                                                   : *m->second.begin();
    }
    const auto it = time_.find({e.scenario, e.episode, e.motion, od, om});
    return it == time_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::tuple<std::string, std::size_t, std::string, std::string, std::string>, double>
      time_;
  std::map<std::tuple<std::string, std::string>, std::set<double>> deltas_;
  std::map<std::tuple<std::string, std::string, std::string>, std::set<std::string>> models_;
};

/// One row's figures, episode by episode in the group's order (the sums keep that order).
class RowTally {
 public:
  RowTally(ResultRow* row, const OraclePairs& oracle) : row_(*row), oracle_(oracle) {}

  void add(const EpisodeResult& e) {
    addOutcome(e);
    addCycles(e);
    addWhereItEnded(e);
    for (const auto& c : e.cycle_log) {
      lat_pred_.push_back(c.prediction_ms);
      lat_plan_.push_back(c.planning_ms);
      lat_ref_.push_back(c.refine_ms);
      lat_cycle_.push_back(c.prediction_ms + c.planning_ms);
    }
    if (e.success && !e.oracle) {
      if (const double* t = oracle_.timeFor(e)) {
        paired_t_ += e.time_to_goal_s;
        paired_o_ += *t;
        ++row_.oracle_pairs;
      }
    }
  }

  void finish() {
    finishRates();
    finishMeans();
    ResultRow& row = row_;
    if (row.has_promise && row.within_bound_sum > 0.0) {
      const Interval c = poissonMean95(row.within_collisions);
      row.within_ratio = row.within_collisions / row.within_bound_sum;
      row.within_ratio_ci95 = {{c[0] / row.within_bound_sum, c[1] / row.within_bound_sum}};
    }
    if (!left_.empty()) {
      row.timeout_distance_left_m = core::quantile(left_, 0.5, core::QuantileRule::kNearestRank);
      row.timeout_line_covered = core::quantile(covered_, 0.5, core::QuantileRule::kNearestRank);
    }
    row.latency_prediction = summarize(lat_pred_);
    row.latency_planning = summarize(lat_plan_);
    row.latency_refinement = summarize(lat_ref_);
    row.latency_cycle = summarize(lat_cycle_);
  }

 private:
  ResultRow& row_;
  const OraclePairs& oracle_;
  std::vector<double> promised_, estimate_, ttg_, clearance_, path_, jerk_;
  std::vector<double> left_, covered_, slow_, progress_;
  std::size_t n_fallback_ = 0, n_infeasible_ = 0, n_timeout_ = 0, n_approximate_ = 0;
  std::vector<double> lat_pred_, lat_plan_, lat_ref_, lat_cycle_;
  double paired_t_ = 0.0, paired_o_ = 0.0;

  void addOutcome(const EpisodeResult& e) {
    ResultRow& row = row_;
    row.successes += e.success ? 1 : 0;
    row.collisions += e.collision ? 1 : 0;
    row.collisions_robot_stopped += e.collision && e.collision_robot_stopped ? 1 : 0;
    row.collisions_unobserved += e.collision && e.collision_unobserved ? 1 : 0;
    row.collisions_walk_in +=
        e.collision && e.collision_robot_stopped && !e.collision_unobserved ? 1 : 0;
    row.collisions_avoidable +=
        e.collision && !e.collision_robot_stopped && !e.collision_unobserved ? 1 : 0;
    row.static_collisions += e.static_collision ? 1 : 0;
    row.timeouts += e.status == EpisodeStatus::kTimeout ? 1 : 0;
    row.left_map += e.status == EpisodeStatus::kLeftMap ? 1 : 0;
    row.errors += e.status == EpisodeStatus::kError ? 1 : 0;
    promised_.push_back(e.promised_risk);
    estimate_.push_back(e.promised_risk_estimate);
    if (e.success) ttg_.push_back(e.time_to_goal_s);
    if (std::isfinite(e.min_clearance_m)) clearance_.push_back(e.min_clearance_m);
    path_.push_back(e.path_length_m);
    jerk_.push_back(e.jerk_rms_mps3);
  }

  // The cycles' statuses and bounds, and the promise: per cycle within delta, or per drive.
  void addCycles(const EpisodeResult& e) {
    ResultRow& row = row_;
    row.cycles += e.cycle_log.size();
    bool any_infeasible = false, after_infeasible = false;
    double within_allocation = 0.0, over_allocation = 0.0;
    for (const auto& c : e.cycle_log) {
      if (row.per_drive) {
        const bool over = !(c.risk_bound <= c.allocation * (1.0 + 1e-9));
        (over ? over_allocation : within_allocation) += c.risk_bound;
        row.over_allocation_cycles += over ? 1 : 0;
      }
      n_fallback_ += c.status == "fallback" ? 1 : 0;
      n_timeout_ += c.status == "timeout" ? 1 : 0;
      n_approximate_ += c.status == "approximate" ? 1 : 0;
      if (c.status == "infeasible") {
        ++n_infeasible_;
        any_infeasible = true;
        if (e.collision && c.t_s <= e.collision_time_s + 1e-9 && e.collision_time_s - c.t_s <= 2.0)
          after_infeasible = true;
      }
      if (!row.per_drive)
        (withinDeltaStatus(c.status) ? row.within_bound_sum : row.over_bound_sum) += c.risk_bound;
    }
    const bool seen_collision = e.collision && !e.collision_unobserved;
    if (row.per_drive) {
      // The promise per drive: kept when the drive's summed executed bounds are within budget.
      const bool kept = e.promised_risk <= e.risk_budget * (1.0 + 1e-9);
      (kept ? row.within_bound_sum : row.over_bound_sum) += e.promised_risk;
      (kept ? row.within_collisions : row.over_collisions) += seen_collision ? 1 : 0;
      row.over_budget_episodes += kept ? 0 : 1;
      row.mean_promise_within_allocation += within_allocation;
      row.mean_promise_over_allocation += over_allocation;
    }
    row.episodes_with_infeasible += any_infeasible ? 1 : 0;
    row.collisions_after_infeasible += after_infeasible ? 1 : 0;
    // The episode ends at its first contact, so the contact lies in the last cycle's segment.
    if (!row.per_drive && seen_collision && !e.cycle_log.empty())
      ++(withinDeltaStatus(e.cycle_log.back().status) ? row.within_collisions
                                                      : row.over_collisions);
  }

  // Where a timed-out drive ended, the progress per cycle and the time spent nearly standing.
  void addWhereItEnded(const EpisodeResult& e) {
    if (std::isfinite(e.final_distance_m)) {
      if (e.status == EpisodeStatus::kTimeout) {
        left_.push_back(e.final_distance_m);
        if (e.straight_line_m > 0.0)
          covered_.push_back(1.0 - e.final_distance_m / e.straight_line_m);
      }
      if (e.cycles > 0) progress_.push_back((e.straight_line_m - e.final_distance_m) / e.cycles);
    }
    const double slow_s = timeBelowSpeed(e, 0.1);
    if (std::isfinite(slow_s)) slow_.push_back(slow_s);
  }

  void finishRates() {
    ResultRow& row = row_;
    const double n = static_cast<double>(row.episodes);
    row.success_rate = row.successes / n;
    row.collision_rate = row.collisions / n;
    row.success_ci95 = clopperPearson95(row.successes, row.episodes);
    row.collision_ci95 = clopperPearson95(row.collisions, row.episodes);
    row.collision_avoidable_rate = row.collisions_avoidable / n;
    row.collision_avoidable_ci95 = clopperPearson95(row.collisions_avoidable, row.episodes);
    row.promised_risk_ci95 = meanCi(promised_, &row.mean_promised_risk);
    row.mean_promise_within_allocation /= n;
    row.mean_promise_over_allocation /= n;
    const double nc = std::max<double>(1.0, static_cast<double>(row.cycles));
    row.fallback_rate = n_fallback_ / nc;
    row.infeasible_rate = n_infeasible_ / nc;
    row.timeout_cycle_rate = n_timeout_ / nc;
    row.approximate_rate = n_approximate_ / nc;
  }

  void finishMeans() {
    ResultRow& row = row_;
    double m = 0.0;
    meanCi(estimate_, &row.mean_promised_risk_estimate);
    if (!ttg_.empty()) {
      meanCi(ttg_, &m);
      row.time_to_goal_s = m;
    }
    if (row.oracle_pairs > 0 && paired_o_ > 0.0) row.time_to_goal_vs_oracle = paired_t_ / paired_o_;
    if (!clearance_.empty()) {
      meanCi(clearance_, &m);
      row.min_clearance_m = m;
    }
    meanCi(path_, &row.path_length_m);
    meanCi(jerk_, &row.jerk_rms_mps3);
    if (!slow_.empty()) meanCi(slow_, &row.slow_time_s);
    if (!progress_.empty()) meanCi(progress_, &row.progress_per_cycle_m);
  }
};

/// A row's identity from its first episode.
ResultRow rowHeader(const GroupKey& key, const EpisodeResult& f, std::size_t episodes) {
  ResultRow row;
  row.scenario = std::get<4>(key);
  row.predictor = f.predictor;
  row.risk_model = f.risk_model;
  row.controller = f.controller;
  row.delta = f.delta;
  row.motion = motionAndTracker(f);
  row.oracle = f.oracle;
  row.has_promise = f.has_promise;
  row.per_drive = f.has_promise && std::isfinite(f.risk_budget);
  row.episodes = episodes;
  return row;
}

}  // namespace

std::vector<ResultRow> aggregateEpisodes(const std::vector<EpisodeResult>& episodes) {
  const EpisodeGroups groups = groupEpisodes(episodes);
  const OraclePairs oracle(episodes);
  std::vector<ResultRow> rows;
  for (const auto& [key, list] : groups) {
    ResultRow row = rowHeader(key, *list.front(), list.size());
    RowTally tally(&row, oracle);
    for (const EpisodeResult* e : list) tally.add(*e);
    tally.finish();
    rows.push_back(std::move(row));
  }
  std::sort(rows.begin(), rows.end(), [](const ResultRow& a, const ResultRow& b) {
    const bool pa = isPooled(a.scenario), pb = isPooled(b.scenario);
    const double da = std::isfinite(a.delta) ? a.delta : 2.0;
    const double db = std::isfinite(b.delta) ? b.delta : 2.0;
    return std::make_tuple(a.predictor, a.risk_model, da, a.motion, !pa, a.scenario) <
           std::make_tuple(b.predictor, b.risk_model, db, b.motion, !pb, b.scenario);
  });
  return rows;
}

namespace {

json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json interval(const Interval& i) { return json::array({num(i[0]), num(i[1])}); }
json latency(const LatencySummary& s) {
  return {{"p50_ms", s.p50_ms}, {"p95_ms", s.p95_ms}, {"max_ms", s.max_ms}};
}

}  // namespace

std::string resultsJson(const std::vector<ResultRow>& rows) {
  json out = json::object();
  json list = json::array();
  for (const auto& r : rows) {
    json o;
    o["scenario"] = r.scenario;
    o["predictor"] = r.predictor;
    o["risk_model"] = r.risk_model;
    o["controller"] = r.controller;
    o["delta"] = num(r.delta);
    o["motion"] = r.motion;
    o["oracle"] = r.oracle;
    o["has_promise"] = r.has_promise;
    o["episodes"] = r.episodes;
    o["success_rate"] = r.success_rate;
    o["collision_rate"] = r.collision_rate;
    o["collision_avoidable_rate"] = r.collision_avoidable_rate;
    o["collisions"] = r.collisions;
    o["collisions_robot_stopped"] = r.collisions_robot_stopped;
    o["collisions_unobserved"] = r.collisions_unobserved;
    o["collisions_walk_in"] = r.collisions_walk_in;
    o["collisions_avoidable"] = r.collisions_avoidable;
    o["static_collisions"] = r.static_collisions;
    o["timeouts"] = r.timeouts;
    o["left_map"] = r.left_map;
    o["errors"] = r.errors;
    o["ci95"] = {{"collision_rate", interval(r.collision_ci95)},
                 {"collision_avoidable_rate", interval(r.collision_avoidable_ci95)},
                 {"success_rate", interval(r.success_ci95)},
                 {"mean_promised_risk", interval(r.promised_risk_ci95)}};
    o["mean_promised_risk"] = r.has_promise ? num(r.mean_promised_risk) : json(nullptr);
    o["mean_promised_risk_estimate"] =
        r.has_promise ? num(r.mean_promised_risk_estimate) : json(nullptr);
    o["time_to_goal_s"] = num(r.time_to_goal_s);
    o["time_to_goal_vs_oracle"] = num(r.time_to_goal_vs_oracle);
    o["oracle_pairs"] = r.oracle_pairs;
    o["min_clearance_m"] = num(r.min_clearance_m);
    o["path_length_m"] = num(r.path_length_m);
    o["jerk_rms_mps3"] = num(r.jerk_rms_mps3);
    o["fallback_rate"] = r.fallback_rate;
    o["infeasible_rate"] = r.infeasible_rate;
    o["timeout_cycle_rate"] = r.timeout_cycle_rate;
    o["approximate_rate"] = r.approximate_rate;
    o["episodes_with_infeasible"] = r.episodes_with_infeasible;
    o["collisions_after_infeasible"] = r.collisions_after_infeasible;
    o["cycles"] = r.cycles;
    o["promise_within_delta"] = r.has_promise ? json{{"bound_sum", r.within_bound_sum},
                                                     {"collisions", r.within_collisions},
                                                     {"ratio", num(r.within_ratio)},
                                                     {"ratio_ci95", interval(r.within_ratio_ci95)}}
                                              : json(nullptr);
    o["promise_over_delta"] =
        r.has_promise ? json{{"bound_sum", r.over_bound_sum}, {"collisions", r.over_collisions}}
                      : json(nullptr);
    o["per_drive"] = r.per_drive;
    o["promise_per_drive"] =
        r.per_drive
            ? json{{"budget", num(r.delta)},
                   {"over_budget_episodes", r.over_budget_episodes},
                   {"over_budget_rate", r.over_budget_episodes / std::max(1.0, double(r.episodes))},
                   {"over_allocation_cycles", r.over_allocation_cycles},
                   {"mean_within_allocation", r.mean_promise_within_allocation},
                   {"mean_over_allocation", r.mean_promise_over_allocation}}
            : json(nullptr);
    o["arrival"] = {{"timeout_distance_left_m", num(r.timeout_distance_left_m)},
                    {"timeout_line_covered", num(r.timeout_line_covered)},
                    {"slow_time_s", num(r.slow_time_s)},
                    {"progress_per_cycle_m", num(r.progress_per_cycle_m)}};
    o["latency_p95_ms"] = r.latency_cycle.p95_ms;
    o["latency_ms"] = {{"prediction", latency(r.latency_prediction)},
                       {"planning", latency(r.latency_planning)},
                       {"refinement", latency(r.latency_refinement)},
                       {"cycle", latency(r.latency_cycle)}};
    list.push_back(std::move(o));
  }
  out["results"] = std::move(list);
  return out.dump(1);
}

namespace {

std::string pct(double x, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << 100.0 * x;
  return os.str();
}

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

std::string method(const ResultRow& r) {
  if (r.controller != "planner") {
    std::string m = r.controller + " (" + r.predictor + ")";
    if (r.motion != "replay") m += " [" + r.motion + "]";
    return m;
  }
  std::string m = r.predictor;
  if (r.risk_model != "chance") m += " + " + r.risk_model;
  if (r.oracle && r.predictor.find("oracle") == std::string::npos) m += " (oracle)";
  if (r.motion != "replay") m += " [" + r.motion + "]";
  return m;
}

/// x in percent with its interval: "12.3 (10.1-14.8)".
std::string pctWithCi(double x, const Interval& c, int digits = 1) {
  return pct(x, digits) + " (" + pct(c[0], digits) + "-" + pct(c[1], digits) + ")";
}

/// The outcome table of one delta's rows (success, collisions, time to goal, latency), then a
/// note when an episode ended in an internal error.
void outcomeTable(std::ostringstream& os, double d, const std::vector<const ResultRow*>& list) {
  os << "\n"
     << (d > 1.0 ? "Without a delta (static-only `none`, mean-plus-margin, conformal sets)"
                 : "delta = " + fmtDelta(d))
     << "\n\n| predictor | scenario | episodes | success % (95 % CI) | collision % (95 % CI) | "
        "walk-in / unseen | avoidable % (95 % CI) | timeouts | time to goal s | vs oracle | "
        "min clearance m | cycle p95 ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t errors = 0;
  for (const ResultRow* r : list) {
    errors += r->errors;
    // An episode that ended in an internal error is no result: the row says so instead of a
    // success rate that counts it as a failure.
    os << "| " << method(*r) << " | " << r->scenario << " | " << r->episodes << " | "
       << (r->errors > 0 ? "**ERROR: " + std::to_string(r->errors) + " of " +
                               std::to_string(r->episodes) + " episodes failed to run**"
                         : pctWithCi(r->success_rate, r->success_ci95))
       << " | " << pctWithCi(r->collision_rate, r->collision_ci95) << " | " << r->collisions_walk_in
       << " / " << r->collisions_unobserved << " | "
       << pctWithCi(r->collision_avoidable_rate, r->collision_avoidable_ci95) << " | "
       << r->timeouts << " | " << fixed(r->time_to_goal_s, 1) << " | "
       << (std::isfinite(r->time_to_goal_vs_oracle)
               ? fixed(r->time_to_goal_vs_oracle, 3) + " (" + std::to_string(r->oracle_pairs) + ")"
               : std::string("-"))
       << " | " << fixed(r->min_clearance_m, 2) << " | " << fixed(r->latency_cycle.p95_ms, 1)
       << " |\n";
  }
  if (errors > 0)
    os << "\n**" << errors
       << " episode(s) ended in an internal error** (status \"error\"; the message of each is "
          "in its episodes file): the rows marked ERROR are not results.\n";
}

/// The table of one delta's rows on what the promise covers, and on arrival.
void promiseTable(std::ostringstream& os, double d, const std::vector<const ResultRow*>& list) {
  os << "\nThe promise on what it covers, and arrival"
     << (d > 1.0 ? "" : " (delta = " + fmtDelta(d) + ")")
     << "\n\n| predictor | scenario | within delta: bound sum | seen-in-time collisions | "
        "per unit promised (95 % CI) | over delta: cycles % | episodes % | collisions <= 2 s "
        "after | union bound % (estimate .. bound) | braking cycles % | timeouts: distance "
        "left m | line covered % | below 0.1 m/s s | progress m/cycle |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ResultRow* r : list) {
    const double n = std::max<double>(1.0, static_cast<double>(r->episodes));
    os << "| " << method(*r) << " | " << r->scenario << " | ";
    if (r->has_promise) {
      os << fixed(r->within_bound_sum, 3) << " | " << r->within_collisions << " | "
         << (std::isfinite(r->within_ratio)
                 ? fixed(r->within_ratio, 2) + " (" + fixed(r->within_ratio_ci95[0], 2) + "-" +
                       fixed(r->within_ratio_ci95[1], 2) + ")"
                 : std::string("-"))
         << " | ";
    } else {
      os << "- | - | - | ";
    }
    os << pct(r->infeasible_rate, 2) << " | " << pct(r->episodes_with_infeasible / n) << " | "
       << r->collisions_after_infeasible << " | "
       << (r->has_promise
               ? pct(r->mean_promised_risk_estimate, 2) + " .. " + pct(r->mean_promised_risk, 2)
               : std::string("-"))
       << " | " << pct(r->fallback_rate, 2) << " | " << fixed(r->timeout_distance_left_m, 2)
       << " | " << (std::isfinite(r->timeout_line_covered) ? pct(r->timeout_line_covered) : "-")
       << " | " << fixed(r->slow_time_s, 1) << " | " << fixed(r->progress_per_cycle_m, 3) << " |\n";
  }
}

/// The table of one delta's rows that promise per drive (budget = d); nothing when none does.
void perDriveTable(std::ostringstream& os, double d, const std::vector<const ResultRow*>& list) {
  bool any_per_drive = false;
  for (const ResultRow* r : list) any_per_drive |= r->per_drive;
  if (!any_per_drive) return;
  os << "\nOne promise per drive (budget = " << fmtDelta(d)
     << "): the drives within budget (promise at most the budget) hold the promise's test "
        "above; the others are its own failure\n\n| predictor | scenario | over budget: "
        "episodes % (95 % CI) | cycles over their allocation % | mean promise: within "
        "allocations | over them |\n|---|---|---|---|---|---|\n";
  for (const ResultRow* r : list) {
    if (!r->per_drive) continue;
    const Interval c = clopperPearson95(r->over_budget_episodes, r->episodes);
    os << "| " << method(*r) << " | " << r->scenario << " | "
       << pctWithCi(r->over_budget_episodes / std::max(1.0, double(r->episodes)), c) << " | "
       << pct(r->over_allocation_cycles / std::max(1.0, double(r->cycles)), 2) << " | "
       << fixed(r->mean_promise_within_allocation, 4) << " | "
       << fixed(r->mean_promise_over_allocation, 4) << " |\n";
  }
}

}  // namespace

std::string resultsMarkdown(const std::vector<ResultRow>& rows) {
  std::map<double, std::vector<const ResultRow*>> by_delta;
  for (const auto& r : rows) by_delta[std::isfinite(r.delta) ? r.delta : 2.0].push_back(&r);
  std::ostringstream os;
  for (const auto& [d, list] : by_delta) {
    outcomeTable(os, d, list);
    promiseTable(os, d, list);
    perDriveTable(os, d, list);
  }
  return os.str();
}

std::string realizedVsPromisedSvg(const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> use;
  bool any_pooled = false;
  for (const auto& r : rows) any_pooled |= isPooled(r.scenario) && r.has_promise;
  // The set model's bound is alpha per agent and instant, not a chance constraint's: left out.
  for (const auto& r : rows)
    if (r.has_promise && r.risk_model.rfind("set:", 0) != 0 &&
        (!any_pooled || isPooled(r.scenario)))
      use.push_back(&r);
  std::map<double, std::vector<const ResultRow*>> by_delta;
  for (const ResultRow* r : use) by_delta[r->delta].push_back(r);
  const double floor = 1e-4;            // a count of 0 is drawn here, as an open circle
  std::map<std::string, int> color_of;  // one method, one colour in every panel
  std::vector<detail::LinePanel> panels;
  for (const auto& [delta, list] : by_delta) {
    detail::LinePanel panel;
    panel.title = "delta = " + fmtDelta(delta);
    panel.x_label = "promised (summed bound within delta) per episode";
    panel.y_label = "realized collisions within delta per episode";
    panel.x_log = panel.y_log = panel.x_fixed = true;
    panel.x_min = panel.y_min = floor;
    panel.x_max = panel.y_max = 1.0;
    detail::LineSeries diagonal;
    diagonal.label = "realized = promised";
    diagonal.x = diagonal.y = {floor, 1.0};
    diagonal.dashed = true;
    panel.series.push_back(diagonal);
    for (const ResultRow* r : list) {
      detail::LineSeries point;
      const std::string name = method(*r) + (r->scenario == kPooledReplace ? " (replace)" : "");
      point.label = name + " (" + std::to_string(r->episodes) + ")";
      point.color = color_of.emplace(name, static_cast<int>(color_of.size()) % 10).first->second;
      point.line = false;
      point.markers = true;
      const double n = std::max<double>(1.0, static_cast<double>(r->episodes));
      const Interval ci = poissonMean95(r->within_collisions);
      point.x = {std::max(floor, r->within_bound_sum / n)};
      point.y = {std::max(floor, r->within_collisions / n)};
      point.y_lo = {std::max(floor, ci[0] / n)};
      point.y_hi = {std::max(floor, ci[1] / n)};
      point.hollow = {r->within_collisions == 0};
      panel.series.push_back(point);
    }
    panels.push_back(panel);
  }
  return detail::renderSvg(
      panels,
      std::string("Seen-in-time collisions within delta against the summed within-delta bound, "
                  "per episode") +
          (any_pooled ? ", ETH/UCY pooled" : ""),
      {"Dot: collisions with pedestrians seen in time that began in a cycle within delta (open: "
       "none, drawn at the floor 1e-4).",
       "Bars: exact Poisson 95 % interval of that count, per episode. Over-delta escapes are not "
       "in it (report.md lists them apart)."});
}

std::string marginSweepSvg(const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> use;
  bool any_pooled = false;
  for (const auto& r : rows)
    any_pooled |= r.scenario == kPooledRecorded && r.risk_model.rfind("margin:", 0) == 0;
  std::string scene;
  for (const auto& r : rows) {
    if (r.risk_model.rfind("margin:", 0) != 0) continue;
    if (any_pooled ? r.scenario != kPooledRecorded : (!scene.empty() && r.scenario != scene))
      continue;
    scene = r.scenario;
    use.push_back(&r);
  }
  if (use.empty()) return {};
  const auto marginOf = [](const ResultRow* r) { return std::stod(r->risk_model.substr(7)); };
  std::sort(use.begin(), use.end(),
            [&](const ResultRow* a, const ResultRow* b) { return marginOf(a) < marginOf(b); });
  detail::LinePanel panel;
  panel.x_label = "margin (m)";
  panel.y_label = "rate";
  panel.x_fixed = true;
  panel.x_min = 0.0;
  panel.x_max = 0.7;
  for (const bool success : {false, true}) {
    detail::LineSeries s;
    s.label = success ? "success rate" : "collision rate";
    s.color = success ? 2 : 1;
    s.markers = true;
    for (const ResultRow* r : use) {
      const Interval& ci = success ? r->success_ci95 : r->collision_ci95;
      s.x.push_back(marginOf(r));
      s.y.push_back(success ? r->success_rate : r->collision_rate);
      s.y_lo.push_back(ci[0]);
      s.y_hi.push_back(ci[1]);
    }
    panel.series.push_back(s);
  }
  return detail::renderSvg(
      {panel}, "Mean-plus-margin planner (" + use.front()->predictor + " means), " + scene);
}

}  // namespace covnav::scenarios
