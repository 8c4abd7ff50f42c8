// `covnav demo`: a few closed-loop episodes through a crowd with the recommended predictor,
// pictures and HTML replays in out/demo/ (scenarios::runDemo). Flags in, one library call out.
#include <iostream>
#include <memory>

#include "cli_common.h"
#include "covnav/core/progress.h"
#include "covnav/prediction/splits.h"
#include "covnav/scenarios/closed_loop/demo.h"

namespace covnav::apps {

namespace {

namespace sc = covnav::scenarios;

struct DemoArgs {
  sc::DemoOptions options;
  std::string data;
  bool no_progress = false;
};

int runDemoCommand(const DemoArgs& a) {
  sc::DemoOptions o = a.options;
  // A recorded scene (a split's name) replays the ETH/UCY data: resolve it here for the flag's
  // message; synthetic scenes need none.
  if (prediction::isSplitName(o.scene)) o.data_root = dataRootFromFlag(a.data);
  const std::string problem = o.validate();
  if (!problem.empty()) throw UsageError(problem);
  core::ProgressBar bar("covnav demo " + o.scene, o.episodes, !a.no_progress);
  const sc::DemoReport r =
      sc::runDemo(o, [&](std::size_t done, std::size_t, const sc::EpisodeResult& e) {
        bar.update(done,
                   "episode " + std::to_string(e.episode) + ": " + sc::episodeStatusName(e.status));
      });
  bar.finish();
  std::cout << sc::demoSummaryText(r);
  return 0;
}

}  // namespace

void addDemoCommand(CLI::App& root, CommandList& commands) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* app = root.add_subcommand(
      "demo",
      "The robot drives a few closed-loop episodes through a crowd (synthetic by default, no "
      "dataset needed) with the recommended predictor; writes a picture and an HTML replay per "
      "episode to out/demo/ and prints success, clearance, promised and realized risk, latency");
  std::string scenes;
  for (const auto& s : sc::demoSceneNames()) scenes += (scenes.empty() ? "" : ", ") + s;
  app->add_option("--scene", a->options.scene,
                  "episode set: " + scenes +
                      " (crossing, plaza: synthetic, all5 models; the others replay that "
                      "ETH/UCY scene with its split's models; default crossing)");
  app->add_option("--episodes", a->options.episodes, "episodes to run (default 3)")
      ->transform(integerIn(1, static_cast<std::int64_t>(sc::kMaxDemoEpisodes)));
  app->add_option("--first-episode", a->options.first_episode,
                  "index of the first episode (default 0)")
      ->transform(integerIn(0, 1000000));
  app->add_option("--predictor", a->options.predictor,
                  "loop predictor (default recommended; cv, covnet, oracle, none, ...)");
  app->add_option("--delta", a->options.planner.delta, "risk bound of every plan (default 0.05)")
      ->transform(deltaRange());
  app->add_option("--iterations", a->options.planner.iterations,
                  "planner iteration budget per plan (default 600)")
      ->transform(integerIn(1, 1000000));
  app->add_option("--seed", a->options.seed, "seed of the per-episode random streams (default 1)")
      ->transform(seedRange());
  addDataFlag(app, &a->data);
  addModelsFlag(app, &a->options.models_dir);
  app->add_option("--scenarios", a->options.scenarios_dir,
                  "scenario folder holding closed_loop/<scene>.yaml (default: covnav's)");
  addOutFlag(app, &a->options.out_dir, "output folder (default out/demo)");
  app->add_flag("--no-progress", a->no_progress, "no progress bar");
  commands.push_back({app, [a] { return runDemoCommand(*a); }});
}

}  // namespace covnav::apps
