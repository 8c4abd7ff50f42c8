#include "covnav/scenarios/closed_loop/parallel_run.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/core/progress.h"

extern char** environ;

namespace covnav::scenarios {

namespace {

namespace fs = std::filesystem;

std::size_t countLines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) ++n;
  return n;
}

/// Sub-shard j of a shard run with `jobs` processes: index I + N j of N J.
std::size_t subShardIndex(const EvaluationOptions& o, int j) {
  return o.shard_index + o.shard_count * static_cast<std::size_t>(j);
}

std::string jobLogFile(const EvaluationOptions& o, int jobs, int j) {
  const std::size_t count = o.shard_count * static_cast<std::size_t>(jobs);
  return (fs::path(o.out_dir) /
          ("job_" + std::to_string(subShardIndex(o, j)) + "of" + std::to_string(count) + ".log"))
      .string();
}

/// Starts the child of sub-shard j (ShardRunOptions::child_program); returns its pid.
pid_t spawnJob(const ShardRunOptions& options, int j) {
  EvaluationOptions sub = options.evaluation;
  sub.shard_index = subShardIndex(options.evaluation, j);
  sub.shard_count = options.evaluation.shard_count * static_cast<std::size_t>(options.jobs);
  std::vector<std::string> argv = options.child_args;
  argv.push_back(evaluationOptionsToJson(sub));
  std::vector<char*> cargv;
  for (auto& s : argv) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  const std::string log = jobLogFile(options.evaluation, options.jobs, j);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, options.child_program.c_str(), &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot start a job process: " + std::string(std::strerror(rc)));
  return pid;
}

/// Runs the shard's sub-shards in options.jobs children and waits for them all, calling
/// `poll` every 2 s with the number still running. Throws naming the log of a failed one.
void runJobs(const ShardRunOptions& options, const std::function<void(std::size_t)>& poll) {
  const EvaluationOptions& o = options.evaluation;
  // This shard is this process's (its jobs lock their sub-shards), and the folder's settings
  // are checked here, not only in the jobs' logs.
  const ShardLock lock(o.out_dir, o.shard_index, o.shard_count);
  checkRunManifest(o);
  std::vector<pid_t> pids;
  for (int j = 0; j < options.jobs; ++j) pids.push_back(spawnJob(options, j));
  std::vector<int> status(pids.size(), -1);
  std::size_t running = pids.size();
  while (running > 0) {
    for (std::size_t j = 0; j < pids.size(); ++j) {
      if (status[j] >= 0) continue;
      int st = 0;
      if (waitpid(pids[j], &st, WNOHANG) == pids[j]) {
        status[j] = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
        --running;
      }
    }
    poll(running);
    if (running > 0) std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  for (std::size_t j = 0; j < pids.size(); ++j)
    if (status[j] != 0)
      throw Error("job " + std::to_string(j) + " failed (exit " + std::to_string(status[j]) +
                  "); see " + jobLogFile(o, options.jobs, static_cast<int>(j)));
}

/// The progress line of one finished episode: "hotel ep 3 cv d=0.05: success".
std::string episodeProgressText(const EpisodeResult& r) {
  std::ostringstream what;
  what << r.scenario << " ep " << r.episode << " " << r.predictor
       << (r.risk_model == "chance" ? "" : " " + r.risk_model);
  if (std::isfinite(r.delta)) what << " d=" << r.delta;
  what << ": " << episodeStatusName(r.status);
  return what.str();
}

}  // namespace

std::string ShardRunOptions::validate() const {
  if (jobs < 1) return "the number of jobs must be at least 1, got " + std::to_string(jobs);
  if (jobs > 1 && child_program.empty()) return "no program for the job processes given";
  return evaluation.validate();
}

std::vector<std::string> shardEpisodeFiles(const EvaluationOptions& o, int jobs) {
  if (jobs <= 1)
    return {(fs::path(o.out_dir) / episodesFileName(o.shard_index, o.shard_count)).string()};
  const std::size_t count = o.shard_count * static_cast<std::size_t>(jobs);
  std::vector<std::string> files;
  for (int j = 0; j < jobs; ++j)
    files.push_back((fs::path(o.out_dir) / episodesFileName(subShardIndex(o, j), count)).string());
  return files;
}

ShardRunReport runShard(const ShardRunOptions& options) {
  if (const std::string problem = options.validate(); !problem.empty())
    throw Error("closed-loop run: " + problem);
  const EvaluationOptions& o = options.evaluation;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Scenario> scenarios = loadEvaluationScenarios(o);
  const std::size_t total =
      shardTasks(evaluationTasks(o, scenarios), o.shard_index, o.shard_count).size();
  const std::vector<std::string> files = shardEpisodeFiles(o, options.jobs);
  auto doneSoFar = [&] {
    std::size_t n = 0;
    for (const auto& f : files) n += fs::exists(f) ? countLines(f) : 0;
    return std::min(n, total);
  };
  const std::size_t before = doneSoFar();
  core::ProgressBar bar(options.progress_label, total - before, !options.progress_label.empty());
  if (options.jobs == 1) {
    runEvaluation(o, [&](std::size_t done, std::size_t, const EpisodeResult& r) {
      bar.update(done - std::min(done, before), episodeProgressText(r));
    });
  } else {
    runJobs(options, [&](std::size_t running) {
      bar.update(doneSoFar() - before, std::to_string(running) + " job(s) running");
    });
  }
  bar.finish();
  ShardRunReport report;
  for (const auto& f : files)
    forEachEpisodeInFile(
        f, [&](EpisodeResult&& e, const std::string&) { report.episodes.push_back(std::move(e)); });
  report.rows = aggregateEpisodes(report.episodes);
  report.json_path = options.json_path.empty()
                         ? (fs::path(o.out_dir) / ("results_" + std::to_string(o.shard_index) +
                                                   "of" + std::to_string(o.shard_count) + ".json"))
                               .string()
                         : options.json_path;
  core::writeFileAtomic(report.json_path, resultsJson(report.rows) + "\n");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace covnav::scenarios
