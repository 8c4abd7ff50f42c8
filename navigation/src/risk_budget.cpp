#include "covnav/navigation/risk_budget.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::navigation {

RiskBudget::RiskBudget(double budget, double pace) : budget_(budget), pace_(pace) {
  if (!(budget > 0.0 && budget < 1.0)) {
    std::ostringstream os;
    os << "risk budget: the budget per drive must be in (0, 1), got " << budget;
    throw Error(os.str());
  }
  if (!(pace > 0.0 && pace <= 100.0)) {
    std::ostringstream os;
    os << "risk budget: the pace must be in (0, 100], got " << pace;
    throw Error(os.str());
  }
}

double RiskBudget::left() const { return std::max(0.0, budget_ - within_ - over_); }

double RiskBudget::allocation(double horizon_s, double least_remaining_s) const {
  if (!(std::isfinite(horizon_s) && horizon_s > 0.0))
    throw Error("risk budget: the plan horizon must be finite and > 0 s");
  if (!(least_remaining_s >= 0.0)) throw Error("risk budget: the remaining time must be >= 0 s");
  const double share = std::min(1.0, pace_ * horizon_s / std::max(horizon_s, least_remaining_s));
  return left() * share;
}

bool RiskBudget::broken() const { return within_ + over_ > budget_ * (1.0 + 1e-9); }

double RiskBudget::plannerDelta(double allocation) const {
  if (broken()) return budget_;
  return std::max(allocation, floorShare() * budget_);
}

void RiskBudget::charge(double bound, double allocation) {
  if (!(std::isfinite(bound) && bound >= 0.0))
    throw Error("risk budget: a charged bound must be finite and >= 0");
  ++cycles_;
  // Within: the bound at most the allocation (a relative rounding slack for the planner's sum).
  if (bound <= allocation * (1.0 + 1e-9)) {
    within_ += bound;
  } else {
    over_ += bound;
    ++over_cycles_;
  }
}

}  // namespace covnav::navigation
