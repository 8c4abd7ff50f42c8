#include "covnav/core/gaussian_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::core {

GaussianMixture2::GaussianMixture2(const Gaussian2& g) : components_{{1.0, g}} {}

GaussianMixture2::GaussianMixture2(std::vector<Component> components)
    : components_(std::move(components)) {
  if (components_.empty()) throw Error("GaussianMixture2: no components");
  double sum = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const double w = components_[i].weight;
    if (!(w > 0.0) || !std::isfinite(w)) {
      std::ostringstream os;
      os << "GaussianMixture2: component " << i << " has weight " << w << " (need > 0, finite)";
      throw Error(os.str());
    }
    sum += w;
  }
  if (std::abs(sum - 1.0) > 1e-6) {
    std::ostringstream os;
    os << "GaussianMixture2: weights sum to " << sum << ", not 1";
    throw Error(os.str());
  }
  for (auto& c : components_) c.weight /= sum;
}

const Gaussian2& GaussianMixture2::top() const {
  const auto it =
      std::max_element(components_.begin(), components_.end(),
                       [](const Component& a, const Component& b) { return a.weight < b.weight; });
  return it->gaussian;
}

double GaussianMixture2::logPdf(const Eigen::Vector2d& p_world) const {
  double best = -std::numeric_limits<double>::infinity();
  std::vector<double> terms;
  terms.reserve(components_.size());
  for (const auto& c : components_) {
    terms.push_back(std::log(c.weight) + c.gaussian.logPdf(p_world));
    best = std::max(best, terms.back());
  }
  if (!std::isfinite(best)) return best;
  double s = 0.0;
  for (double t : terms) s += std::exp(t - best);
  return best + std::log(s);
}

Eigen::Vector2d GaussianMixture2::mean() const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& c : components_) m += c.weight * c.gaussian.mean();
  return m;
}

}  // namespace covnav::core
