#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "covnav/scenarios/closed_loop/evaluation.h"
#include "covnav/scenarios/closed_loop/results.h"

/// One shard of a closed-loop run (`covnav run`), in this process or fanned out over child
/// processes (--jobs): start, wait, and the shard's episodes merged into its summary.
namespace covnav::scenarios {

/// Configuration of runShard().
struct ShardRunOptions {
  /// What runs: the shard (evaluation.shard_index of evaluation.shard_count) and every setting.
  EvaluationOptions evaluation;
  /// Processes: 1 runs the shard in this one (runEvaluation()); J > 1 runs its sub-shards
  /// I + N j of N J (j < J: together exactly shard I/N) in J child processes, this one holding
  /// the shard's lock and checking the folder's run manifest first.
  int jobs = 1;
  /// A child's command (jobs > 1), started with posix_spawn (no shell): child_program with
  /// argv child_args and, last, its sub-shard's options as one JSON argument
  /// (evaluationOptionsToJson()). The program must run runShard() on evaluationOptionsFromJson()
  /// of that argument with jobs 1 (`covnav run-job JSON`). Its output goes to
  /// OUT/job_<i>of<n>.log.
  std::string child_program = "/proc/self/exe";
  std::vector<std::string> child_args;
  /// The shard's summary JSON (resultsJson()); "" = OUT/results_<I>of<N>.json.
  std::string json_path;
  /// A progress bar on stderr (core::ProgressBar) with this label; "" shows none.
  std::string progress_label;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// What runShard() ran and wrote.
struct ShardRunReport {
  /// The shard's episodes as its episode files hold them (those of an earlier, stopped run
  /// included), file by file.
  std::vector<EpisodeResult> episodes;
  std::vector<ResultRow> rows;  ///< aggregateEpisodes() of the episodes
  std::string json_path;        ///< the summary written
  double wall_s = 0.0;          ///< this call, wall clock
};

/// The episode files of a shard run with `jobs` processes: OUT/episodes_<I>of<N>.jsonl for one,
/// else one per sub-shard (OUT/episodes_<I + N j>of<N J>.jsonl, j < jobs).
std::vector<std::string> shardEpisodeFiles(const EvaluationOptions& options, int jobs);

/// Runs one shard (see ShardRunOptions), then reads its episode files back and writes its
/// summary. Throws covnav::Error on invalid options, as runEvaluation() does, when a child
/// cannot be started, or when one fails (naming its log).
ShardRunReport runShard(const ShardRunOptions& options);

}  // namespace covnav::scenarios
