#include "covnav/scenarios/closed_loop/evaluation.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include "covnav/core/atomic_file.h"

#include "covnav/core/error.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/closed_loop/replay.h"
#include "covnav/scenarios/closed_loop/results.h"
#include "covnav/scenarios/plan_once.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 14695981039346656037ULL) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string hex(std::uint64_t h) {
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string canonicalOrEmpty(const std::string& path) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

std::vector<Scenario> loadEvaluationScenarios(const EvaluationOptions& o) {
  std::vector<Scenario> scenarios;
  std::map<std::string, std::string> file_of_name;
  for (const auto& f : o.scenario_files) {
    scenarios.push_back(loadScenario(f, loopPredictorNames()));
    if (const std::string problem = modelSetProblem(scenarios.back()); !problem.empty())
      throw Error(problem);
    const auto [it, fresh] = file_of_name.emplace(scenarios.back().name, f);
    if (!fresh)
      throw Error(f + ": scenario name '" + scenarios.back().name + "' is also the name of " +
                  it->second +
                  " (the same file given twice, or a copy): a run keys its episodes by name; give "
                  "each scenario its own name");
  }
  if (!o.data_root.empty())
    for (const auto& s : scenarios)
      if (s.crowd.kind == CrowdSource::Kind::kRecorded)
        checkEpisodeTimes(s, loadCrowd(s, o.data_root));
  return scenarios;
}

std::string scenarioFileId(const std::string& path) {
  return "fnv1a64:" + hex(fnv1a(readBytes(path)));
}

std::string buildIdentity() {
  static const std::string id = [] {
    std::uint64_t h = fnv1a(readBytes("/proc/self/exe"));
    std::ifstream maps("/proc/self/maps");
    std::set<std::string> libs;
    for (std::string line; std::getline(maps, line);) {
      const auto slash = line.find('/');
      if (slash == std::string::npos) continue;
      const std::string path = line.substr(slash);
      if (fs::path(path).filename().string().rfind("libcovnav", 0) == 0) libs.insert(path);
    }
    for (const auto& lib : libs) h = fnv1a(readBytes(lib), h);
    return "fnv1a64:" + hex(h);
  }();
  return id;
}

ShardLock::ShardLock(const std::string& out_dir, std::size_t index, std::size_t count) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error("cannot create the output folder " + out_dir + ": " + ec.message());
  const std::string name = ".lock_" + std::to_string(index) + "of" + std::to_string(count);
  const std::string path = (fs::path(out_dir) / name).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error("cannot create the lock file " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw Error(out_dir + ": shard " + std::to_string(index) + "/" + std::to_string(count) +
                  " is being run into this folder by another process (" + name +
                  " is locked); wait for it to end, or write to another folder");
    throw Error("cannot lock " + path + ": " + std::strerror(err));
  }
}

ShardLock::~ShardLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

namespace {

/// The fields of TrackerOptions in the options' JSON.
const std::pair<const char*, double TrackerOptions::*> kTrackerFields[] = {
    {"noise_m", &TrackerOptions::noise_m},           {"dropout", &TrackerOptions::dropout},
    {"latency_ms", &TrackerOptions::latency_ms},     {"range_m", &TrackerOptions::range_m},
    {"ghosts_per_s", &TrackerOptions::ghosts_per_s}, {"inflate_m", &TrackerOptions::inflate_m}};

/// j[key] as a T; throws covnav::Error naming the key when it is missing or of another type.
template <typename T>
void readField(const json& j, const char* key, T* out) {
  try {
    *out = j.at(key).get<T>();
  } catch (const json::exception& e) {
    throw Error(std::string("run options: field '") + key + "': " + e.what());
  }
}

}  // namespace

std::string evaluationOptionsToJson(const EvaluationOptions& o) {
  json tracker = nullptr;
  if (o.tracker) {
    tracker = json::object();
    for (const auto& [key, member] : kTrackerFields) tracker[key] = (*o.tracker).*member;
  }
  const planner::PlannerOptions& p = o.planner;
  const json j = {{"scenario_files", o.scenario_files},
                  {"predictors", o.predictors},
                  {"risk_models", o.risk_models},
                  {"deltas", o.deltas},
                  {"risk_budgets", o.risk_budgets},
                  {"budget_pace", o.budget_pace},
                  {"budget_plan_delta", o.budget_plan_delta},
                  {"watch_s", o.watch_s},
                  {"reveal_each_step", o.reveal_each_step},
                  {"controllers", o.controllers},
                  {"risk_temporal", o.risk_temporal},
                  {"episodes", o.episodes},
                  {"only_episodes", o.only_episodes},
                  {"shard_index", o.shard_index},
                  {"shard_count", o.shard_count},
                  {"data_root", o.data_root},
                  {"models_dir", o.models_dir},
                  {"out_dir", o.out_dir},
                  {"motion", pedestrianMotionName(o.motion)},
                  {"tracker", tracker},
                  {"planner",
                   {{"iterations", p.iterations},
                    {"deadline_ms", p.deadline_ms},
                    {"cpu_time_budget", p.cpu_time_budget},
                    {"refine", p.refine},
                    {"refine_iterations", p.refine_iterations}}},
                  {"seed", o.seed},
                  {"replays", o.replays}};
  return j.dump();
}

EvaluationOptions evaluationOptionsFromJson(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("run options: not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw Error("run options: not a JSON object");
  EvaluationOptions o;
  readField(j, "scenario_files", &o.scenario_files);
  readField(j, "predictors", &o.predictors);
  readField(j, "risk_models", &o.risk_models);
  readField(j, "deltas", &o.deltas);
  readField(j, "risk_budgets", &o.risk_budgets);
  readField(j, "controllers", &o.controllers);
  readField(j, "risk_temporal", &o.risk_temporal);
  readField(j, "budget_pace", &o.budget_pace);
  readField(j, "budget_plan_delta", &o.budget_plan_delta);
  readField(j, "watch_s", &o.watch_s);
  readField(j, "reveal_each_step", &o.reveal_each_step);
  readField(j, "episodes", &o.episodes);
  readField(j, "only_episodes", &o.only_episodes);
  readField(j, "shard_index", &o.shard_index);
  readField(j, "shard_count", &o.shard_count);
  readField(j, "data_root", &o.data_root);
  readField(j, "models_dir", &o.models_dir);
  readField(j, "out_dir", &o.out_dir);
  std::string motion;
  readField(j, "motion", &motion);
  o.motion = parsePedestrianMotion(motion);
  if (!j.contains("tracker")) throw Error("run options: field 'tracker' is missing");
  if (!j["tracker"].is_null()) {
    TrackerOptions t;
    for (const auto& [key, member] : kTrackerFields) readField(j["tracker"], key, &(t.*member));
    o.tracker = t;
  }
  if (!j.contains("planner")) throw Error("run options: field 'planner' is missing");
  const json& p = j["planner"];
  readField(p, "iterations", &o.planner.iterations);
  readField(p, "deadline_ms", &o.planner.deadline_ms);
  readField(p, "cpu_time_budget", &o.planner.cpu_time_budget);
  readField(p, "refine", &o.planner.refine);
  readField(p, "refine_iterations", &o.planner.refine_iterations);
  readField(j, "seed", &o.seed);
  readField(j, "replays", &o.replays);
  return o;
}

std::string runManifestJson(const EvaluationOptions& o) {
  json j = json::object();
  j["covnav_run_manifest"] = 1;
  j["build"] = buildIdentity();
  const planner::PlannerOptions& p = o.planner;
  j["iterations"] = p.iterations;
  j["cpu_deadline_ms"] = p.iterations == 0 ? json(p.deadline_ms) : json(nullptr);
  j["refine"] = p.refine;
  j["refine_iterations"] = p.refine && p.iterations > 0 ? json(p.refine_iterations) : json(nullptr);
  j["seed"] = o.seed;
  j["models_dir"] = canonicalOrEmpty(o.models_dir);
  j["data_root"] = canonicalOrEmpty(o.data_root);
  return j.dump(2);
}

namespace {

constexpr const char* kManifestName = "run_manifest.json";

/// What differs between two manifests, "" when nothing: "seed: 1 in the folder, 2 now; ...".
std::string manifestDifference(const json& was, const json& now, const std::string& was_name,
                               const std::string& now_name) {
  std::string out;
  std::set<std::string> keys;
  for (const auto& [k, v] : was.items()) keys.insert(k);
  for (const auto& [k, v] : now.items()) keys.insert(k);
  for (const auto& k : keys) {
    const json a = was.contains(k) ? was[k] : json(nullptr);
    const json b = now.contains(k) ? now[k] : json(nullptr);
    if (a == b) continue;
    out += (out.empty() ? "" : "; ") + k + ": " + a.dump() + " " + was_name + ", " + b.dump() +
           " " + now_name;
    if (k == "build") out += " (another covnav build)";
  }
  return out;
}

json readManifest(const std::string& path) {
  try {
    return json::parse(readBytes(path));
  } catch (const json::exception& e) {
    throw Error(path + ": not a valid run manifest: " + e.what());
  }
}

}  // namespace

void checkRunManifest(const EvaluationOptions& o) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) throw Error("cannot create the output folder " + o.out_dir + ": " + ec.message());
  const std::string path = (fs::path(o.out_dir) / kManifestName).string();
  const std::string mine = runManifestJson(o);
  if (!fs::exists(path, ec)) {
    // Create it only if no other process did meanwhile: a whole file linked into place.
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
      std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
      f << mine << "\n";
      if (!f.flush()) throw Error("cannot write " + tmp);
    }
    const int rc = ::link(tmp.c_str(), path.c_str());
    const int err = errno;
    fs::remove(tmp, ec);
    if (rc == 0) return;
    if (err != EEXIST) throw Error("cannot write " + path + ": " + std::strerror(err));
  }
  const std::string diff =
      manifestDifference(readManifest(path), json::parse(mine), "in the folder", "now");
  if (!diff.empty())
    throw Error(o.out_dir + " holds episodes run with other settings (" + path + "): " + diff +
                "; resume with the folder's settings, or write to another folder");
}

planner::PlannerOptions evaluationPlannerDefaults() {
  planner::PlannerOptions p;
  p.iterations = 600;
  p.refine_iterations = 10;
  p.cpu_time_budget = true;  // latencies (and a deadline) in thread CPU time
  return p;
}

void applyEvaluationBudget(const planner::PlannerOptions& budget, planner::PlannerOptions* plan) {
  plan->iterations = budget.iterations;
  plan->deadline_ms = budget.deadline_ms;
  plan->cpu_time_budget = budget.cpu_time_budget;
  plan->refine = budget.refine;
  plan->refine_iterations = budget.refine_iterations;
}

std::string riskTemporalProblem(const std::string& name) {
  if (name.empty()) return "";
  try {
    planner::CrowdRiskOptions().parseTemporal(name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string EvaluationOptions::validate() const {
  std::ostringstream os;
  if (scenario_files.empty()) {
    os << "no scenario file given";
  } else if (shard_count == 0 || shard_index >= shard_count) {
    os << "shard " << shard_index << "/" << shard_count
       << " is not a shard (need 0 <= index < count)";
  } else if (risk_models.empty()) {
    os << "no risk model given";
  } else if (tracker && !tracker->validate().empty()) {
    os << tracker->validate();
  } else if (tracker && tracker->active() &&
             std::any_of(predictors.begin(), predictors.end(), readsTheReplayedFuture)) {
    os << "the oracle sees the future, not a tracker's output: run it without --tracker-*";
  } else if (!(budget_pace == 0.0 || (budget_pace > 0.0 && budget_pace <= 100.0))) {
    os << "the budget pace must be 0 (the scenario's) or in (0, 100], got " << budget_pace;
  } else if (!(budget_plan_delta < 0.0 || (budget_plan_delta >= 0.0 && budget_plan_delta < 1.0))) {
    os << "the budget's plan delta must be negative (the scenario's), 0 (off) or in (0, 1), got "
       << budget_plan_delta;
  } else if (!(watch_s >= 0.0 && watch_s <= 600.0)) {
    os << "the watch before a drive must be in [0, 600] s, got " << watch_s;
  } else if (deltas.empty() && risk_budgets.empty()) {
    os << "no delta or risk budget given";
  } else if (const std::string budget = planner.validate(); !budget.empty()) {
    os << budget;
  } else if (out_dir.empty()) {
    os << "no output folder given";
  } else if (const std::string temporal = riskTemporalProblem(risk_temporal); !temporal.empty()) {
    os << temporal;
  } else {
    for (double d : deltas) {  // each delta of the sweep under the planner's rule
      planner::PlannerOptions p = planner;
      p.delta = d;
      if (const std::string problem = p.validate(); !problem.empty()) {
        os << problem;
        break;
      }
    }
    for (double d : risk_budgets)
      if (!(d > 0.0 && d < 1.0)) {
        os << "a risk budget per drive must be in (0, 1), got " << d;
        break;
      }
    for (const auto& c : controllers)
      if (const std::string problem = navigation::validateController({c, {}}); !problem.empty()) {
        os << problem;
        break;
      }
    for (const auto& m : risk_models) {
      planner::CrowdRiskOptions r;
      try {
        r.parseModel(m);
      } catch (const Error& e) {
        os << e.what();
        break;
      }
    }
  }
  return os.str();
}

std::vector<EvaluationTask> evaluationTasks(const EvaluationOptions& o,
                                            const std::vector<Scenario>& scenarios) {
  std::vector<EvaluationTask> out;
  const std::set<std::size_t> only(o.only_episodes.begin(), o.only_episodes.end());
  std::set<std::size_t> found;
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::size_t n =
        o.episodes == 0 ? s.episodes.size() : std::min(o.episodes, s.episodes.size());
    // The episode indices this run drives, in order.
    std::vector<std::size_t> indices;
    for (std::size_t e = 0; e < n; ++e)
      if (only.empty() || only.count(e) > 0) indices.push_back(e);
    found.insert(indices.begin(), indices.end());
    const std::vector<std::string> predictors =
        o.predictors.empty() ? std::vector<std::string>{s.predictor} : o.predictors;
    const std::vector<std::string> controllers =
        o.controllers.empty() ? std::vector<std::string>{s.controller.name} : o.controllers;
    for (const auto& c : controllers) {
      if (c == "planner") continue;
      for (const auto& p : predictors)
        for (const std::size_t e : indices) {
          EvaluationTask t{si, p, "none", std::numeric_limits<double>::quiet_NaN(), e};
          t.controller = c;
          out.push_back(t);
        }
    }
    if (std::find(controllers.begin(), controllers.end(), "planner") == controllers.end()) continue;
    for (const auto& p : predictors) {
      // `none` plans against static obstacles only: no risk model, no delta, one run.
      const std::vector<std::string> models =
          p == kNoPredictorName ? std::vector<std::string>{"chance"} : o.risk_models;
      for (const auto& m : models) {
        planner::CrowdRiskOptions r;
        r.parseModel(m);
        // Only a promise per plan is swept over deltas (and risk budgets).
        if (p == kNoPredictorName ||
            planner::makeRiskModel(r)->promise() != planner::RiskPromise::kPerPlan) {
          for (const std::size_t e : indices)
            out.push_back({si, p, r.modelName(), std::numeric_limits<double>::quiet_NaN(), e});
          continue;
        }
        for (double d : o.deltas)
          for (const std::size_t e : indices) out.push_back({si, p, r.modelName(), d, e});
        // Each --risk-budget; without one, the scenario's own risk_budget when it sets one.
        std::vector<double> budgets = o.risk_budgets;
        if (budgets.empty() && s.risk_budget > 0.0) budgets = {s.risk_budget};
        for (double d : budgets)
          for (const std::size_t e : indices) out.push_back({si, p, r.modelName(), d, e, true});
      }
    }
  }
  for (const std::size_t e : only)
    if (found.count(e) == 0)
      throw Error("episode " + std::to_string(e) +
                  ": no scenario of the run has it (episodes are 0-based, within --episodes)");
  return out;
}

std::vector<EvaluationTask> shardTasks(const std::vector<EvaluationTask>& tasks, std::size_t index,
                                       std::size_t count) {
  std::vector<EvaluationTask> out;
  for (std::size_t i = index; i < tasks.size(); i += count) out.push_back(tasks[i]);
  return out;
}

std::string episodesFileName(std::size_t index, std::size_t count) {
  return "episodes_" + std::to_string(index) + "of" + std::to_string(count) + ".jsonl";
}

ClosedLoopOptions taskLoopOptions(const EvaluationOptions& o, const Scenario& s,
                                  const EvaluationTask& t) {
  ClosedLoopOptions lo = closedLoopOptionsFor(s);
  lo.predictor = t.predictor;
  if (t.controller != lo.controller.name) lo.controller = {t.controller, {}};
  lo.models_dir = o.models_dir;
  lo.data_root = o.data_root;
  lo.motion = o.motion;
  if (o.tracker) lo.tracker = *o.tracker;
  lo.seed = o.seed;
  lo.record_trace = o.replays;
  // The task says whether the promise is per drive (its delta the budget) or per plan; a
  // controller has neither (the planner's fields stay as they are, unused).
  lo.risk_budget = t.per_drive ? t.delta : 0.0;
  if (o.budget_pace > 0.0) lo.budget_pace = o.budget_pace;
  if (o.budget_plan_delta >= 0.0) lo.budget_plan_delta = o.budget_plan_delta;
  lo.watch_s = o.watch_s;
  lo.reveal_each_step = o.reveal_each_step;
  if (t.controller != "planner") return lo;
  lo.planner.risk.parseModel(t.risk_model);
  if (!o.risk_temporal.empty()) lo.planner.risk.parseTemporal(o.risk_temporal);
  if (!t.per_drive && std::isfinite(t.delta)) lo.planner.delta = t.delta;
  applyEvaluationBudget(o.planner, &lo.planner);
  return lo;
}

namespace {

std::string deltaText(const EvaluationTask& t) {
  if (!std::isfinite(t.delta)) return "nodelta";
  std::ostringstream os;
  os << (t.per_drive ? "budget" : "") << t.delta;
  return os.str();
}

std::string methodText(const EvaluationTask& t) {
  return t.controller == "planner" ? t.risk_model + "_" + deltaText(t) : t.controller;
}

std::string fileSafe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return s;
}

}  // namespace

namespace {

/// The episodes this shard's file already holds (a resumed run), each once, their keys in
/// `done`. A run stopped while writing leaves a last line without its newline: it is dropped from
/// the file (that episode runs again) and said so; any other bad line is an error naming
/// file:line.
std::vector<EpisodeResult> resumeEpisodes(const std::string& file,
                                          const std::vector<Scenario>& scenarios,
                                          const std::vector<std::string>& ids,
                                          std::set<std::string>* done) {
  std::vector<EpisodeResult> results;
  if (!fs::exists(file)) return results;
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    text = os.str();
  }
  if (!text.empty() && text.back() != '\n') {
    const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    std::cerr << "covnav run: " << file << ": dropping an unfinished last line ("
              << text.size() - keep << " bytes)\n";
    text.resize(keep);
    core::writeFileAtomic(file, text);
  }
  forEachEpisodeInFile(file, [&](EpisodeResult&& r, const std::string&) {
    // A line from before scenario ids were recorded: the file of its name in this run.
    if (r.scenario_id.empty())
      for (std::size_t i = 0; i < scenarios.size(); ++i)
        if (scenarios[i].name == r.scenario) r.scenario_id = ids[i];
    if (done->insert(episodeKey(r)).second) results.push_back(std::move(r));
  });
  return results;
}

/// The key fields of task t's episode as the runner records them (episodeKey()), to tell
/// whether a resumed run has it already.
EpisodeResult taskProbe(const EvaluationOptions& o, const Scenario& s, const std::string& id,
                        const EvaluationTask& t, const ClosedLoopOptions& lo) {
  EpisodeResult probe;
  probe.scenario = s.name;
  probe.scenario_id = id;
  probe.episode = t.episode;
  probe.predictor = t.predictor;
  probe.risk_model = recordedRiskModel(lo);  // as the runner records it
  probe.controller = lo.controller.name;
  probe.delta = t.delta;
  probe.motion = pedestrianMotionName(o.motion);
  probe.tracker = lo.tracker.describe();
  return probe;
}

/// The HTML replay and the SVG picture of task t's episode r in replay_dir.
void writeTaskReplay(const std::string& replay_dir, const Scenario& s, const EvaluationTask& t,
                     const EpisodeResult& r) {
  const std::string stem = fileSafe(s.name + "_" + t.predictor + "_" + methodText(t) + "_ep" +
                                    std::to_string(t.episode)) +
                           (r.collision ? "_collision" : "");
  writeReplayHtml((fs::path(replay_dir) / (stem + ".html")).string(), s, r);
  writeEpisodeSvg((fs::path(replay_dir) / (stem + ".svg")).string(), s, r);
}

}  // namespace

std::vector<EpisodeResult> runEvaluation(const EvaluationOptions& o,
                                         const EvaluationProgress& progress) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("closed-loop evaluation: " + problem);
  if (const std::string unknown = loopPredictorsProblem(o.predictors); !unknown.empty())
    throw Error(unknown);
  const std::vector<Scenario> scenarios = loadEvaluationScenarios(o);
  std::vector<std::string> ids;
  for (const auto& f : o.scenario_files) ids.push_back(scenarioFileId(f));
  const std::vector<EvaluationTask> mine =
      shardTasks(evaluationTasks(o, scenarios), o.shard_index, o.shard_count);

  const ShardLock lock(o.out_dir, o.shard_index, o.shard_count);
  checkRunManifest(o);
  std::error_code ec;
  const std::string file =
      (fs::path(o.out_dir) / episodesFileName(o.shard_index, o.shard_count)).string();
  std::set<std::string> done;
  std::vector<EpisodeResult> results = resumeEpisodes(file, scenarios, ids, &done);
  std::ofstream out(file, std::ios::app);
  if (!out) throw Error("cannot append to " + file);
  const std::string replay_dir = (fs::path(o.out_dir) / "replays").string();
  if (o.replays) fs::create_directories(replay_dir, ec);

  // One runner per (scenario, predictor, method) group of consecutive tasks.
  std::unique_ptr<ClosedLoopRunner> runner;
  std::string runner_key;
  std::set<std::string> replayed_groups;
  std::size_t count = results.size();
  for (const EvaluationTask& t : mine) {
    const Scenario& s = scenarios[t.scenario];
    const ClosedLoopOptions lo = taskLoopOptions(o, s, t);
    if (done.count(episodeKey(taskProbe(o, s, ids[t.scenario], t, lo)))) continue;
    const std::string group = s.name + "|" + t.predictor + "|" + methodText(t);
    if (group != runner_key) {
      runner.reset();
      runner = std::make_unique<ClosedLoopRunner>(s, lo);
      runner_key = group;
    }
    EpisodeResult r = runner->run(t.episode);
    r.scenario_id = ids[t.scenario];
    if (o.replays && (replayed_groups.insert(group).second || r.collision))
      writeTaskReplay(replay_dir, s, t, r);
    r.trace = {};
    out << episodeToJson(r) << "\n";
    out.flush();
    if (!out) throw Error("cannot write to " + file);
    ++count;
    if (progress) progress(count, mine.size(), r);
    results.push_back(std::move(r));
  }
  return results;
}

namespace {

/// report.md: what the report counts, the tables, the plots (the margin sweep when drawn).
std::string reportMarkdown(std::size_t episodes, std::size_t folders,
                           const std::vector<ResultRow>& rows, bool margin_plot) {
  std::ostringstream md;
  md << "# Closed-loop report\n\n"
     << episodes << " episodes from " << folders
     << " folder(s). Collision: robot and pedestrian discs overlap at any instant (continuous "
        "time); \"standing / unseen\": of those, the robot was at most 0.05 m/s at the contact "
        "(a replayed pedestrian walked into it) / the pedestrian was seen too late to stop for "
        "(first observed less than a replanning period plus the braking time before the "
        "contact). "
        "Promised: the mean over episodes of the lower "
        "estimate (largest per-instant probability) and of the union bound over the executed "
        "plan segments. Intervals: Clopper-Pearson 95 %.\n"
     << resultsMarkdown(rows) << "\n![realized vs promised](realized_vs_promised.svg)\n";
  if (margin_plot) md << "\n![margin sweep](margin_sweep.svg)\n";
  return md.str();
}

/// index.html: the links to every folder's replays, relative to out_dir where they can be.
std::string replayIndexHtml(const std::vector<std::string>& folders, const std::string& out_dir) {
  std::error_code ec;
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>covnav closed-loop "
          "replays</title></head><body style='font-family:sans-serif'>\n<h2>Closed-loop "
          "replays</h2>\n<p><img src='realized_vs_promised.svg'></p>\n<ul>\n";
  std::size_t replays = 0;
  for (const auto& dir : folders) {
    const fs::path rd = fs::path(dir) / "replays";
    if (!fs::is_directory(rd, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(rd))
      if (e.path().extension() == ".html") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
      const fs::path rel = fs::relative(p, out_dir, ec);
      html << "<li><a href='" << (ec ? p.string() : rel.string()) << "'>" << p.stem().string()
           << "</a></li>\n";
      ++replays;
    }
  }
  html << "</ul>\n<p>" << replays << " replays.</p></body></html>\n";
  return html.str();
}

}  // namespace

ReportFiles writeReport(const std::vector<std::string>& folders, const std::string& out_dir,
                        const std::string& json_path) {
  const std::vector<EpisodeResult> episodes = readEpisodeFolders(folders);
  if (episodes.empty()) {
    std::string list;
    for (const auto& f : folders) list += (list.empty() ? "" : ", ") + f;
    throw Error("no episodes in " + list +
                " (no episodes*.jsonl lines): nothing to report; give the folders of covnav run");
  }
  // Episodes of other builds or settings are not merged into one row.
  std::string first_manifest;
  json first;
  for (const auto& dir : folders) {
    const std::string path = (fs::path(dir) / kManifestName).string();
    std::error_code exists_ec;
    if (!fs::exists(path, exists_ec)) continue;
    const json m = readManifest(path);
    if (first_manifest.empty()) {
      first_manifest = path;
      first = m;
      continue;
    }
    const std::string diff = manifestDifference(first, m, "in " + first_manifest, "in " + path);
    if (!diff.empty())
      throw Error("the folders were run with other settings: " + diff + "; report them separately");
  }
  const std::vector<ResultRow> rows = aggregateEpisodes(episodes);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error("cannot create the output folder " + out_dir + ": " + ec.message());
  ReportFiles f;
  f.episodes = episodes.size();
  f.rows = rows.size();
  f.json = json_path.empty() ? (fs::path(out_dir) / "results.json").string() : json_path;
  core::writeFileAtomic(f.json, resultsJson(rows) + "\n");
  f.plot = (fs::path(out_dir) / "realized_vs_promised.svg").string();
  core::writeFileAtomic(f.plot, realizedVsPromisedSvg(rows));
  const std::string margin = marginSweepSvg(rows);
  if (!margin.empty()) {
    f.margin_plot = (fs::path(out_dir) / "margin_sweep.svg").string();
    core::writeFileAtomic(f.margin_plot, margin);
  }
  f.markdown = (fs::path(out_dir) / "report.md").string();
  core::writeFileAtomic(f.markdown,
                        reportMarkdown(episodes.size(), folders.size(), rows, !margin.empty()));
  f.index = (fs::path(out_dir) / "index.html").string();
  core::writeFileAtomic(f.index, replayIndexHtml(folders, out_dir));
  return f;
}

}  // namespace covnav::scenarios
