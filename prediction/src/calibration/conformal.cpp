#include "covnav/prediction/conformal.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::prediction {

double conformalQuantile(std::vector<double> scores, double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw Error("conformalQuantile: alpha must lie in (0, 1), got " + std::to_string(alpha));
  }
  if (scores.empty()) throw Error("conformalQuantile: no calibration scores");
  for (double s : scores) {
    if (std::isnan(s)) throw Error("conformalQuantile: a calibration score is NaN");
  }
  const double n = static_cast<double>(scores.size());
  // The rank ceil((n + 1)(1 - alpha)), guarded against rounding just above an integer.
  const double exact = (n + 1.0) * (1.0 - alpha);
  auto rank = static_cast<std::size_t>(std::ceil(exact - 1e-9 * (n + 1.0)));
  rank = std::max<std::size_t>(rank, 1);
  if (rank > scores.size()) return std::numeric_limits<double>::infinity();
  std::nth_element(scores.begin(), scores.begin() + (rank - 1), scores.end());
  return scores[rank - 1];
}

double smallestConformalAlpha(std::size_t n) { return 1.0 / (static_cast<double>(n) + 1.0); }

std::string AciOptions::validate() const {
  std::ostringstream os;
  if (!(target_miscoverage > 0.0 && target_miscoverage < 1.0)) {
    os << "target_miscoverage must lie in (0, 1), got " << target_miscoverage;
  } else if (!(gamma > 0.0 && gamma < 1.0)) {
    os << "gamma must lie in (0, 1), got " << gamma;
  } else if (steps < 1) {
    os << "steps must be at least 1, got " << steps;
  }
  return os.str();
}

AciUpdater::AciUpdater(const AciOptions& options) : options_(options) {
  if (auto p = options_.validate(); !p.empty()) throw Error("AciUpdater: " + p);
  reset();
}

void AciUpdater::reset() {
  alpha_.assign(options_.steps, options_.target_miscoverage);
  updates_.assign(options_.steps, 0);
  misses_.assign(options_.steps, 0);
}

namespace {
void checkStep(int k, int steps) {
  if (k < 0 || k >= steps) {
    throw Error("AciUpdater: step " + std::to_string(k) + " outside 0.." +
                std::to_string(steps - 1));
  }
}
}  // namespace

double AciUpdater::alpha(int k) const {
  checkStep(k, options_.steps);
  return alpha_[k];
}

void AciUpdater::update(int k, bool covered) {
  checkStep(k, options_.steps);
  const double err = covered ? 0.0 : 1.0;
  alpha_[k] += options_.gamma * (options_.target_miscoverage - err);
  updates_[k] += 1;
  misses_[k] += covered ? 0 : 1;
}

std::size_t AciUpdater::updates(int k) const {
  checkStep(k, options_.steps);
  return updates_[k];
}

std::size_t AciUpdater::misses(int k) const {
  checkStep(k, options_.steps);
  return misses_[k];
}

}  // namespace covnav::prediction
