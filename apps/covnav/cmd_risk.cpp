// `covnav risk`: the collision probability of one robot disc against one Gaussian pedestrian.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "covnav/collision/collision_risk.h"
#include "covnav/core/gaussian2.h"
#include "covnav/core/number_text.h"

namespace covnav::apps {

namespace {

struct RiskArgs {
  std::string mean, cov, point;
  double radius = 0.0;
  std::string method = "exact";
  std::size_t samples = 1000000;
  std::uint64_t seed = 1;
};

/// Parses "a,b[,c]" into exactly n numbers (core::parseNumberList); a UsageError names the
/// option and the text.
std::vector<double> parseList(const std::string& option, const std::string& text, std::size_t n,
                              const char* shape) {
  std::vector<double> out;
  if (const auto problem = core::parseNumberList(text, &out); !problem.empty())
    throw UsageError(option + ": " + problem + " (expected " + shape + ")");
  if (out.size() != n) {
    throw UsageError(option + ": expected " + std::to_string(n) + " comma-separated numbers (" +
                     shape + "), got " + core::quoteToken(text));
  }
  return out;
}

int runRisk(const RiskArgs& args) {
  const auto mean = parseList("--mean", args.mean, 2, "X,Y");
  const auto cov = parseList("--cov", args.cov, 3, "SXX,SXY,SYY");
  const auto point = parseList("--point", args.point, 2, "PX,PY");
  Eigen::Matrix2d sigma;
  sigma << cov[0], cov[1], cov[1], cov[2];
  const std::string problem = core::checkSpd(sigma);
  if (!problem.empty()) throw UsageError("--cov " + core::quoteToken(args.cov) + ": " + problem);
  collision::CollisionRiskOptions options;
  options.method = args.method;
  options.mc_samples = args.samples;
  options.seed = args.seed;
  const std::string bad = options.validate();
  if (!bad.empty()) throw UsageError(bad);
  const auto risk = collision::makeCollisionRisk(options);
  const core::Gaussian2 g({mean[0], mean[1]}, sigma);
  const double p = risk->probability(g, {point[0], point[1]}, args.radius);
  std::printf("%.12g\n", p);
  return 0;
}

}  // namespace

void addRiskCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<RiskArgs>();
  CLI::App* cmd = root.add_subcommand(
      "risk",
      "Probability that a robot disc of radius R at --point overlaps a Gaussian pedestrian, "
      "P(|x - p| <= R) for x ~ N(mean, cov); prints one number in [0, 1]");
  cmd->add_option("--mean", args->mean, "pedestrian mean X,Y (m)")->required();
  cmd->add_option("--cov", args->cov, "covariance SXX,SXY,SYY (m^2), symmetric positive definite")
      ->required();
  cmd->add_option("--point", args->point, "robot position PX,PY (m)")->required();
  cmd->add_option("--radius", args->radius, "R = robot radius + pedestrian radius (m)")
      ->required()
      ->transform(numberIn(0.0, 1e6));
  cmd->add_option("--method", args->method,
                  "exact (default), halfplane or annulus (upper bounds), mc (Monte Carlo)")
      ->check(CLI::IsMember(collision::collisionRiskMethods()));
  CLI::Option* samples =
      cmd->add_option("--samples", args->samples, "mc: number of samples (default 1000000)")
          ->transform(integerIn(1, 100000000));
  CLI::Option* seed =
      cmd->add_option("--seed", args->seed, "mc: seed (default 1)")->transform(seedRange());
  commands.push_back({cmd, [args, samples, seed] {
                        requireCombination(samples, args->method == "mc", "--method mc");
                        requireCombination(seed, args->method == "mc", "--method mc");
                        return runRisk(*args);
                      }});
}

}  // namespace covnav::apps
