// The chance model with the shared-draw chain over time (TemporalModel::kSharedDraw; CrowdRisk's
// class comment): under one standard-normal draw per agent for the whole horizon each interval's
// event is a capsule, and the union over intervals is bounded by the chain
// P(A_1) + sum_k P(A_k and not A_k-1), its terms by collision::sharedDrawDifferenceScaled.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "chance_bound.h"
#include "covnav/collision/shared_draw.h"
#include "covnav/planner/crowd_risk.h"

namespace covnav::planner {
namespace {

// Chain terms whose screening bound is below this use the bound (cheap) instead of the chain's
// quadrature: at most 1e-6 per agent and interval more than the chain would give.
constexpr double kChainFloor = 1e-6;
// The chain quadrature's absolute tolerance floor (its error estimate is added to each term).
constexpr double kChainTolerance = 1e-7;
// The chain quadrature's tolerance relative to the term itself (until session 14: 1e-3 of the
// term's screening bound, often many times the term).
constexpr double kChainRelativeTolerance = 1e-2;

struct Chol {
  double l00, l10, l11;
  bool ok;
};

Chol cholesky(double sxx, double sxy, double syy) {
  Chol c{0.0, 0.0, 0.0, false};
  if (!(sxx > 0.0)) return c;
  c.l00 = std::sqrt(sxx);
  c.l10 = sxy / c.l00;
  const double r = syy - c.l10 * c.l10;
  if (!(r > 0.0)) return c;
  c.l11 = std::sqrt(r);
  c.ok = true;
  return c;
}

// Spectral norm of (L_t - L_m) L_m^-1 for lower-triangular factors.
double relativeChange(const Chol& t, const Chol& m) {
  // L_m^-1 = [1/a, 0; -b/(a c), 1/c] for L_m = [a, 0; b, c].
  const double i00 = 1.0 / m.l00, i10 = -m.l10 / (m.l00 * m.l11), i11 = 1.0 / m.l11;
  const double d00 = t.l00 - m.l00, d10 = t.l10 - m.l10, d11 = t.l11 - m.l11;
  // D = [d00, 0; d10, d11] * [i00, 0; i10, i11]
  const double a = d00 * i00, b = 0.0, c = d10 * i00 + d11 * i10, d = d11 * i11;
  const double fro2 = a * a + b * b + c * c + d * d, det = a * d - b * c;
  return std::sqrt(0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4.0 * det * det))));
}

// The factor c > 0 with x = c ref, y = c ref_y and z = c ref_z (covariances, to 1e-12 relative),
// or -1 when there is none: members of one Gaussian scale family at three times.
double scaleOf(const RiskComponent& ref, const RiskComponent& x, const RiskComponent& ref_y,
               const RiskComponent& y, const RiskComponent& ref_z, const RiskComponent& z) {
  if (!(ref.sxx > 0.0)) return -1.0;
  const double c = x.sxx / ref.sxx;
  const auto times = [c](const RiskComponent& r, const RiskComponent& v) {
    const double tol = 1e-12 * (std::abs(v.sxx) + std::abs(v.syy));
    return std::abs(v.sxx - c * r.sxx) <= tol && std::abs(v.syy - c * r.syy) <= tol &&
           std::abs(v.sxy - c * r.sxy) <= tol;
  };
  return c > 0.0 && times(ref, x) && times(ref_y, y) && times(ref_z, z) ? c : -1.0;
}

// x == y to 1e-12 relative.
bool nearlyEqual(double x, double y) {
  return std::abs(x - y) <= 1e-12 * (std::abs(x) + std::abs(y));
}

// x's covariance is ref's times scale (to 1e-12 relative).
bool proportional(const RiskComponent& x, const RiskComponent& ref, double scale) {
  return nearlyEqual(x.sxx, scale * ref.sxx) && nearlyEqual(x.syy, scale * ref.syy) &&
         std::abs(x.sxy - scale * ref.sxy) <= 1e-12 * (std::abs(x.sxx) + std::abs(x.syy));
}

Eigen::Matrix2d covarianceOf(const RiskComponent& c) {
  Eigen::Matrix2d cov;
  cov << c.sxx, c.sxy, c.sxy, c.syy;
  return cov;
}

class SharedDrawChanceModel final : public RiskModel {
 public:
  explicit SharedDrawChanceModel(const CrowdRiskOptions& o)
      : disc_(o),
        contact_radius_m_(o.robot_radius_m + o.pedestrian_radius_m),
        max_pedestrian_speed_mps_(o.max_pedestrian_speed_mps),
        screen_probability_(o.screen_probability) {}
  std::string name() const override { return "chance"; }
  RiskPromise promise() const override { return RiskPromise::kPerPlan; }
  bool usesTemporalModel() const override { return true; }
  /// The kAny bound (CrowdRisk::intervalRisk(t1, t2, p_mid, travel) gives it for every model).
  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const override {
    return disc_.intervalBound(crowd, t1_s, t2_s, p_mid, robot_travel_m);
  }
  double intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                      const RiskEvent& previous) const override;
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const override {
    return disc_.instantRisk(crowd, t_s, p_world);
  }

 private:
  // The shared-draw interval event of every component of agent a: x(tm) in disc(centre, radius).
  struct ModelEvent {
    RiskComponent at_mid;
    collision::Capsule capsule;
  };
  // What the chain remembers of the previous call on this thread: the previous interval's events
  // are usually the ones it computed (a rollout checks its intervals in order), keyed by
  // instance and event.
  struct Cache {
    std::uint64_t owner = 0;
    RiskEvent event;
    std::vector<std::size_t> offset;  // agent a's events: [offset[a], offset[a + 1])
    std::vector<ModelEvent> events;
  };
  // Every per-thread buffer of one intervalRisk() call, found once per call (one thread-local
  // look-up instead of one per buffer and helper).
  struct Scratch {
    Cache last, next;
    std::vector<ModelEvent> now, computed;
    std::vector<RiskComponent> c1, c2, cm, ck;  // modelEvents()
    std::vector<double> screen;                 // agentChainRisk()
    std::vector<std::size_t> exact, family, rest;
    std::vector<collision::ScaleComponent> members;
  };
  void modelEvents(const AgentPrediction& a, double t1, double t2, const Eigen::Vector2d& p1,
                   const Eigen::Vector2d& p2, double slack, std::vector<ModelEvent>* out,
                   Scratch& scratch) const;
  // One agent's chain term over its components' events (weights over weight_sum), `before` its
  // previous interval's events (as many as now) or null when there is no chain.
  static double agentChainRisk(const std::vector<ModelEvent>& now, const ModelEvent* before,
                               double weight_sum, double screen_probability, Scratch& scratch);
  // agentChainRisk()'s steps. The screening bound of each of now's events into scratch.screen
  // and the events left for the quadrature into scratch.exact; returns the sum of the others'
  // weighted bounds.
  static double screenEvents(const std::vector<ModelEvent>& now, double weight_sum,
                             double screen_probability, Scratch& scratch);
  // The scale family of scratch.exact's first event: its events into scratch.family, their
  // scales and weights into scratch.members, the events not in it into scratch.rest, and the
  // family's capsules now and before (none: radius -1) into *a and *b.
  static void gatherFamily(const std::vector<ModelEvent>& now, const ModelEvent* before,
                           double weight_sum, Scratch& scratch, collision::Capsule* a,
                           collision::Capsule* b);
  // The family's term (er its first event now, br before or null): the lesser of its weighted
  // screening bounds' sum and its chain value.
  static double familyTerm(const ModelEvent& er, const ModelEvent* br, const collision::Capsule& a,
                           const collision::Capsule& b, const Scratch& scratch);

  // The calling thread's buffers. Not inlined: the one thread-local look-up of a call then
  // stays one (GCC would otherwise specialise the helpers on the buffers' address and repeat the
  // look-up at each use inside them).
  __attribute__((noinline)) static Scratch& threadScratch() {
    thread_local Scratch scratch;
    return scratch;
  }

  detail::ChanceDisc disc_;
  double contact_radius_m_, max_pedestrian_speed_mps_, screen_probability_;
};

void SharedDrawChanceModel::modelEvents(const AgentPrediction& a, double t1, double t2,
                                        const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                                        double slack, std::vector<ModelEvent>* out,
                                        Scratch& scratch) const {
  std::vector<RiskComponent>&c1 = scratch.c1, &c2 = scratch.c2, &cm = scratch.cm;
  const double tm = 0.5 * (t1 + t2);
  a.componentsAt(t1, &c1);
  a.componentsAt(t2, &c2);
  a.componentsAt(tm, &cm);
  out->clear();
  const double r0 = contact_radius_m_;
  // A grid time strictly inside the interval, where the mean's linear pieces meet.
  double t_kink = -1.0;
  const double k = std::ceil((t1 - a.t0_s) / a.dt_s + 1e-9);
  if (k >= 0.0 && a.t0_s + k * a.dt_s < t2 - 1e-9 && k <= static_cast<double>(a.steps.size()))
    t_kink = a.t0_s + k * a.dt_s;
  std::vector<RiskComponent>& ck = scratch.ck;
  if (t_kink >= 0.0) a.componentsAt(t_kink, &ck);
  const bool same =
      c1.size() == cm.size() && c2.size() == cm.size() && (t_kink < 0.0 || ck.size() == cm.size());
  double kappa_first = 1.0;
  for (std::size_t i = 0; i < cm.size(); ++i) {
    const RiskComponent& m = cm[i];
    const RiskComponent& a1 = same ? c1[i] : m;
    const RiskComponent& a2 = same ? c2[i] : m;
    const Eigen::Vector2d mu1(a1.mx, a1.my), mu2(a2.mx, a2.my), mum(m.mx, m.my);
    const Eigen::Vector2d q1 = p1 - mu1, q2 = p2 - mu2;
    double h = std::max(0.0, slack);
    if (same && t_kink >= 0.0) {
      const double f = (t_kink - t1) / (t2 - t1);
      h += (Eigen::Vector2d(ck[i].mx, ck[i].my) - (mu1 + f * (mu2 - mu1))).norm();
    }
    // Relative change of the covariance factor over the interval. It does not change with the
    // covariance's scale: a component whose three covariances are the first one's times one
    // factor (a Gaussian scale mixture's members) takes the first one's value.
    double kappa = 1.0;
    if (i > 0 && same && scaleOf(cm[0], m, c1[0], a1, c2[0], a2) > 0.0) {
      kappa = kappa_first;
    } else {
      const Chol lm = cholesky(m.sxx, m.sxy, m.syy);
      if (lm.ok && same) {
        const Chol l1 = cholesky(a1.sxx, a1.sxy, a1.syy), l2 = cholesky(a2.sxx, a2.sxy, a2.syy);
        if (l1.ok && l2.ok) kappa = std::max(relativeChange(l1, lm), relativeChange(l2, lm));
      }
    }
    if (i == 0) kappa_first = kappa;
    if (kappa < 0.5) {
      // x(tm) within R + h + kappa |x(tm) - mu(tm)| of the relative chord, moved to mu(tm).
      const double q_far = std::max(q1.norm(), q2.norm());
      const double radius = r0 + h + kappa * (q_far + r0 + h) / (1.0 - kappa);
      out->push_back({m, {mum + q1, mum + q2, radius}});
    } else {
      // The covariance changes too fast within the interval for the model's event: the
      // any-model inflation (pedestrian speed bound) about the robot's midpoint instead.
      const double radius = r0 + 0.5 * (p2 - p1).norm() + std::max(0.0, slack) +
                            max_pedestrian_speed_mps_ * 0.5 * (t2 - t1);
      const Eigen::Vector2d c = 0.5 * (p1 + p2);
      out->push_back({m, {c, c, radius}});
    }
  }
}

double SharedDrawChanceModel::screenEvents(const std::vector<ModelEvent>& now, double weight_sum,
                                           double screen_probability, Scratch& scratch) {
  std::vector<double>& screen = scratch.screen;
  std::vector<std::size_t>& exact = scratch.exact;
  screen.resize(now.size());
  exact.clear();
  double total = 0.0;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const ModelEvent& e = now[i];
    const Eigen::Vector2d mid = 0.5 * (e.capsule.a_m + e.capsule.b_m);
    const double hull = e.capsule.radius_m + 0.5 * (e.capsule.b_m - e.capsule.a_m).norm();
    screen[i] = detail::screenBound(e.at_mid, mid, hull);
    if (screen[i] >= std::max(screen_probability, kChainFloor))
      exact.push_back(i);
    else
      total += e.at_mid.w / weight_sum * screen[i];
  }
  return total;
}

void SharedDrawChanceModel::gatherFamily(const std::vector<ModelEvent>& now,
                                         const ModelEvent* before, double weight_sum,
                                         Scratch& scratch, collision::Capsule* a,
                                         collision::Capsule* b) {
  const std::vector<std::size_t>& exact = scratch.exact;
  std::vector<collision::ScaleComponent>& members = scratch.members;
  std::vector<std::size_t>&family = scratch.family, &rest = scratch.rest;
  const std::size_t r = exact.front();
  const ModelEvent& er = now[r];
  const ModelEvent* br = before ? before + r : nullptr;
  family.assign(1, r);
  rest.clear();
  const collision::Capsule none{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), -1.0};
  *a = er.capsule;
  *b = br ? br->capsule : none;
  members.assign(1, {1.0, er.at_mid.w / weight_sum});
  for (std::size_t k = 1; k < exact.size(); ++k) {
    const std::size_t j = exact[k];
    const ModelEvent& ej = now[j];
    const ModelEvent* bj = before ? before + j : nullptr;
    const double scale = er.at_mid.sxx > 0.0 ? ej.at_mid.sxx / er.at_mid.sxx : -1.0;
    bool joins = scale > 0.0 && ej.at_mid.mx == er.at_mid.mx && ej.at_mid.my == er.at_mid.my &&
                 ej.capsule.a_m == er.capsule.a_m && ej.capsule.b_m == er.capsule.b_m &&
                 proportional(ej.at_mid, er.at_mid, scale);
    if (joins && br)
      joins = bj->at_mid.mx == br->at_mid.mx && bj->at_mid.my == br->at_mid.my &&
              bj->capsule.a_m == br->capsule.a_m && bj->capsule.b_m == br->capsule.b_m &&
              proportional(bj->at_mid, br->at_mid, scale);
    if (!joins) {
      rest.push_back(j);
      continue;
    }
    family.push_back(j);
    members.push_back({scale, ej.at_mid.w / weight_sum});
    // One capsule for the family: the widest now (more of A counts) and the narrowest before
    // (less of it is taken away), so that the family's value bounds each member's from above.
    a->radius_m = std::max(a->radius_m, ej.capsule.radius_m);
    if (br) b->radius_m = std::min(b->radius_m, bj->capsule.radius_m);
  }
}

double SharedDrawChanceModel::familyTerm(const ModelEvent& er, const ModelEvent* br,
                                         const collision::Capsule& a, const collision::Capsule& b,
                                         const Scratch& scratch) {
  const std::vector<collision::ScaleComponent>& members = scratch.members;
  const std::vector<std::size_t>& family = scratch.family;
  double bound = 0.0, weight = 0.0;
  for (std::size_t k = 0; k < family.size(); ++k) {
    bound += members[k].weight * scratch.screen[family[k]];
    weight += members[k].weight;
  }
  const double exact_value = collision::sharedDrawDifferenceScaled(
      Eigen::Vector2d(er.at_mid.mx, er.at_mid.my), covarianceOf(er.at_mid), a,
      br ? Eigen::Vector2d(br->at_mid.mx, br->at_mid.my)
         : Eigen::Vector2d(er.at_mid.mx, er.at_mid.my),
      br ? covarianceOf(br->at_mid) : covarianceOf(er.at_mid), b, members.data(), members.size(),
      kChainTolerance * weight, kChainRelativeTolerance);
  return exact_value >= 0.0 ? std::min(bound, exact_value) : bound;
}

double SharedDrawChanceModel::agentChainRisk(const std::vector<ModelEvent>& now,
                                             const ModelEvent* before, double weight_sum,
                                             double screen_probability, Scratch& scratch) {
  // Screening: for each component the disc about its capsule's middle that holds the capsule,
  // by the half-plane bound (an upper bound on P(A_k), so also on P(A_k and not A_k-1)); below
  // kChainFloor the bound itself is used (the quadrature costs microseconds).
  double total = screenEvents(now, weight_sum, screen_probability, scratch);
  // The components left for the quadrature, taken in scale families: those that share the first
  // one's mean, capsule (and, chained, its previous mean and capsule) and whose covariances are
  // that one's times one scale at both ends (a Gaussian scale mixture) share one quadrature
  // (collision::sharedDrawDifferenceScaled); the others get their own. A family's term is the
  // lesser of its weighted screening bounds' sum and its chain value.
  std::vector<std::size_t>& exact = scratch.exact;
  while (!exact.empty()) {
    const std::size_t r = exact.front();
    collision::Capsule a, b;
    gatherFamily(now, before, weight_sum, scratch, &a, &b);
    total += familyTerm(now[r], before ? before + r : nullptr, a, b, scratch);
    exact.swap(scratch.rest);
  }
  return total;
}

double SharedDrawChanceModel::intervalRisk(const CrowdPredictions& crowd, const RobotInterval& iv,
                                           const RiskEvent& previous) const {
  // The previous interval's events are usually the ones the last call on this thread computed
  // (a rollout checks its intervals in order): kept per thread, keyed by instance and event.
  Scratch& scratch = threadScratch();
  Cache &last = scratch.last, &next = scratch.next;
  const auto same = [](const RiskEvent& x, const RiskEvent& y) {
    return x.t1_s == y.t1_s && x.t2_s == y.t2_s && x.p1_m == y.p1_m && x.p2_m == y.p2_m &&
           x.slack_m == y.slack_m;
  };
  const bool chain = previous.valid();
  const bool cached = chain && last.owner == crowd.id && same(last.event, previous);
  next.owner = crowd.id;
  next.event = RiskEvent{iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, std::max(0.0, iv.slack_m)};
  next.offset.assign(1, 0);
  next.events.clear();
  std::vector<ModelEvent>&now = scratch.now, &computed = scratch.computed;
  double total = 0.0;
  for (std::size_t ai = 0; ai < crowd.agents.size(); ++ai) {
    const AgentPrediction& a = crowd.agents[ai];
    modelEvents(a, iv.t1_s, iv.t2_s, iv.p1_m, iv.p2_m, iv.slack_m, &now, scratch);
    next.events.insert(next.events.end(), now.begin(), now.end());
    next.offset.push_back(next.events.size());
    const ModelEvent* before_begin = nullptr;
    std::size_t before_size = 0;
    if (cached) {
      before_begin = last.events.data() + last.offset[ai];
      before_size = last.offset[ai + 1] - last.offset[ai];
    } else if (chain) {
      modelEvents(a, previous.t1_s, previous.t2_s, previous.p1_m, previous.p2_m, previous.slack_m,
                  &computed, scratch);
      before_begin = computed.data();
      before_size = computed.size();
    }
    double weight_sum = 0.0;
    for (const auto& e : now) weight_sum += e.at_mid.w;
    const bool chained = chain && before_size == now.size();
    total += agentChainRisk(now, chained ? before_begin : nullptr, weight_sum, screen_probability_,
                            scratch);
    if (total >= 1.0) break;
  }
  if (next.offset.size() == crowd.agents.size() + 1) std::swap(last, next);
  return std::min(total, 1.0);
}

}  // namespace

std::unique_ptr<const RiskModel> detail::makeSharedDrawChance(const CrowdRiskOptions& options) {
  return std::make_unique<SharedDrawChanceModel>(options);
}

}  // namespace covnav::planner
