#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace covnav::planner {

struct CrowdRiskOptions;

/// The risk models CrowdRiskOptions names by a field of its own (kept for the CLI, YAML, Python
/// and older callers); any other model is kRegistered, named by CrowdRiskOptions::model_spec.
enum class RiskModelKind {
  kChance,  ///< probabilistic: the exact Gaussian disc probability (chance constraints)
  kMargin,  ///< deterministic: each predicted mean inflated by a fixed margin, covariance ignored
  /// A set constraint: the robot disc must not meet any agent's prediction set, the ellipse
  /// {x : (x - mu)' Sigma^-1 (x - mu) <= -2 ln alpha} of each component at the grid instant
  /// nearest the interval (for `<base>_conf` built at the same alpha, exactly its conformal set).
  /// The promise is then alpha per agent and grid instant used (Boole), setBound().
  kSet,
  /// A model of the registry (registerRiskModel) without a field of its own: its spec, in
  /// CrowdRiskOptions::model_spec, names it and carries its parameters.
  kRegistered,
};

/// How the risks of one agent's successive intervals are combined (the chance models; see
/// CrowdRisk).
enum class TemporalModel {
  kAny,         ///< Boole's bound over intervals: holds for any temporal correlation
  kSharedDraw,  ///< the chain bound under one shared draw per agent: tighter, model-dependent
};

/// The robot over one checked interval [t1_s, t2_s]: what the risk of the interval needs.
struct RobotInterval {
  double t1_s = 0.0, t2_s = 0.0;
  Eigen::Vector2d p1_m = Eigen::Vector2d::Zero();     ///< position at t1
  Eigen::Vector2d p2_m = Eigen::Vector2d::Zero();     ///< position at t2
  Eigen::Vector2d p_mid_m = Eigen::Vector2d::Zero();  ///< position at the midpoint time
  double travel_m = 0.0;  ///< the largest distance from p_mid over the interval
  double slack_m = 0.0;   ///< the largest distance from the chord p1 -> p2 traversed at even speed
};

/// The interval of a robot moving at even speed from p1 (at t1) to p2 (at t2), strayed from that
/// chord by at most slack_m.
RobotInterval chordInterval(double t1_s, double t2_s, const Eigen::Vector2d& p1_m,
                            const Eigen::Vector2d& p2_m, double slack_m = 0.0);

/// What the shared-draw chain remembers of the previous interval (slack_m < 0: none, the plan's
/// first interval).
struct RiskEvent {
  double t1_s = 0.0, t2_s = 0.0;
  Eigen::Vector2d p1_m = Eigen::Vector2d::Zero(), p2_m = Eigen::Vector2d::Zero();
  double slack_m = -1.0;
  bool valid() const { return slack_m >= 0.0; }
};

/// One Gaussian component of an agent's prediction at one instant: weight (not normalised),
/// mean (m) and covariance (m^2).
struct RiskComponent {
  double w, mx, my, sxx, sxy, syy;
};

/// One agent's prediction as the risk models read it: steps[k] is the mixture at t0 + (k + 1) dt.
struct AgentPrediction {
  int id = -1;
  double t0_s = 0.0, dt_s = 0.4;
  std::vector<std::vector<RiskComponent>> steps;
  /// The components at time t (clamped to [t0, last step]) into out (cleared): linear in time
  /// between steps with as many components (else the nearer step's), the mean extrapolated back
  /// before the first step. The same interpolation as collision::interpolatePrediction.
  inline void componentsAt(double t_s, std::vector<RiskComponent>* out) const;
};

/// The predictions a risk model reads (CrowdRisk's data). Immutable once built: thread-safe.
struct CrowdPredictions {
  /// Unique per CrowdRisk: the key of a model's per-thread caches.
  std::uint64_t id = 0;
  std::vector<AgentPrediction> agents;
};

/// What the risk figures of a plan made with a model promise.
enum class RiskPromise {
  kNone,     ///< nothing: a deterministic clearance (margin)
  kPerPlan,  ///< a probability per plan, the planner's delta (chance)
  /// A probability per agent and grid instant the plan was checked at (set: setBound()).
  kPerInstant,
};

/// A risk model: how the planner turns the crowd's predictions into the risk of a robot interval,
/// and what that risk promises. The built-in models live in planner/src/risk_models/, one file
/// each; CrowdRisk holds the predictions and asks its model once per interval. A model is made
/// from CrowdRiskOptions by its registry entry (RiskModelEntry) and is immutable: thread-safe
/// (per-thread caches are keyed by CrowdPredictions::id).
class RiskModel {
 public:
  RiskModel() = default;
  virtual ~RiskModel() = default;
  RiskModel(const RiskModel&) = delete;
  RiskModel& operator=(const RiskModel&) = delete;

  /// The model's spec, as CrowdRiskOptions::parseModel reads it ("chance", "margin:0.3").
  virtual std::string name() const = 0;
  /// What a plan's risk figures promise.
  virtual RiskPromise promise() const = 0;
  /// Whether CrowdRiskOptions::temporal applies (the chance models).
  virtual bool usesTemporalModel() const { return false; }
  /// The miscoverage the predictor's sets must be built at (the set model), 0 when none.
  virtual double predictorAlpha() const { return 0.0; }
  /// The interval's bound by itself (Boole's bound over intervals), for a robot whose position at
  /// the interval's midpoint is p_mid and which stays within robot_travel_m of it: see
  /// CrowdRisk::intervalRisk(t1_s, t2_s, p_mid, robot_travel_m).
  virtual double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                               const Eigen::Vector2d& p_mid, double robot_travel_m) const = 0;
  /// What the interval adds to the bound on the union over the plan so far, the interval after
  /// `previous` (an invalid event for the first). A model without memory answers intervalBound()
  /// at (iv.p_mid_m, iv.travel_m). The planner's hot path: one call per interval.
  virtual double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                              const RiskEvent& previous) const = 0;
  /// The risk at one instant, radius robot + pedestrian: see CrowdRisk::instantRisk.
  virtual double instantRisk(const CrowdPredictions& crowd, double t_s,
                             const Eigen::Vector2d& p_world) const = 0;
  /// RiskPromise::kPerInstant: the promise over the instants checked inside [t1_s, t2_s] (see
  /// CrowdRisk::setBound); 0 for other models.
  virtual double setBound(const CrowdPredictions& crowd, double t1_s, double t2_s) const {
    (void)crowd, (void)t1_s, (void)t2_s;
    return 0.0;
  }
};

/// One entry of the risk-model registry: the spec "NAME" or "NAME:PARAMETERS" names it.
struct RiskModelEntry {
  std::string name;   ///< "chance", "margin", "set"
  std::string usage;  ///< how its spec is written, for the list of known models: "margin:M"
  /// The model options name (options.kind is this entry's kind, or kRegistered with a model_spec
  /// this entry's name starts); throws covnav::Error when its parameters are wrong.
  std::function<std::unique_ptr<const RiskModel>(const CrowdRiskOptions&)> make;
  /// Reads the spec into options; throws covnav::Error when it is malformed. Unset (a model with
  /// no field of its own in CrowdRiskOptions): kind = kRegistered, model_spec = spec, checked by
  /// make().
  std::function<void(const std::string& spec, CrowdRiskOptions* options)> parse;
  /// Empty when options suit the model, else what is wrong. Unset: nothing to check.
  std::function<std::string(const CrowdRiskOptions&)> validate;
  /// The built-in kind it answers for; kRegistered for a model named by model_spec.
  RiskModelKind kind = RiskModelKind::kRegistered;
};

/// Adds a model to the registry (the built-ins are in planner/src/risk_models/registry.cpp);
/// throws covnav::Error for an empty or taken name or an unset make. Thread-safe; register before
/// parsing the specs that name it.
void registerRiskModel(RiskModelEntry entry);
/// The entry spec names (its NAME before any ':'), null when none does. Thread-safe; entries live
/// as long as the program.
const RiskModelEntry* findRiskModel(const std::string& spec);
/// The entry options name: its kind's, or for kRegistered its model_spec's; null when none.
const RiskModelEntry* riskModelEntryOf(const CrowdRiskOptions& options);
/// The model options name (see RiskModelEntry::make); throws covnav::Error when none does.
std::unique_ptr<const RiskModel> makeRiskModel(const CrowdRiskOptions& options);
/// The registered specs' usages, "chance, margin:M, set:A" and any added.
std::string knownRiskModels();

/// The calling thread's component buffer for one query: the building blocks below fill it with
/// AgentPrediction::componentsAt, found once per query (a function of the library, so that one
/// thread-local look-up serves the whole query) and not reallocated once grown. Not for nested use
/// within one query.
std::vector<RiskComponent>& threadComponents();

/// The weighted disc risk of a mixture, sum_i w_i / sum w * component_risk(c_i): the combination
/// over components of a model that treats a mixture as its mixing law.
template <typename ComponentRisk>
double mixtureRisk(const std::vector<RiskComponent>& comps, const ComponentRisk& component_risk) {
  double total = 0.0, weight_sum = 0.0;
  for (const auto& c : comps) weight_sum += c.w;
  for (const auto& c : comps) total += c.w / weight_sum * component_risk(c);
  return total;
}

/// The interval bound of a memoryless model whose agent risk is disc_risk(components, p, radius)
/// (a mixture's, e.g. by mixtureRisk): each agent at the interval's midpoint, the disc about p_mid
/// inflated by the robot's travel and the pedestrian's reach (radius robot + pedestrian +
/// travel + max_speed (t2 - t1) / 2), Boole over agents, clamped to 1.
template <typename DiscRisk>
double booleIntervalBound(const CrowdPredictions& crowd, double contact_radius_m,
                          double max_pedestrian_speed_mps, double t1_s, double t2_s,
                          const Eigen::Vector2d& p_mid, double robot_travel_m,
                          const DiscRisk& disc_risk) {
  const double tm = 0.5 * (t1_s + t2_s);
  std::vector<RiskComponent>& comps = threadComponents();
  const double radius = contact_radius_m + std::max(0.0, robot_travel_m) +
                        max_pedestrian_speed_mps * 0.5 * std::abs(t2_s - t1_s);
  double total = 0.0;
  for (const auto& a : crowd.agents) {
    a.componentsAt(tm, &comps);
    total += disc_risk(comps, p_mid, radius);
    if (total >= 1.0) return 1.0;
  }
  return std::min(total, 1.0);
}

/// The instant risk of such a model: disc_risk at radius contact_radius_m, Boole over agents,
/// clamped to 1.
template <typename DiscRisk>
double booleInstantRisk(const CrowdPredictions& crowd, double contact_radius_m, double t_s,
                        const Eigen::Vector2d& p_world, const DiscRisk& disc_risk) {
  std::vector<RiskComponent>& comps = threadComponents();
  double total = 0.0;
  for (const auto& a : crowd.agents) {
    a.componentsAt(t_s, &comps);
    total += disc_risk(comps, p_world, contact_radius_m);
  }
  return std::min(total, 1.0);
}

inline void AgentPrediction::componentsAt(double t, std::vector<RiskComponent>* out) const {
  out->clear();
  const std::size_t n = steps.size();
  const double t_first = t0_s + dt_s, t_last = t0_s + static_cast<double>(n) * dt_s;
  t = std::clamp(t, t0_s, t_last);
  if (t <= t_first) {
    const auto& first = steps.front();
    if (n < 2 || first.size() != steps[1].size() || t >= t_first) {
      *out = first;
      return;
    }
    const double back = (t_first - t) / dt_s;
    for (std::size_t i = 0; i < first.size(); ++i) {
      RiskComponent c = first[i];
      c.mx -= back * (steps[1][i].mx - first[i].mx);
      c.my -= back * (steps[1][i].my - first[i].my);
      out->push_back(c);
    }
    return;
  }
  const double u = std::min((t - t_first) / dt_s, static_cast<double>(n - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(u), n - 1);
  if (k + 1 >= n) {
    *out = steps.back();
    return;
  }
  const double f = u - static_cast<double>(k);
  const auto& m0 = steps[k];
  const auto& m1 = steps[k + 1];
  if (f <= 0.0) {
    *out = m0;
    return;
  }
  if (m0.size() != m1.size()) {
    *out = f < 0.5 ? m0 : m1;
    return;
  }
  const double g = 1.0 - f;
  for (std::size_t i = 0; i < m0.size(); ++i) {
    const RiskComponent& c0 = m0[i];
    const RiskComponent& c1 = m1[i];
    out->push_back({g * c0.w + f * c1.w, g * c0.mx + f * c1.mx, g * c0.my + f * c1.my,
                    g * c0.sxx + f * c1.sxx, g * c0.sxy + f * c1.sxy, g * c0.syy + f * c1.syy});
  }
}

}  // namespace covnav::planner
