#include "covnav/scenarios/closed_loop/evaluation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/scenarios/closed_loop/loop_predictors.h"
#include "covnav/scenarios/closed_loop/replay.h"
#include "covnav/scenarios/closed_loop/results.h"

namespace covnav::scenarios {

namespace fs = std::filesystem;

std::string EvaluationOptions::validate() const {
  std::ostringstream os;
  if (scenario_files.empty()) {
    os << "no scenario file given";
  } else if (shard_count == 0 || shard_index >= shard_count) {
    os << "shard " << shard_index << "/" << shard_count
       << " is not a shard (need 0 <= index < count)";
  } else if (risk_models.empty()) {
    os << "no risk model given";
  } else if (deltas.empty() && risk_budgets.empty()) {
    os << "no delta or risk budget given";
  } else if (iterations == 0 && !(cpu_deadline_ms > 0.0 && cpu_deadline_ms <= 60000.0)) {
    os << "with no iteration budget the CPU deadline must be in (0, 60000] ms";
  } else if (refine_iterations < 1 || refine_iterations > 10000) {
    os << "refine iterations must be in [1, 10000], got " << refine_iterations;
  } else if (iterations > 100000000) {
    os << "the iteration budget must be at most 100000000";
  } else if (out_dir.empty()) {
    os << "no output folder given";
  } else if (!risk_temporal.empty() && risk_temporal != "any" && risk_temporal != "shared-draw") {
    os << "unknown temporal risk model '" << risk_temporal.substr(0, 40)
       << "' (known: any, shared-draw)";
  } else {
    for (double d : deltas)
      if (!(d > 0.0 && d < 1.0)) {
        os << "delta must be in (0, 1), got " << d;
        break;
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
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::size_t n =
        o.episodes == 0 ? s.episodes.size() : std::min(o.episodes, s.episodes.size());
    const std::vector<std::string> predictors =
        o.predictors.empty() ? std::vector<std::string>{s.predictor} : o.predictors;
    const std::vector<std::string> controllers =
        o.controllers.empty() ? std::vector<std::string>{s.controller.name} : o.controllers;
    for (const auto& c : controllers) {
      if (c == "planner") continue;
      for (const auto& p : predictors)
        for (std::size_t e = 0; e < n; ++e) {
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
        if (p == kNoPredictorName || r.kind != planner::RiskModelKind::kChance) {
          for (std::size_t e = 0; e < n; ++e)
            out.push_back({si, p, r.modelName(), std::numeric_limits<double>::quiet_NaN(), e});
          continue;
        }
        for (double d : o.deltas)
          for (std::size_t e = 0; e < n; ++e) out.push_back({si, p, r.modelName(), d, e});
        // Each --risk-budget; without one, the scenario's own risk_budget when it sets one.
        std::vector<double> budgets = o.risk_budgets;
        if (budgets.empty() && s.risk_budget > 0.0) budgets = {s.risk_budget};
        for (double d : budgets)
          for (std::size_t e = 0; e < n; ++e) out.push_back({si, p, r.modelName(), d, e, true});
      }
    }
  }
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
  lo.seed = o.seed;
  lo.record_trace = o.replays;
  // The task says whether the promise is per drive (its delta the budget) or per plan; a
  // controller has neither (the planner's fields stay as they are, unused).
  lo.risk_budget = t.per_drive ? t.delta : 0.0;
  if (t.controller != "planner") return lo;
  lo.planner.risk.parseModel(t.risk_model);
  if (!o.risk_temporal.empty()) lo.planner.risk.parseTemporal(o.risk_temporal);
  if (!t.per_drive && std::isfinite(t.delta)) lo.planner.delta = t.delta;
  lo.planner.iterations = o.iterations;
  lo.planner.deadline_ms = o.cpu_deadline_ms;
  lo.planner.cpu_time_budget = true;  // latencies (and a deadline) in thread CPU time
  lo.planner.refine = o.refine;
  lo.planner.refine_iterations = o.refine_iterations;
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

std::vector<EpisodeResult> runEvaluation(const EvaluationOptions& o,
                                         const EvaluationProgress& progress) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("closed-loop evaluation: " + problem);
  const auto names = loopPredictorNames();
  for (const auto& p : o.predictors)
    if (std::find(names.begin(), names.end(), p) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw Error("unknown predictor '" + p.substr(0, 40) + "' (known: " + known + ")");
    }
  std::vector<Scenario> scenarios;
  for (const auto& f : o.scenario_files) scenarios.push_back(loadScenario(f, names));
  const std::vector<EvaluationTask> mine =
      shardTasks(evaluationTasks(o, scenarios), o.shard_index, o.shard_count);

  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) throw Error("cannot create the output folder " + o.out_dir + ": " + ec.message());
  const std::string file =
      (fs::path(o.out_dir) / episodesFileName(o.shard_index, o.shard_count)).string();
  std::vector<EpisodeResult> results;
  std::set<std::string> done;
  if (fs::exists(file)) {
    std::string text;
    {
      std::ifstream in(file, std::ios::binary);
      std::ostringstream os;
      os << in.rdbuf();
      text = os.str();
    }
    // A run stopped while writing leaves a last line without its newline: drop it (that episode
    // runs again) and say so; any other bad line is an error naming file:line.
    if (!text.empty() && text.back() != '\n') {
      const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
      std::cerr << "covnav run: " << file << ": dropping an unfinished last line ("
                << text.size() - keep << " bytes)\n";
      text.resize(keep);
      core::writeFileAtomic(file, text);
    }
    std::istringstream in(text);
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      EpisodeResult r = episodeFromJson(line, file + ":" + std::to_string(n));
      if (done.insert(episodeKey(r)).second) results.push_back(std::move(r));
    }
  }
  std::ofstream out(file, std::ios::app);
  if (!out) throw Error("cannot append to " + file);
  const std::string replay_dir = (fs::path(o.out_dir) / "replays").string();
  if (o.replays) fs::create_directories(replay_dir, ec);

  std::unique_ptr<ClosedLoopRunner> runner;
  std::string runner_key;
  std::set<std::string> replayed_groups;
  std::size_t count = results.size();
  for (const EvaluationTask& t : mine) {
    const Scenario& s = scenarios[t.scenario];
    const ClosedLoopOptions lo = taskLoopOptions(o, s, t);
    EpisodeResult probe;
    probe.scenario = s.name;
    probe.episode = t.episode;
    probe.predictor = t.predictor;
    probe.risk_model = recordedRiskModel(lo);  // as the runner records it
    probe.controller = lo.controller.name;
    probe.delta = t.delta;
    probe.motion = pedestrianMotionName(o.motion);
    if (done.count(episodeKey(probe))) continue;
    const std::string group = s.name + "|" + t.predictor + "|" + methodText(t);
    if (group != runner_key) {
      runner.reset();
      runner = std::make_unique<ClosedLoopRunner>(s, lo);
      runner_key = group;
    }
    EpisodeResult r = runner->run(t.episode);
    if (o.replays && (replayed_groups.insert(group).second || r.collision)) {
      const std::string stem = fileSafe(s.name + "_" + t.predictor + "_" + methodText(t) + "_ep" +
                                        std::to_string(t.episode)) +
                               (r.collision ? "_collision" : "");
      writeReplayHtml((fs::path(replay_dir) / (stem + ".html")).string(), s, r);
      writeEpisodeSvg((fs::path(replay_dir) / (stem + ".svg")).string(), s, r);
    }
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

ReportFiles writeReport(const std::vector<std::string>& folders, const std::string& out_dir,
                        const std::string& json_path) {
  const std::vector<EpisodeResult> episodes = readEpisodeFolders(folders);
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
  std::ostringstream md;
  md << "# Closed-loop report\n\n"
     << episodes.size() << " episodes from " << folders.size()
     << " folder(s). Collision: robot and pedestrian discs overlap at any instant (continuous "
        "time); \"standing / unseen\": of those, the robot was at most 0.05 m/s at the contact "
        "(a replayed pedestrian walked into it) / the pedestrian was seen too late to stop for "
        "(first observed less than a replanning period plus the braking time before the "
        "contact). "
        "Promised: the mean over episodes of the lower "
        "estimate (largest per-instant probability) and of the union bound over the executed "
        "plan segments. Intervals: Clopper-Pearson 95 %.\n"
     << resultsMarkdown(rows) << "\n![realized vs promised](realized_vs_promised.svg)\n";
  if (!margin.empty()) md << "\n![margin sweep](margin_sweep.svg)\n";
  f.markdown = (fs::path(out_dir) / "report.md").string();
  core::writeFileAtomic(f.markdown, md.str());
  // Index of the replays.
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
  f.index = (fs::path(out_dir) / "index.html").string();
  core::writeFileAtomic(f.index, html.str());
  return f;
}

}  // namespace covnav::scenarios
