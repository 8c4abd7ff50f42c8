#pragma once

#include <cstddef>

namespace covnav::navigation {

/// One promise per drive: a collision-risk budget D for the whole drive, allocated over the
/// loop's cycles (docs/planner.md, "One promise per drive", with the proof sketch).
///
/// Each cycle gets an allocation a_k = B_k * min(1, pace * H / max(H, T_k)) of what is left,
/// B_k = D - (everything charged so far), where H is the plan's horizon and T_k the least time
/// the drive can still take (distance to the goal over the top speed). The plan is made under
/// delta = a_k; once executed, what it executed is charged: the bounds of its steps that began
/// before the next cycle (charge()). A cycle is within its allocation when its charge s_k <= a_k.
/// If every cycle of a drive is within its allocation, the charges sum to at most D: by
/// induction B_{k+1} = B_k - s_k >= B_k - a_k >= B_k (1 - min(1, ...)) >= 0. A charge above the
/// allocation (an escape over delta) is recorded apart (spentOver()); once nothing is left the
/// planner gets the floor floorShare() * D, and the drive has broken its promise.
///
/// The rule is sound for any share in (0, 1]. With pace 1 the share H / T_k spreads the budget as
/// if every plan spent its whole allocation over its horizon and the drive took its least time;
/// the default pace (kDefaultPace) gives every plan all that is left, as only the executed part
/// of a plan is charged (docs/planner.md measures both). Not thread-safe.
class RiskBudget final {
 public:
  /// The default pace: every plan may take all that is left (for a drive whose least remaining
  /// time is at most 100 horizons), since only what the robot executes of it is charged.
  static constexpr double kDefaultPace = 100.0;
  /// The default of NavigationLoopOptions::budget_plan_delta (session 19; before it, 0: the whole
  /// plan within the allocation; docs/planner.md).
  static constexpr double kDefaultPlanDelta = 0.3;
  /// Throws covnav::Error unless budget is in (0, 1) and pace in (0, 100].
  explicit RiskBudget(double budget, double pace = kDefaultPace);

  /// The allocation a_k for a plan of horizon horizon_s when the drive needs at least
  /// least_remaining_s more: in [0, left()]. Throws covnav::Error for a non-positive or
  /// non-finite horizon or a negative or NaN remaining time (infinity is allowed).
  double allocation(double horizon_s, double least_remaining_s) const;
  /// The delta a plan is made under for an allocation: the allocation, or the floor when less
  /// is left (the planner needs delta > 0); once the drive is broken(), D per plan.
  double plannerDelta(double allocation) const;
  /// Whether the charges exceed D: the drive has broken its promise (an escape over its
  /// allocation), and its later plans are made under delta = D per plan, the promise the
  /// per-plan loop would have made, instead of the floor.
  bool broken() const;
  /// Records what a cycle executed (its bound, >= 0) against its allocation. Throws
  /// covnav::Error for a negative or non-finite bound.
  void charge(double bound, double allocation);

  double budget() const { return budget_; }
  double pace() const { return pace_; }
  /// D minus every charge, at least 0.
  double left() const;
  double spent() const { return within_ + over_; }
  /// Charges of cycles within their allocation, and of the others.
  double spentWithin() const { return within_; }
  double spentOver() const { return over_; }
  std::size_t cycles() const { return cycles_; }
  std::size_t overCycles() const { return over_cycles_; }
  /// The floor's share of the budget (the planner's delta once nothing is left).
  static constexpr double floorShare() { return 1e-3; }

 private:
  double budget_;
  double pace_;
  double within_ = 0.0, over_ = 0.0;
  std::size_t cycles_ = 0, over_cycles_ = 0;
};

}  // namespace covnav::navigation
