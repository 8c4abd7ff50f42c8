// `covnav predict`: every agent's predicted distribution for any tracks file, as JSON Lines
// (schema: docs/predictors.md, "Prediction files").
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/prediction_io.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/resampling.h"

namespace covnav::apps {

namespace {

namespace pred = covnav::prediction;

struct PredictArgs {
  std::string predictor;
  std::string tracks;
  std::vector<double> t0;
  std::string models;
  std::string model_set = "all5";
  std::string out;
  long long frame_step = 10;
  double frame_dt = 0.4;
};

int runPredict(const PredictArgs& args) {
  requireRegisteredPredictor(args.predictor);
  if (!pred::isModelSetName(args.model_set)) {
    throw UsageError("--model-set '" + args.model_set +
                     "': expected all5, eth, hotel, univ, zara1 or zara2");
  }
  requireWritableFile("--out", args.out);
  pred::DatasetFormat format;
  format.frame_step = args.frame_step;
  format.dt_s = args.frame_dt;
  if (auto p = format.validate(); !p.empty()) throw UsageError("--frame-step/--frame-dt: " + p);
  const auto rec = pred::readTrajectoryFile(args.tracks, format, 1);
  const auto predictor = pred::makePredictor(args.predictor, args.models, args.model_set);
  std::vector<double> t0s = args.t0;
  if (t0s.empty()) t0s.push_back(rec.timeOf(rec.frames.back()));  // the last time in the file
  const std::string scene = std::filesystem::path(args.tracks).stem().string();
  std::ostringstream out;
  std::size_t records = 0;
  for (double t0 : t0s) {
    const auto obs = pred::resampleObservation(rec.scene.agents, t0);
    if (obs.agents.empty()) {
      const pred::GridOptions grid;
      throw Error(args.tracks + ": no agent is observed in the " +
                  core::formatBound((grid.obs_len - 1) * grid.dt_s) +
                  " s up to t0 = " + core::formatBound(t0) + " s");
    }
    const auto preds = predictor->predict(obs);
    for (const auto& p : preds) {
      out << pred::predictionJsonLine(p, {args.predictor, scene}) << "\n";
      ++records;
    }
  }
  core::writeFileAtomic(args.out, out.str());
  std::cerr << "wrote " << args.out << " (" << records << " agent predictions at " << t0s.size()
            << " t0)\n";
  return 0;
}

}  // namespace

void addPredictCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<PredictArgs>();
  CLI::App* cmd = root.add_subcommand(
      "predict", "Predict every agent of a tracks file and write the distributions as JSON Lines");
  cmd->add_option("--predictor", args->predictor, "registered predictor")->required();
  cmd->add_option("--tracks", args->tracks,
                  "tracks file: `frame id x y` rows (the ETH/UCY format; any rate, see "
                  "--frame-step/--frame-dt), resampled to the 0.4 s grid")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--t0", args->t0, "prediction time in s (repeatable; default: the last frame)")
      ->transform(numberIn(-1e9, 1e9));
  addModelsFlag(cmd, &args->models);
  cmd->add_option("--model-set", args->model_set, "all5 (default) or a split name");
  cmd->add_option("--frame-step", args->frame_step, "frame ids per frame of the file (default 10)")
      ->transform(integerIn(1, 1000000));
  cmd->add_option("--frame-dt", args->frame_dt, "seconds per frame of the file (default 0.4)")
      ->transform(numberIn(1e-4, 3600.0));
  addOutFlag(cmd, &args->out, "JSON Lines output file")->required();
  cmd->footer(kPredictorsFooter);
  commands.push_back({cmd, [args] { return runPredict(*args); }});
}

}  // namespace covnav::apps
