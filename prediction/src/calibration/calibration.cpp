// `covnav calibrate`: fits gsm, conf and aci on the calibration half of a split's val part and
// measures them on the selection half (docs/calibration.md). Never reads a test part.
#include "covnav/prediction/calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <tuple>

#include "calibration/calibrated_predictors.h"
#include "calibration/calibration_model.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/core/progress.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "json_fields.h"

namespace covnav::prediction {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& calibrationMethods() {
  static const std::vector<std::string> kMethods = {"gsm", "conf", "aci", "ogsm"};
  return kMethods;
}

std::string calibrationModelPath(const std::string& models_dir, const std::string& base,
                                 const std::string& method, const std::string& model_set) {
  return (fs::path(models_dir) / (base + "_" + method + "_" + model_set + ".json")).string();
}

std::string onlineGridProblem(const std::vector<double>& prior_strengths,
                              const std::vector<double>& forgettings) {
  for (double l : prior_strengths) {
    if (!(l > 0.0) || !std::isfinite(l)) return "prior strengths must be finite and > 0";
  }
  for (double r : forgettings) {
    if (!(r > 0.0 && r <= 1.0)) return "forgetting factors must lie in (0, 1]";
  }
  return {};
}

std::string CalibrateOptions::validate() const {
  const auto& m = calibrationMethods();
  if (std::find(m.begin(), m.end(), method) == m.end()) {
    return "unknown method '" + method + "' (expected gsm, conf, aci or ogsm)";
  }
  if (base.empty()) return "no base predictor given";
  if (!isModelSetName(model_set)) return "unknown model set '" + model_set + "'";
  if (models_dir.empty()) return "no models folder given";
  if (scales.empty()) return "gsm needs at least one scale";
  for (double s : scales) {
    if (!(s > 0.0) || !std::isfinite(s)) return "scales must be finite and > 0";
  }
  if (!(alpha > 0.0 && alpha < 1.0)) return "alpha must lie in (0, 1)";
  if (gammas.empty()) return "aci needs at least one gamma";
  for (double g : gammas) {
    if (!(g > 0.0 && g < 1.0)) return "gammas must lie in (0, 1)";
  }
  if (prior_strengths.empty() || forgettings.empty()) {
    return "ogsm needs at least one prior strength and one forgetting factor";
  }
  if (auto why = onlineGridProblem(prior_strengths, forgettings); !why.empty()) return why;
  if (held_out != "file" && held_out != "scene") return "held_out must be file or scene";
  return {};
}

namespace detail {

/// The fields every calibration file holds, whatever its method (one list; each method's own
/// fields are written and read below).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(CalibrationModel, method, base, model_set, dt_s,
                                                horizon_steps, sigma_floor_m, standing_speed_mps,
                                                val_seed, command, alpha, report)

namespace {
constexpr const char* kFormatName = "covnav-calibration";

std::string hint(const std::string& method, const std::string& base, const std::string& set) {
  return "regenerate it with `covnav calibrate " + method + " --base " + base + " --split " +
         (set.empty() ? "SET" : set) + "`";
}
}  // namespace

std::string CalibrationModel::validate() const {
  if (method != "gsm" && method != "conf" && method != "aci" && method != "ogsm") {
    return "unknown method " + method;
  }
  if (!(dt_s > 0.0) || horizon_steps < 1) return "bad dt or horizon";
  if (!(sigma_floor_m >= 0.05 - 1e-12)) return "sigma floor below 5 cm";
  if (method == "gsm") {
    if (static_cast<int>(weights.size()) != kMotionClasses) return "gsm needs two motion classes";
    for (const auto& cls : weights) {
      if (static_cast<int>(cls.size()) != horizon_steps) return "gsm weights: wrong step count";
      for (const auto& w : cls) {
        ScaleMixtureLaw law{scales, w};
        if (auto p = law.validate(); !p.empty()) return "gsm law: " + p;
      }
    }
  }
  if (method == "conf") {
    if (static_cast<int>(scores.size()) != horizon_steps) return "conf: wrong step count";
    for (const auto& s : scores) {
      if (s.empty()) return "conf: a step without scores";
      if (!std::is_sorted(s.begin(), s.end())) return "conf: scores not ascending";
    }
  }
  if (!(alpha > 0.0 && alpha < 1.0)) return "alpha outside (0, 1)";
  if (method == "aci" &&
      !(gamma > 0.0 && gamma < 1.0 && min_scale > 0.0 && max_scale > min_scale)) {
    return "aci: bad gamma or scale bounds";
  }
  if (method == "ogsm") {
    OnlineScaleMixtureOptions o;
    o.prior_strength = prior_strength;
    o.forgetting = forgetting;
    o.uniform_share = uniform_share;
    o.window = window;
    o.em_iterations = em_iterations;
    if (auto p = o.validate(); !p.empty()) return "ogsm: " + p;
  }
  return {};
}

void saveCalibrationModel(const CalibrationModel& m, const std::string& path) {
  if (auto p = m.validate(); !p.empty()) throw Error(path + ": refusing to save: " + p);
  json j = m;
  j["format"] = kFormatName;
  j["format_version"] = CalibrationModel::kFormatVersion;
  if (m.method == "gsm") {
    j["scales"] = m.scales;
    j["weights"] = {{"moving", m.weights[0]}, {"standing", m.weights[1]}};
  }
  if (m.method == "conf") j["scores"] = m.scores;
  if (m.method == "aci") {
    j["gamma"] = m.gamma;
    j["min_scale"] = m.min_scale;
    j["max_scale"] = m.max_scale;
  }
  if (m.method == "ogsm") {
    j["prior_strength"] = m.prior_strength;
    j["forgetting"] = m.forgetting;
    j["uniform_share"] = m.uniform_share;
    j["window"] = m.window;
    j["em_iterations"] = m.em_iterations;
  }
  core::writeFileAtomic(path, j.dump(1) + "\n");
}

CalibrationModel loadCalibrationModel(const std::string& path, const std::string& method,
                                      const std::string& base, const std::string& set) {
  const std::string how = hint(method, base, set);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(path + ": calibration file not found; " + how +
                " (or set the models folder to one that holds it)");
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  CalibrationModel m;
  try {
    const json j = json::parse(buffer.str());
    if (!j.is_object() || j.value("format", std::string()) != kFormatName) {
      throw Error(path + ": not a covnav calibration file; " + how);
    }
    if (j.at("format_version").get<int>() != CalibrationModel::kFormatVersion) {
      throw Error(path + ": calibration format version " +
                  std::to_string(j.at("format_version").get<int>()) + ", this build reads " +
                  std::to_string(CalibrationModel::kFormatVersion) + "; " + how);
    }
    m.method = j.at("method").get<std::string>();
    m.base = j.at("base").get<std::string>();
    m.model_set = j.at("model_set").get<std::string>();
    if (m.method != method || m.base != base || (!set.empty() && m.model_set != set)) {
      throw Error(path + ": holds " + m.method + " of " + m.base + " on " + m.model_set +
                  ", expected " + method + " of " + base + " on " + set + "; " + how);
    }
    try {
      checkFields(j, json(CalibrationModel{}), path, {"command", "report"});
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + "; " + how);
    }
    m = j.get<CalibrationModel>();
    if (m.method == "gsm") {
      m.scales = j.at("scales").get<std::vector<double>>();
      m.weights = {j.at("weights").at("moving").get<std::vector<std::vector<double>>>(),
                   j.at("weights").at("standing").get<std::vector<std::vector<double>>>()};
    }
    if (m.method == "conf") m.scores = j.at("scores").get<std::vector<std::vector<double>>>();
    if (m.method == "aci") {
      m.gamma = j.at("gamma").get<double>();
      m.min_scale = j.at("min_scale").get<double>();
      m.max_scale = j.at("max_scale").get<double>();
    }
    if (m.method == "ogsm") {
      m.prior_strength = j.at("prior_strength").get<double>();
      m.forgetting = j.at("forgetting").get<double>();
      m.uniform_share = j.at("uniform_share").get<double>();
      m.window = j.at("window").get<int>();
      m.em_iterations = j.at("em_iterations").get<int>();
    }
  } catch (const json::exception& e) {
    throw Error(path + ": not a valid calibration file (" + e.what() + "); " + how);
  }
  if (auto p = m.validate(); !p.empty()) throw Error(path + ": invalid: " + p + "; " + how);
  return m;
}

namespace {

/// A base prediction of one target with its truth.
struct Point {
  std::string scene;
  int agent_id = -1;
  int motion_class = 0;
  std::size_t window = 0;
  std::vector<core::Gaussian2> steps;
  std::vector<Eigen::Vector2d> truth;
};

/// Returns the predictions recorded from another predictor for the same observations (keyed by
/// t0, the agents' ids and the first agent's last position), so the base runs once per half.
class ReplayPredictor final : public Predictor {
 public:
  using Key = std::tuple<long long, std::vector<int>, long long, long long>;
  using Table = std::map<Key, std::vector<core::PredictedTrajectory>>;
  static Key keyOf(const Observation& obs) {
    std::vector<int> ids;
    for (const auto& a : obs.agents) ids.push_back(a.id);
    const Eigen::Vector2d p =
        obs.agents.empty() ? Eigen::Vector2d::Zero() : obs.agents[0].p_world.back();
    return {std::llround(obs.t0_s * 1e6), ids, std::llround(p.x() * 1e6),
            std::llround(p.y() * 1e6)};
  }
  ReplayPredictor(std::string name, std::shared_ptr<const Table> table)
      : name_(std::move(name)), table_(std::move(table)) {}
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& obs) const override {
    const auto it = table_->find(keyOf(obs));
    if (it == table_->end()) throw Error("calibrate: no recorded base prediction for a window");
    return it->second;
  }

 private:
  std::string name_;
  std::shared_ptr<const Table> table_;
};

struct Half {
  std::string base_name;
  std::vector<Window> windows;
  std::vector<Point> points;
  std::shared_ptr<ReplayPredictor::Table> table;
  /// A predictor that replays the base's predictions on this half.
  std::unique_ptr<Predictor> replay() const {
    return std::make_unique<ReplayPredictor>(base_name, table);
  }
};

/// NLL per point of the scale mixture with the given weights.
double scaleMixtureNll(const std::vector<core::Gaussian2>& g, const std::vector<Eigen::Vector2d>& y,
                       const std::vector<double>& scales, const std::vector<double>& weights) {
  double s = 0.0;
  const ScaleMixtureLaw law{scales, weights};
  for (std::size_t i = 0; i < g.size(); ++i) {
    s -= scaleMixtureOf(g[i], law, kCalibrationSigmaFloorM).logPdf(y[i]);
  }
  return g.empty() ? 0.0 : s / static_cast<double>(g.size());
}

Half runBase(const Predictor& base, std::vector<Window> windows, const std::string& label,
             bool progress) {
  Half h;
  h.base_name = base.name();
  h.windows = std::move(windows);
  h.table = std::make_shared<ReplayPredictor::Table>();
  core::ProgressBar bar(label, h.windows.size(), progress);
  for (std::size_t w = 0; w < h.windows.size(); ++w) {
    const auto& win = h.windows[w];
    auto preds = predictWindow(base, win);
    for (std::size_t idx : win.targets) {
      Point p;
      p.scene = win.scene;
      p.agent_id = win.observation.agents[idx].id;
      p.motion_class = motionClassOf(win.observation.agents[idx], kStandingSpeedMps);
      p.window = w;
      for (const auto& step : preds[idx].steps) {
        if (step.size() != 1) {
          throw Error("calibrate: base '" + base.name() +
                      "' gives mixtures; gsm, conf and aci need one Gaussian per step");
        }
        p.steps.push_back(step.top());
      }
      p.truth = win.future[idx].p_world;
      h.points.push_back(std::move(p));
    }
    (*h.table)[ReplayPredictor::keyOf(win.observation)] = std::move(preds);
    bar.update(w + 1);
  }
  bar.finish();
  return h;
}

json metricsJson(const MetricsReport& r) {
  return {{"samples", r.samples},
          {"pedestrians", r.pedestrians},
          {"hdr1", 100 * r.hdr1},
          {"hdr3", 100 * r.hdr3},
          {"nll", r.nll},
          {"sharpness", r.sharpness},
          {"coverage_levels", r.coverage_levels},
          {"coverage", r.coverage}};
}

/// Kolmogorov distance of the HDR levels from the uniform law, per step: how far the
/// fitted radial law is from the observed one (0 when they agree).
std::vector<double> levelKs(const std::vector<SampleScores>& scores, int steps) {
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    std::vector<double> u;
    for (const auto& s : scores) u.push_back(s.hdr_level[k]);
    std::sort(u.begin(), u.end());
    double ks = 0.0;
    const double n = static_cast<double>(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      ks = std::max({ks, std::abs(u[i] - i / n), std::abs((i + 1) / n - u[i])});
    }
    out.push_back(ks);
  }
  return out;
}

/// The gsm weights [class][step][scale] fitted on the points `use` accepts (all when empty),
/// with the per-step fit report and the total base and fitted NLL (nats, summed over points).
struct GsmFit {
  std::vector<std::vector<std::vector<double>>> weights;
  json fits = json::array();
  double nll_base = 0.0, nll_fit = 0.0;
};

GsmFit fitGsm(const std::vector<Point>& points, const std::function<bool(const Point&)>& use, int H,
              const CalibrateOptions& o) {
  GsmFit out;
  auto& weights = out.weights;
  auto& fits = out.fits;
  double& nll_base = out.nll_base;
  double& nll_fit = out.nll_fit;
  weights.assign(kMotionClasses, {});
  for (int k = 0; k < H; ++k) {
    std::vector<core::Gaussian2> all_g;
    std::vector<Eigen::Vector2d> all_y;
    std::vector<std::vector<core::Gaussian2>> g(kMotionClasses);
    std::vector<std::vector<Eigen::Vector2d>> y(kMotionClasses);
    for (const auto& p : points) {
      if (use && !use(p)) continue;
      g[p.motion_class].push_back(p.steps[k]);
      y[p.motion_class].push_back(p.truth[k]);
      all_g.push_back(p.steps[k]);
      all_y.push_back(p.truth[k]);
    }
    const auto pooled = fitScaleMixtureWeights(all_g, all_y, o.scales, kCalibrationSigmaFloorM);
    json step = {{"step", k + 1}};
    for (int c = 0; c < kMotionClasses; ++c) {
      const bool own = g[c].size() >= o.min_class_points;
      auto fit =
          own ? fitScaleMixtureWeights(g[c], y[c], o.scales, kCalibrationSigmaFloorM) : pooled;
      if (!own && !g[c].empty()) {
        fit.base_mean_nll = 0.0;
        for (std::size_t i = 0; i < g[c].size(); ++i) {
          fit.base_mean_nll -=
              core::Gaussian2(g[c][i].mean(),
                              floorCovariance(g[c][i].cov(), kCalibrationSigmaFloorM))
                  .logPdf(y[c][i]) /
              static_cast<double>(g[c].size());
        }
      }
      // Weights below 1e-4 are dropped (the planner pays per component); the rest renormalized.
      std::vector<double> w = fit.weights;
      double kept = 0.0;
      for (auto& x : w) kept += (x = x < 1e-4 ? 0.0 : x);
      for (auto& x : w) x /= kept;
      weights[c].push_back(w);
      step[c == 0 ? "moving" : "standing"] = {
          {"points", g[c].size()},        {"own_weights", own},
          {"nll", fit.mean_nll},          {"base_nll", fit.base_mean_nll},
          {"iterations", fit.iterations}, {"converged", fit.converged}};
      if (g[c].empty()) continue;
      nll_base += fit.base_mean_nll * g[c].size();
      nll_fit +=
          (own ? fit.mean_nll : scaleMixtureNll(g[c], y[c], o.scales, fit.weights)) * g[c].size();
    }
    fits.push_back(step);
  }
  return out;
}

/// How the calibration walks run a predictor: no progress bar; online predictors learn each
/// step as soon as its time has passed when the options ask for it.
EvaluationOptions walkOptions(bool reveal_each_step = false) {
  EvaluationOptions eo;
  eo.progress = false;
  eo.reveal_each_step = reveal_each_step;
  return eo;
}

MetricsReport scoreOn(Predictor& p, const Half& h, std::vector<SampleScores>* keep = nullptr,
                      const EvaluationOptions& eo = walkOptions()) {
  auto scores = scoreWindows(p, h.windows, eo);
  MetricsOptions mo;
  mo.bootstrap_replicates = 100;
  auto r = computeMetrics(scores, mo);
  if (keep) *keep = std::move(scores);
  return r;
}

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 100 * v);
  return b;
}

std::string num(double v, const char* f = "%.3f") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// Rounds a score up to 6 significant digits (the file stays small; quantiles stay conservative).
double roundUp(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double e = std::pow(10.0, 5 - std::floor(std::log10(v)));
  return std::ceil(v * e) / e;
}

/// One calibration method's fit (calibrate()): its options, the two halves, the base's scores on
/// the selection half and the horizon; it writes the model, its report and the summary line.
struct MethodFit {
  const CalibrateOptions& o;
  const Half& cal;
  const Half& sel;
  const MetricsReport& base_sel;
  int H;
  CalibrationModel& m;
  json& rep;
  std::ostringstream& summary;
  void gsm();   ///< the scale mixture fitted by EM on the calibration half
  void conf();  ///< split-conformal radii from one window per calibration pedestrian
  void ogsm();  ///< the online scale mixture; prior strength and forgetting by held-out NLL
  void aci();   ///< adaptive conformal inference on the gsm; its step size on the selection half
};

/// `gsm`: the scale mixture fitted by EM on the calibration half, scored on the selection half.
void MethodFit::gsm() {
  m.scales = o.scales;
  const auto fit = fitGsm(cal.points, {}, H, o);
  m.weights = fit.weights;
  const json& fits = fit.fits;
  const double nll_base = fit.nll_base, nll_fit = fit.nll_fit;
  const double n_all = static_cast<double>(cal.points.size() * H);
  rep["fit"] = fits;
  rep["calibration_nll"] = {{"base", nll_base / n_all}, {"gsm", nll_fit / n_all}};
  GsmPredictor gsm(o.base + "_gsm", sel.replay(), m);
  std::vector<SampleScores> sel_scores;
  const auto r = scoreOn(gsm, sel, &sel_scores);
  rep["selection"] = metricsJson(r);
  rep["selection_level_ks"] = levelKs(sel_scores, H);
  GsmPredictor gsm_cal(o.base + "_gsm", cal.replay(), m);
  std::vector<SampleScores> cal_scores;
  scoreOn(gsm_cal, cal, &cal_scores);
  rep["calibration_level_ks"] = levelKs(cal_scores, H);
  const auto ks = rep["selection_level_ks"].get<std::vector<double>>();
  summary << cal.points.size() << " calibration points, " << o.scales.size()
          << " scales; calibration NLL " << num(nll_base / n_all) << " -> " << num(nll_fit / n_all)
          << "; selection half HDR1/HDR3 " << pct(base_sel.hdr1) << "/" << pct(base_sel.hdr3)
          << " -> " << pct(r.hdr1) << "/" << pct(r.hdr3) << " %, NLL " << num(base_sel.nll)
          << " -> " << num(r.nll) << ", level KS max "
          << num(*std::max_element(ks.begin(), ks.end()));
}

/// `conf`: split-conformal radii from one window per calibration pedestrian.
void MethodFit::conf() {
  // One window per pedestrian (a seeded choice among its windows): scores of distinct
  // pedestrians are exchangeable with a new pedestrian's; windows sliding with stride 1 are not.
  std::map<std::pair<std::string, int>, std::vector<std::size_t>> by_ped;
  for (std::size_t i = 0; i < cal.points.size(); ++i) {
    by_ped[{cal.points[i].scene, cal.points[i].agent_id}].push_back(i);
  }
  std::mt19937_64 rng(o.seed);
  m.scores.assign(H, {});
  for (const auto& [key, idx] : by_ped) {
    std::uniform_int_distribution<std::size_t> pick(0, idx.size() - 1);
    const Point& p = cal.points[idx[pick(rng)]];
    for (int k = 0; k < H; ++k) {
      m.scores[k].push_back(roundUp(std::sqrt(p.steps[k].mahalanobisSq(p.truth[k]))));
    }
  }
  for (auto& s : m.scores) std::sort(s.begin(), s.end());
  const std::size_t n = by_ped.size();
  rep["pedestrians"] = n;
  rep["smallest_alpha"] = smallestConformalAlpha(n);
  rep["alpha_requested"] = o.alpha;
  // n scores support alpha >= 1 / (n + 1) only: a smaller request is raised to that, and the
  // file says so (its set is then at the level 1 - 1 / (n + 1), the most the data allow).
  m.alpha = std::max(o.alpha, smallestConformalAlpha(n));
  ConformalPredictor conf(o.base + "_conf", sel.replay(), m, 0);
  json radii = json::array();
  for (int k = 0; k < H; ++k) radii.push_back(conf.radius(k));
  rep["radius"] = radii;
  const auto r = scoreOn(conf, sel);
  rep["selection"] = metricsJson(r);
  // Coverage of the conformal set itself (the ellipse at level 1 - alpha) on the selection
  // half: all windows, and one window per pedestrian.
  double inside = 0.0, count = 0.0;
  for (const auto& p : sel.points) {
    for (int k = 0; k < H; ++k) {
      inside += std::sqrt(p.steps[k].mahalanobisSq(p.truth[k])) <= conf.radius(k);
      count += 1;
    }
  }
  rep["selection_set_coverage"] = inside / count;
  summary << n << " calibration pedestrians (alpha >= " << num(smallestConformalAlpha(n), "%.4f")
          << " supported" << (m.alpha > o.alpha ? ", so the requested alpha was raised to it" : "")
          << "); set coverage at 1 - " << num(m.alpha, "%.4f") << " on the selection half "
          << pct(inside / count) << " %; HDR1/HDR3 " << pct(r.hdr1) << "/" << pct(r.hdr3)
          << " %, NLL " << num(base_sel.nll) << " -> " << num(r.nll);
}

/// One held-out scene of the ogsm selection: its selection windows, and a prior fitted on the
/// calibration points of the other scenes.
struct HeldOutFold {
  std::string scene;
  CalibrationModel prior;
  std::vector<Window> windows;
};

/// Which unit of the val part a fold holds out, from a point's or window's scene (its file stem);
/// "" marks files never held out (always in the fits). Empty: every file is a unit of its own.
using SceneKey = std::function<std::string(const std::string&)>;

/// The test walks a scene none of the gsm weights saw: emulated on the selection half. Per unit
/// S of the selection half (in order of appearance, written to *scenes; `key` groups files into
/// units), the prior is the gsm fitted on the calibration half of the other units, and S's
/// selection windows are walked online. A unit whose calibration half holds no other unit is left
/// out. With `excluded`, that unit is neither held out nor in any fit (the inner folds of a
/// nested fold that holds it out).
std::vector<HeldOutFold> heldOutFolds(const CalibrateOptions& o, const Half& cal, const Half& sel,
                                      int H, const CalibrationModel& gsm_model,
                                      std::vector<std::string>* scenes, const SceneKey& key = {},
                                      const std::string* excluded = nullptr) {
  const auto unit = [&](const std::string& scene) { return key ? key(scene) : scene; };
  const auto isExcluded = [&](const std::string& u) { return excluded && u == *excluded; };
  scenes->clear();
  for (const auto& w : sel.windows) {
    const std::string u = unit(w.scene);
    if (u.empty() || isExcluded(u)) continue;
    if (std::find(scenes->begin(), scenes->end(), u) == scenes->end()) scenes->push_back(u);
  }
  std::vector<HeldOutFold> folds;
  for (const auto& scene : *scenes) {
    const auto other = [&](const Point& p) {
      const std::string u = unit(p.scene);
      return u != scene && !isExcluded(u);
    };
    if (std::none_of(cal.points.begin(), cal.points.end(), other)) continue;
    HeldOutFold f{scene, gsm_model, {}};
    f.prior.weights = fitGsm(cal.points, other, H, o).weights;
    for (const auto& w : sel.windows) {
      if (unit(w.scene) == scene) f.windows.push_back(w);
    }
    folds.push_back(std::move(f));
  }
  if (folds.empty()) throw Error("calibrate ogsm: needs at least two scenes in the val part");
  return folds;
}

/// The online NLL of a predictor walked over every fold (nats per target step), and per fold
/// into *per_scene when given.
double heldOutOnlineNll(const std::vector<HeldOutFold>& folds,
                        const std::function<std::unique_ptr<Predictor>(const HeldOutFold&)>& make,
                        json* per_scene, const EvaluationOptions& eo) {
  double total = 0.0, count = 0.0;
  for (const auto& f : folds) {
    auto p = make(f);
    double s = 0.0, n = 0.0;
    visitPredictions(
        *p, f.windows,
        [&](const Window& w, std::size_t idx, const core::PredictedTrajectory& pred) {
          const auto& y = w.future[idx].p_world;
          for (std::size_t k = 0; k < pred.steps.size() && k < y.size(); ++k) {
            s -= pred.steps[k].logPdf(y[k]);
            n += 1;
          }
        },
        eo);
    if (per_scene) (*per_scene)[f.scene] = n > 0 ? s / n : 0.0;
    total += s;
    count += n;
  }
  return count > 0 ? total / count : 0.0;
}

/// The metrics of a predictor over every fold's windows pooled (100 bootstrap replicates).
MetricsReport heldOutMetrics(
    const std::vector<HeldOutFold>& folds,
    const std::function<std::unique_ptr<Predictor>(const HeldOutFold&)>& make,
    const EvaluationOptions& eo) {
  std::vector<SampleScores> all;
  for (const auto& f : folds) {
    auto p = make(f);
    auto sc = scoreWindows(*p, f.windows, eo);
    all.insert(all.end(), sc.begin(), sc.end());
  }
  return computeMetrics(all, MetricsOptions{100});
}

/// The online scale mixture's prior strength and forgetting of the lowest online NLL over the
/// folds (the first of equals, prior strengths outer, forgettings inner), each fold's prior its
/// gsm; every pair's NLL, overall and per fold, appended to *tried when given.
struct OnlinePair {
  double prior_strength = 0.0, forgetting = 1.0, nll = 0.0;
};
OnlinePair bestOnlinePair(const CalibrateOptions& o, const std::vector<HeldOutFold>& folds,
                          const Half& sel, const CalibrationModel& model, const std::string& name,
                          bool incremental, json* tried) {
  OnlinePair best;
  best.nll = std::numeric_limits<double>::infinity();
  for (double lambda : o.prior_strengths) {
    for (double rho : o.forgettings) {
      CalibrationModel trial = model;
      trial.prior_strength = lambda;
      trial.forgetting = rho;
      json per_scene = json::object();
      const double nll = heldOutOnlineNll(
          folds,
          [&](const HeldOutFold& f) -> std::unique_ptr<Predictor> {
            return std::make_unique<OgsmPredictor>(
                name, std::make_unique<GsmPredictor>(o.base + "_gsm", sel.replay(), f.prior), trial,
                incremental);
          },
          tried ? &per_scene : nullptr, walkOptions(o.reveal_each_step));
      if (tried) {
        tried->push_back({{"prior_strength", lambda},
                          {"forgetting", rho},
                          {"online_nll", nll},
                          {"online_nll_per_scene", per_scene}});
      }
      if (nll < best.nll - 1e-9) best = {lambda, rho, nll};
    }
  }
  return best;
}

/// `ogsm`: the online scale mixture; its prior strength and forgetting chosen by the online NLL
/// over held-out scenes of the selection half (each with a prior fitted without it).
void MethodFit::ogsm() {
  const auto gsm_model = loadCalibrationModel(
      calibrationModelPath(o.models_dir, o.base, "gsm", o.model_set), "gsm", o.base, o.model_set);
  std::vector<std::string> scenes;
  const SceneKey key = o.held_out == "scene" ? SceneKey{benchmarkSceneOf} : SceneKey{};
  const std::vector<HeldOutFold> folds = heldOutFolds(o, cal, sel, H, gsm_model, &scenes, key);
  const auto gsmOf = [&](const HeldOutFold& f) {
    return std::make_unique<GsmPredictor>(o.base + "_gsm", sel.replay(), f.prior);
  };
  json static_scenes = json::object();
  const double static_nll = heldOutOnlineNll(
      folds, [&](const HeldOutFold& f) -> std::unique_ptr<Predictor> { return gsmOf(f); },
      &static_scenes, walkOptions());
  json tried = json::array();
  const OnlinePair best = bestOnlinePair(o, folds, sel, m, o.base + "_ogsm", false, &tried);
  const double best_nll = best.nll;
  m.prior_strength = best.prior_strength;
  m.forgetting = best.forgetting;
  rep["held_out_scenes"] = scenes;
  rep["held_out_unit"] = o.held_out;
  rep["candidates"] = tried;
  rep["held_out_gsm_nll"] = {{"nll", static_nll}, {"per_scene", static_scenes}};
  rep["held_out_ogsm_nll"] = best_nll;
  // The chosen pair under the held-out protocol: coverage of the static and the online law.
  const auto walk = walkOptions(o.reveal_each_step);
  const auto ho_gsm = heldOutMetrics(
      folds, [&](const HeldOutFold& f) -> std::unique_ptr<Predictor> { return gsmOf(f); }, walk);
  const auto ho_ogsm = heldOutMetrics(
      folds,
      [&](const HeldOutFold& f) -> std::unique_ptr<Predictor> {
        return std::make_unique<OgsmPredictor>(o.base + "_ogsm", gsmOf(f), m);
      },
      walk);
  rep["held_out_gsm"] = metricsJson(ho_gsm);
  rep["held_out_ogsm"] = metricsJson(ho_ogsm);
  // The deployed predictor (prior: the gsm of every calibration point) on the selection half.
  OgsmPredictor deployed(o.base + "_ogsm",
                         std::make_unique<GsmPredictor>(o.base + "_gsm", sel.replay(), gsm_model),
                         m);
  const auto r = scoreOn(deployed, sel, nullptr, walk);
  rep["selection"] = metricsJson(r);
  rep["reveal_each_step"] = o.reveal_each_step;
  rep["gsm_command"] = gsm_model.command;
  summary << "prior strength " << m.prior_strength << ", forgetting " << m.forgetting << " of "
          << tried.size() << " pairs; held-out scenes (" << folds.size() << ") online NLL gsm "
          << num(static_nll) << " -> ogsm " << num(best_nll) << ", HDR1/HDR3 " << pct(ho_gsm.hdr1)
          << "/" << pct(ho_gsm.hdr3) << " -> " << pct(ho_ogsm.hdr1) << "/" << pct(ho_ogsm.hdr3)
          << " %; selection HDR1/HDR3 " << pct(r.hdr1) << "/" << pct(r.hdr3) << " %, NLL "
          << num(base_sel.nll) << " -> " << num(r.nll);
}

/// `aci`: adaptive conformal inference on the gsm; its step size chosen on the selection half.
void MethodFit::aci() {
  const auto gsm_model = loadCalibrationModel(
      calibrationModelPath(o.models_dir, o.base, "gsm", o.model_set), "gsm", o.base, o.model_set);
  // The step size: among those whose online HDR_{1 - alpha} coverage on the selection half
  // is within 0.5 point of 1 - alpha (the level ACI adapts), the lowest online NLL; if none
  // is, the one closest to the level.
  m.gamma = o.gammas.front();
  json tried = json::array();
  double best_nll = std::numeric_limits<double>::infinity(), best_gap = best_nll;
  bool best_within = false;
  MetricsReport best_r;
  for (double gamma : o.gammas) {
    CalibrationModel trial = m;
    trial.gamma = gamma;
    auto gsm = std::make_unique<GsmPredictor>(o.base + "_gsm", sel.replay(), gsm_model);
    AciPredictor aci(o.base + "_aci", std::move(gsm), trial, 0);
    EvaluationOptions eo;
    eo.progress = false;
    const auto scores = scoreWindows(aci, sel.windows, eo);
    MetricsOptions mo;
    mo.bootstrap_replicates = 100;
    mo.coverage_levels = {1.0 - o.alpha};
    const double level_cov = computeMetrics(scores, mo).coverage.front();
    const auto r = computeMetrics(scores, MetricsOptions{100});
    const double gap = std::abs(level_cov - (1.0 - o.alpha));
    const bool within = gap <= 0.005;
    tried.push_back(
        {{"gamma", gamma}, {"level_coverage", 100 * level_cov}, {"selection", metricsJson(r)}});
    const bool better = within ? (!best_within || r.nll < best_nll - 1e-9)
                               : (!best_within && gap < best_gap - 1e-12);
    if (better) {
      best_within = within;
      best_nll = r.nll;
      best_gap = gap;
      best_r = r;
      m.gamma = gamma;
    }
  }
  rep["gammas"] = tried;
  rep["selection"] = metricsJson(best_r);
  rep["gsm_command"] = gsm_model.command;
  summary << "gamma " << m.gamma << " of " << o.gammas.size()
          << (best_within ? " (lowest online NLL with the adapted level within 0.5 point)"
                          : " (closest to the adapted level)")
          << "; selection HDR1/HDR3 " << pct(best_r.hdr1) << "/" << pct(best_r.hdr3) << " %, NLL "
          << num(base_sel.nll) << " -> " << num(best_r.nll);
}

}  // namespace

}  // namespace detail

std::vector<NestedSelectionFold> nestedSelectionFolds(const NestedSelectionOptions& o) {
  using namespace detail;
  if (!isSplitName(o.split)) throw Error("nested selection: unknown split '" + o.split + "'");
  const std::string& b = o.base;
  for (const auto& name : o.predictors) {
    if (name != b && name != b + "_gsm" && name != b + "_ogsm" && name != b + "_igsm") {
      throw Error("nested selection: '" + name + "' is not " + b + ", " + b + "_gsm, " + b +
                  "_ogsm or " + b + "_igsm (the methods refitted per held-out scene so far)");
    }
  }
  auto& registry = PredictorRegistry::instance();
  PredictorConfig config;
  config.models_dir = o.models_dir;
  config.model_set = o.split;
  const auto base = registry.create(b, config);
  if (isOracle(*base) || isOnline(*base)) {
    throw Error("nested selection: base '" + b + "' is an oracle or online");
  }
  // The val part only: both halves of the split's val files (never its test part).
  const Half cal =
      runBase(*base, valHalfWindows(o.data_root, o.split, ValHalf::kCalibration, o.fit.val_seed),
              b + " " + o.split + " calibration half", o.progress);
  const Half sel =
      runBase(*base, valHalfWindows(o.data_root, o.split, ValHalf::kSelection, o.fit.val_seed),
              b + " " + o.split + " selection half", o.progress);
  if (cal.points.empty() || sel.points.empty())
    throw Error("nested selection: a val half is empty");
  const int H = static_cast<int>(cal.points.front().steps.size());
  // The gsm file gives the format (dt, horizon, scales); its weights are replaced per fold.
  const auto gsm_model = loadCalibrationModel(calibrationModelPath(o.models_dir, b, "gsm", o.split),
                                              "gsm", b, o.split);
  const bool online = std::any_of(o.predictors.begin(), o.predictors.end(), [&](const auto& n) {
    return n == b + "_ogsm" || n == b + "_igsm";
  });
  const CalibrationModel ogsm_model =
      online ? loadCalibrationModel(calibrationModelPath(o.models_dir, b, "ogsm", o.split), "ogsm",
                                    b, o.split)
             : CalibrationModel{};
  CalibrateOptions fit = o.fit;
  fit.scales = gsm_model.scales;
  fit.base = b;
  const SceneKey key = o.by_file ? SceneKey{} : SceneKey{benchmarkSceneOf};
  std::vector<std::string> scenes;
  const std::vector<HeldOutFold> held = heldOutFolds(fit, cal, sel, H, gsm_model, &scenes, key);
  std::vector<NestedSelectionFold> out;
  for (const auto& f : held) {
    NestedSelectionFold fold{f.scene, f.windows, {}, {}};
    // The online rows' prior strength and forgetting chosen inside the fold: over the inner
    // folds of the other units (each prior fitted without X and without its own unit).
    std::vector<HeldOutFold> inner;
    if (online && o.online_params_per_fold) {
      std::vector<std::string> inner_scenes;
      inner = heldOutFolds(fit, cal, sel, H, gsm_model, &inner_scenes, key, &f.scene);
    }
    for (const auto& name : o.predictors) {
      auto gsm = std::make_unique<GsmPredictor>(b + "_gsm", sel.replay(), f.prior);
      if (name == b) {
        fold.predictors.push_back(sel.replay());
        fold.online_params.emplace_back();
      } else if (name == b + "_gsm") {
        fold.predictors.push_back(std::move(gsm));
        fold.online_params.emplace_back();
      } else {
        const bool incremental = name == b + "_igsm";
        CalibrationModel model = ogsm_model;
        if (!inner.empty()) {
          const OnlinePair p =
              bestOnlinePair(fit, inner, sel, ogsm_model, name, incremental, nullptr);
          model.prior_strength = p.prior_strength;
          model.forgetting = p.forgetting;
        }
        fold.online_params.push_back({model.prior_strength, model.forgetting});
        fold.predictors.push_back(
            std::make_unique<OgsmPredictor>(name, std::move(gsm), model, incremental));
      }
    }
    out.push_back(std::move(fold));
  }
  return out;
}

CalibrateReport calibrate(const CalibrateOptions& o) {
  using namespace detail;
  if (auto p = o.validate(); !p.empty()) throw Error("calibrate: " + p);
  const auto start = std::chrono::steady_clock::now();
  auto& registry = PredictorRegistry::instance();
  PredictorConfig config;
  config.models_dir = o.models_dir;
  config.model_set = o.model_set;
  const auto base = registry.create(o.base, config);
  if (isOracle(*base)) throw Error("calibrate: base '" + o.base + "' is an oracle");
  if (isOnline(*base)) throw Error("calibrate: base '" + o.base + "' adapts online");
  Half cal =
      runBase(*base, valHalfWindows(o.data_root, o.model_set, ValHalf::kCalibration, o.val_seed),
              o.base + " " + o.model_set + " calibration half", o.progress);
  Half sel =
      runBase(*base, valHalfWindows(o.data_root, o.model_set, ValHalf::kSelection, o.val_seed),
              o.base + " " + o.model_set + " selection half", o.progress);
  if (cal.points.empty() || sel.points.empty()) throw Error("calibrate: a val half is empty");
  const int H = static_cast<int>(cal.points.front().steps.size());

  CalibrationModel m;
  m.method = o.method;
  m.base = o.base;
  m.model_set = o.model_set;
  m.dt_s = cal.windows.front().observation.dt_s;
  m.horizon_steps = H;
  m.val_seed = o.val_seed;
  m.command = o.command;
  m.alpha = o.alpha;
  json& rep = m.report;
  rep["calibration_half"] = {{"windows", cal.windows.size()}, {"points", cal.points.size()}};
  rep["selection_half"] = {{"windows", sel.windows.size()}, {"points", sel.points.size()}};
  std::ostringstream summary;
  summary << o.base << "_" << o.method << " " << o.model_set << ": ";

  auto sel_base = sel.replay();
  auto base_sel = scoreOn(*sel_base, sel);
  rep["selection_base"] = metricsJson(base_sel);

  MethodFit fit{o, cal, sel, base_sel, H, m, m.report, summary};
  if (o.method == "gsm")
    fit.gsm();
  else if (o.method == "conf")
    fit.conf();
  else if (o.method == "ogsm")
    fit.ogsm();
  else  // aci
    fit.aci();
  const std::string path = calibrationModelPath(o.models_dir, o.base, o.method, o.model_set);
  saveCalibrationModel(m, path);
  CalibrateReport out;
  out.model_path = path;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary << "; " << num(out.seconds, "%.0f") << " s";
  out.summary = summary.str();
  return out;
}

}  // namespace covnav::prediction
