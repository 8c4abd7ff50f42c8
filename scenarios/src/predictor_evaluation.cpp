// Scoring predictors on the ETH/UCY leave-one-out splits or on other files (`covnav evaluate`):
// one pass per predictor and window set gives the sample scores, the risk calibration tally of
// the probe discs and the prediction dump; the split average pools the splits.
#include "covnav/scenarios/predictor_evaluation.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/calibration_split.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/prediction_io.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"

namespace covnav::scenarios {

namespace pred = covnav::prediction;

namespace {

/// The three agent sets every table reports.
constexpr pred::AgentMotion kMotions[] = {pred::AgentMotion::kAll, pred::AgentMotion::kMoving,
                                          pred::AgentMotion::kStanding};

/// The probes of one target: the predictor-independent rule around the constant-velocity
/// extrapolation of the observed track (collision::ProbeRule, docs/collision.md).
/// Each probe is tallied in `tally` and in the tally of its step's horizon group.
void addProbes(collision::RiskCalibrationTally& tally,
               std::vector<collision::RiskCalibrationTally>& by_horizon,
               const collision::ProbeRule& rule, const pred::Window& w, std::size_t idx,
               const core::PredictedTrajectory& p) {
  const auto& track = w.observation.agents[idx];
  const auto motion = pred::detail::estimateMotion(track, pred::KinematicMean::kConstantVelocity);
  const std::uint64_t cluster = pred::pedestrianKey(w.scene, track.id);
  const std::uint64_t key =
      cluster ^ (static_cast<std::uint64_t>(w.first_frame) * 0x9e3779b97f4a7c15ull);
  const auto& truth = w.future[idx].p_world;
  for (std::size_t k = 0; k < p.steps.size() && k < truth.size(); ++k) {
    const double t = p.timeOf(k);
    auto& group = by_horizon[horizonGroupOf(static_cast<int>(k) + 1)];
    for (const auto& c : collision::probeCentres(motion.meanAt(t), t - w.observation.t0_s, key,
                                                 static_cast<int>(k), rule)) {
      const double prob = tally.add(p.steps[k], truth[k], c, rule.radius_m, cluster);
      group.addProbability(prob, (truth[k] - c).squaredNorm() <= rule.radius_m * rule.radius_m,
                           cluster);
    }
  }
}

/// Everything one predictor gives on one set of windows, from one pass (online predictors walk
/// the windows under the online protocol, visitPredictions).
struct Pass {
  std::vector<pred::SampleScores> scores;
  collision::RiskCalibrationTally tally;
  std::vector<collision::RiskCalibrationTally> by_horizon =
      std::vector<collision::RiskCalibrationTally>(horizonGroups().size());
  std::size_t components = 1;
  double dt_s = 0.0;  ///< the step of the predictions
};

Pass runPass(pred::Predictor& predictor, const std::string& name, const std::string& split,
             const std::vector<pred::Window>& windows, const PredictorEvaluationOptions& options,
             const pred::EvaluationOptions& eopts) {
  Pass pass;
  collision::ProbeRule rule;
  rule.radius_m = options.probe_radius_m;
  rule.probes_per_step = options.probes_per_step;
  std::ostringstream dump;
  pred::visitPredictions(
      predictor, windows,
      [&](const pred::Window& w, std::size_t idx, const core::PredictedTrajectory& p) {
        auto s = pred::scoreSample(p, w.future[idx].p_world);
        s.scene = w.scene;
        s.first_frame = w.first_frame;
        s.observed_speed_mps = pred::observedNetSpeed(w.observation.agents[idx]);
        pass.scores.push_back(std::move(s));
        if (pass.dt_s == 0.0) pass.dt_s = p.dt_s;
        for (const auto& step : p.steps) pass.components = std::max(pass.components, step.size());
        if (options.risk_calibration) addProbes(pass.tally, pass.by_horizon, rule, w, idx, p);
        if (!options.dump_dir.empty()) {
          dump << pred::predictionJsonLine(p, {name, w.scene, w.first_frame, &w.future[idx]})
               << "\n";
        }
      },
      eopts);
  if (!options.dump_dir.empty()) {
    std::filesystem::create_directories(options.dump_dir);
    const std::string path =
        (std::filesystem::path(options.dump_dir) / (name + "_" + split + ".jsonl")).string();
    core::writeFileAtomic(path, dump.str());
    if (options.on_written) options.on_written(path);
  }
  return pass;
}

/// Adds another pass of the same predictor on other windows (a nested fold) to `into`.
void mergePass(Pass& into, Pass&& other) {
  into.scores.insert(into.scores.end(), std::make_move_iterator(other.scores.begin()),
                     std::make_move_iterator(other.scores.end()));
  into.tally.merge(other.tally);
  for (std::size_t g = 0; g < into.by_horizon.size(); ++g)
    into.by_horizon[g].merge(other.by_horizon[g]);
  into.components = std::max(into.components, other.components);
  if (into.dt_s == 0.0) into.dt_s = other.dt_s;
}

/// The base of the nested selection's predictors: the name without _gsm, _ogsm or _igsm.
std::string nestedBase(const std::string& name) {
  for (const char* suffix : {"_gsm", "_ogsm", "_igsm"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return name.substr(0, name.size() - s.size());
    }
  }
  return name;
}

/// Appends the all / moving / standing rows of one pass.
void addRows(std::vector<PredictorEvaluationRow>& rows, const std::string& name,
             const std::string& split, const pred::Predictor& predictor, const Pass& pass,
             const PredictorEvaluationOptions& options, const pred::MetricsOptions& mopts,
             std::map<std::pair<std::string, int>, std::vector<PredictorEvaluationRow>>* per) {
  for (const auto motion : kMotions) {
    const auto selected = pred::selectAgents(pass.scores, motion);
    if (selected.empty()) continue;
    PredictorEvaluationRow row{name, split, pred::isOracle(predictor),
                               pred::computeMetrics(selected, mopts)};
    row.agents = motion;
    row.components = pass.components;
    row.online = pred::isOnline(predictor);
    row.dt_s = pass.dt_s;
    if (options.risk_calibration && motion == pred::AgentMotion::kAll) {
      row.risk_calibration = pass.tally.bins(options.bootstrap);
      for (const auto& t : pass.by_horizon) {
        row.risk_calibration_by_horizon.push_back(t.bins(options.bootstrap));
      }
    }
    if (per) (*per)[{name, static_cast<int>(motion)}].push_back(row);
    rows.push_back(std::move(row));
  }
}

/// The windows a split is scored on: its test part, or a half of its val part.
std::vector<pred::Window> windowsOf(const std::string& root, const std::string& split,
                                    const std::string& part) {
  if (part == "test") return pred::loadSplitWindows(root, split, "test");
  return pred::valHalfWindows(
      root, split, part == "selection" ? pred::ValHalf::kSelection : pred::ValHalf::kCalibration);
}

/// The passes of one evaluation, split by split, into its rows; keeps what the splits pool for
/// the average rows and the first split's predictors (the test files are scored with them).
class Evaluator {
 public:
  Evaluator(const PredictorEvaluationOptions& options, std::vector<PredictorEvaluationRow>* rows)
      : options_(options), rows_(*rows) {
    mopts_.bootstrap_replicates = options.bootstrap;
    eopts_.progress = options.progress;
    eopts_.reveal_each_step = options.reveal_each_step;
  }

  /// The nested part of one split: each training scene held out in turn, its selection half
  /// scored by predictors whose calibration never saw it; the folds' samples and probes pooled
  /// into the split's rows.
  void scoreNestedSplit(const std::string& split) {
    pred::NestedSelectionOptions no;
    no.data_root = options_.data_root;
    no.models_dir = options_.models_dir;
    no.split = split;
    no.base = nestedBase(options_.predictors.front());
    no.predictors = options_.predictors;
    no.progress = options_.progress;
    if (!options_.prior_strengths.empty()) no.fit.prior_strengths = options_.prior_strengths;
    if (!options_.forgettings.empty()) no.fit.forgettings = options_.forgettings;
    no.fit.reveal_each_step = options_.reveal_each_step;
    auto folds = pred::nestedSelectionFolds(no);
    for (std::size_t pi = 0; pi < options_.predictors.size(); ++pi) {
      const auto& name = options_.predictors[pi];
      Pass merged;
      for (auto& fold : folds) {
        eopts_.label = name + " on " + split + " without " + fold.held_out;
        mergePass(merged,
                  runPass(*fold.predictors[pi], name, split, fold.windows, options_, eopts_));
      }
      const std::size_t first_row = rows_.size();
      addRows(rows_, name, split, *folds.front().predictors[pi], merged, options_, mopts_,
              &per_predictor_);
      for (std::size_t r = first_row; r < rows_.size(); ++r) {
        for (const auto& fold : folds) {
          rows_[r].nested_folds.push_back({fold.held_out, fold.windows.size(),
                                           fold.online_params[pi].prior_strength,
                                           fold.online_params[pi].forgetting});
        }
      }
      pool(name, merged);
    }
  }

  /// One split's part (test, or a half of val), each predictor built with the split's models;
  /// `keep` keeps the predictors for the test files.
  void scoreSplit(const std::string& split, bool keep) {
    const auto windows = windowsOf(options_.data_root, split, options_.part);
    if (windows.empty()) {
      throw Error("split " + split + ": the " + options_.part + " part yields no window");
    }
    pred::PredictorConfig config;
    config.models_dir = options_.models_dir;
    config.model_set = split;  // leave-one-scene-out: the models trained without this scene
    for (const auto& name : options_.predictors) {
      auto predictor = pred::PredictorRegistry::instance().create(name, config);
      eopts_.label = name + " on " + split;
      const Pass pass = runPass(*predictor, name, split, windows, options_, eopts_);
      addRows(rows_, name, split, *predictor, pass, options_, mopts_, &per_predictor_);
      pool(name, pass);
      if (keep) first_split_predictors_[name] = std::move(predictor);
    }
  }

  /// The average rows of each predictor and agent set scored on all `split_count` splits: the
  /// splits' reports averaged, the risk calibration of their pooled probes.
  void addAverageRows(std::size_t split_count) {
    for (const auto& name : options_.predictors) {
      for (const auto motion : kMotions) {
        const auto it = per_predictor_.find({name, static_cast<int>(motion)});
        if (it == per_predictor_.end() || it->second.size() != split_count) continue;
        std::vector<pred::MetricsReport> reports;
        for (const auto& r : it->second) reports.push_back(r.report);
        PredictorEvaluationRow row{name, "average",
                                   pred::PredictorRegistry::instance().entry(name).oracle,
                                   pred::averageReports(reports)};
        row.agents = motion;
        row.components = components_[name];
        row.dt_s = it->second.front().dt_s;
        if (options_.risk_calibration && motion == pred::AgentMotion::kAll) {
          row.risk_calibration = pooled_[name].bins(options_.bootstrap);
          for (const auto& t : pooled_by_horizon_[name]) {
            row.risk_calibration_by_horizon.push_back(t.bins(options_.bootstrap));
          }
        }
        rows_.push_back(std::move(row));
      }
    }
  }

  /// The rows of each test file, scored by the first split's predictors.
  void scoreTestFiles() {
    for (const auto& file : options_.test_files) {
      const auto windows = pred::loadFileWindows(file);
      if (windows.empty()) {
        throw Error(file +
                    ": yields no evaluation window (need 20 consecutive frames with at least "
                    "two agents present throughout)");
      }
      const std::string base = std::filesystem::path(file).stem().string();
      for (const auto& name : options_.predictors) {
        auto& predictor = *first_split_predictors_.at(name);
        eopts_.label = name + " on " + base;
        const Pass pass = runPass(predictor, name, base, windows, options_, eopts_);
        addRows(rows_, name, base, predictor, pass, options_, mopts_, nullptr);
      }
    }
  }

 private:
  /// Adds a split's pass of predictor `name` to what the average rows pool.
  void pool(const std::string& name, const Pass& pass) {
    if (options_.risk_calibration) {
      pooled_[name].merge(pass.tally);
      auto& ph = pooled_by_horizon_[name];
      ph.resize(horizonGroups().size());
      for (std::size_t g = 0; g < ph.size(); ++g) ph[g].merge(pass.by_horizon[g]);
    }
    components_[name] = std::max(components_[name], pass.components);
  }

  const PredictorEvaluationOptions& options_;
  std::vector<PredictorEvaluationRow>& rows_;
  pred::MetricsOptions mopts_;
  pred::EvaluationOptions eopts_;  ///< its label names the pass under way
  /// The split rows of each (predictor, agent set), for the average rows.
  std::map<std::pair<std::string, int>, std::vector<PredictorEvaluationRow>> per_predictor_;
  std::map<std::string, collision::RiskCalibrationTally> pooled_;
  std::map<std::string, std::vector<collision::RiskCalibrationTally>> pooled_by_horizon_;
  std::map<std::string, std::size_t> components_;
  std::map<std::string, std::unique_ptr<pred::Predictor>> first_split_predictors_;
};

}  // namespace

const std::vector<HorizonGroup>& horizonGroups() {
  static const std::vector<HorizonGroup> groups = {
      {"steps_1_3", 1, 3}, {"steps_4_6", 4, 6}, {"steps_7_12", 7, 12}};
  return groups;
}

std::size_t horizonGroupOf(int step) {
  if (step < 1) throw Error("horizonGroupOf: steps count from 1");
  const auto& g = horizonGroups();
  for (std::size_t i = 0; i + 1 < g.size(); ++i) {
    if (step <= g[i].last_step) return i;
  }
  return g.size() - 1;
}

std::string PredictorEvaluationOptions::validate() const {
  if (predictors.empty()) return "no predictor given";
  if (split != "all" && !pred::isSplitName(split)) return "unknown split '" + split + "'";
  if (bootstrap < 10) return "bootstrap must be at least 10 replicates";
  if (part != "test" && part != "selection" && part != "calibration" && part != "nested") {
    return "part must be test, selection, calibration or nested, not '" + part + "'";
  }
  if (part == "nested") {
    if (!test_files.empty() || !dump_dir.empty()) {
      return "the nested part takes neither test files nor a dump folder";
    }
    const std::string base = nestedBase(predictors.front());
    for (const auto& p : predictors) {
      if (nestedBase(p) != base) {
        return "the nested part needs one base for every predictor ('" + p + "' is not " + base +
               " or " + base + "_gsm, _ogsm, _igsm)";
      }
    }
  } else if (!prior_strengths.empty() || !forgettings.empty()) {
    return "prior strengths and forgettings are chosen from only in the nested part";
  }
  if (std::string why = pred::onlineGridProblem(prior_strengths, forgettings); !why.empty())
    return why;
  if (risk_calibration && !(probe_radius_m > 0.0)) return "the probe radius must be positive";
  if (risk_calibration && probes_per_step < 1) return "at least one probe per step is needed";
  return "";
}

PredictorEvaluation evaluatePredictors(const PredictorEvaluationOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) {
    throw Error("predictor evaluation: " + why);
  }
  const std::vector<std::string> splits =
      options.split == "all" ? pred::splitNames() : std::vector<std::string>{options.split};
  PredictorEvaluation out;
  out.data_root = options.data_root;
  out.part = options.part;
  out.models_split_for_test_files = splits.front();
  out.risk_calibration = options.risk_calibration;
  out.probe_radius_m = options.probe_radius_m;
  Evaluator evaluator(options, &out.rows);
  for (std::size_t si = 0; si < splits.size(); ++si) {
    if (options.part == "nested") {
      evaluator.scoreNestedSplit(splits[si]);
    } else {
      evaluator.scoreSplit(splits[si], si == 0);
    }
  }
  if (options.split == "all") evaluator.addAverageRows(splits.size());
  evaluator.scoreTestFiles();
  return out;
}

}  // namespace covnav::scenarios
