// covnav.predictors, covnav.Predictor, covnav.Prediction, covnav.read_tracks.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "arrays.h"
#include "bindings.h"
#include "covnav/core/error.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/resampling.h"
#include "covnav/prediction/synthetic_walkers.h"

namespace covnav::python {

namespace {

/// An agent id from a float or integer: integral and within int.
int agentId(double id, const std::string& what) {
  if (!(std::floor(id) == id) || std::abs(id) > std::numeric_limits<int>::max()) {
    std::ostringstream os;
    os << what << ": agent id " << id << " is not an integer";
    throw py::value_error(os.str());
  }
  return static_cast<int>(id);
}

/// Appends rows (t, x, y) to a track in time order.
core::AgentTrack trackOf(int id, std::vector<Eigen::Vector3d> rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a[0] < b[0]; });
  core::AgentTrack track;
  track.id = id;
  for (const auto& r : rows) {
    if (!track.empty() && !(r[0] > track.t_s.back())) {
      std::ostringstream os;
      os.precision(17);
      os << "tracks: agent " << id << " has two samples at t = " << r[0]
         << " s; give each agent one sample per time";
      throw py::value_error(os.str());
    }
    track.append(r[0], {r[1], r[2]});
  }
  return track;
}

/// The largest K over the steps: the padded component count of the arrays.
std::size_t componentCount(const core::PredictedTrajectory& p) {
  std::size_t k = 0;
  for (const auto& step : p.steps) k = std::max(k, step.size());
  return k;
}

/// An array over (component k, step t) of the padded mixtures, `tail` more axes per entry:
/// fill(component, entry) writes a component's values, a missing component gets `pad`.
template <typename Fill>
py::array componentArray(const core::PredictedTrajectory& p, const std::vector<py::ssize_t>& tail,
                         double pad, Fill fill) {
  const auto K = static_cast<py::ssize_t>(componentCount(p));
  const auto T = static_cast<py::ssize_t>(p.steps.size());
  std::vector<py::ssize_t> shape = {K, T};
  shape.insert(shape.end(), tail.begin(), tail.end());
  py::ssize_t per_entry = 1;
  for (py::ssize_t n : tail) per_entry *= n;
  DoubleArray a = newArray(shape);
  for (py::ssize_t k = 0; k < K; ++k) {
    for (py::ssize_t t = 0; t < T; ++t) {
      double* entry = a.mutable_data() + (k * T + t) * per_entry;
      const auto& c = p.steps[t].components();
      if (k < static_cast<py::ssize_t>(c.size())) {
        fill(c[k], entry);
      } else {
        std::fill(entry, entry + per_entry, pad);
      }
    }
  }
  return a;
}

using Component = core::GaussianMixture2::Component;

py::array weightsOf(const core::PredictedTrajectory& p) {
  return componentArray(p, {}, 0.0, [](const Component& c, double* e) { e[0] = c.weight; });
}

py::array meansOf(const core::PredictedTrajectory& p) {
  return componentArray(p, {2}, std::numeric_limits<double>::quiet_NaN(),
                        [](const Component& c, double* e) {
                          e[0] = c.gaussian.mean().x();
                          e[1] = c.gaussian.mean().y();
                        });
}

py::array covariancesOf(const core::PredictedTrajectory& p) {
  return componentArray(p, {2, 2}, std::numeric_limits<double>::quiet_NaN(),
                        [](const Component& c, double* e) {
                          const Eigen::Matrix2d& s = c.gaussian.cov();
                          e[0] = s(0, 0);
                          e[1] = s(0, 1);
                          e[2] = s(1, 0);
                          e[3] = s(1, 1);
                        });
}

py::array timesOf(const core::PredictedTrajectory& p) {
  const auto T = static_cast<py::ssize_t>(p.steps.size());
  DoubleArray a = newArray({T});
  for (py::ssize_t t = 0; t < T; ++t) a.mutable_data()[t] = p.timeOf(static_cast<std::size_t>(t));
  return a;
}

/// covnav.Prediction(agent_id, t0_s, dt_s, weights, means, covariances): the arrays' layout of
/// the attributes; means (T, 2) and covariances (T, 2, 2) with weights None give one Gaussian per
/// step. Components of weight 0 are left out (the padding of the attributes).
core::PredictedTrajectory makePrediction(int agent_id, double t0_s, double dt_s,
                                         const py::object& weights, const py::object& means,
                                         const py::object& covariances) {
  t0_s = toFiniteNumber(py::float_(t0_s), "t0_s");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw py::value_error("dt_s: expected a finite step > 0 s, got " + std::to_string(dt_s));
  }
  DoubleArray mu = toDoubleArray(means, "means");
  const bool gaussian = mu.ndim() == 2;
  const py::ssize_t T = gaussian ? mu.shape(0) : (mu.ndim() == 3 ? mu.shape(1) : -1);
  const py::ssize_t K = gaussian ? 1 : (mu.ndim() == 3 ? mu.shape(0) : -1);
  if (T < 1 || K < 1) {
    throw py::value_error("means: expected shape (K, T, 2) or (T, 2) with K, T >= 1");
  }
  requireShape(mu, gaussian ? std::vector<py::ssize_t>{T, 2} : std::vector<py::ssize_t>{K, T, 2},
               "means", gaussian ? "(T, 2)" : "(K, T, 2)");
  DoubleArray cov = toDoubleArray(covariances, "covariances");
  requireShape(cov,
               gaussian ? std::vector<py::ssize_t>{T, 2, 2} : std::vector<py::ssize_t>{K, T, 2, 2},
               "covariances", gaussian ? "(T, 2, 2), T as in means" : "(K, T, 2, 2), as means");
  const bool have_weights = !weights.is_none();
  DoubleArray w;
  if (!have_weights) {
    if (!gaussian) throw py::value_error("weights: needed with means of shape (K, T, 2)");
  } else {
    w = finiteArray(weights, {K, T}, "weights", "(K, T), as means");
  }
  core::PredictedTrajectory p;
  p.agent_id = agent_id;
  p.t0_s = t0_s;
  p.dt_s = dt_s;
  const double* m = mu.data();
  const double* s = cov.data();
  for (py::ssize_t t = 0; t < T; ++t) {
    std::vector<core::GaussianMixture2::Component> components;
    for (py::ssize_t k = 0; k < K; ++k) {
      const double weight = have_weights ? w.data()[k * T + t] : 1.0;
      if (weight < 0.0) {
        throw py::value_error("weights: component " + std::to_string(k) + " at step " +
                              std::to_string(t) + " is negative");
      }
      if (weight == 0.0) continue;
      const double* mk = m + (k * T + t) * 2;
      const double* sk = s + (k * T + t) * 4;
      Eigen::Matrix2d sigma;
      sigma << sk[0], sk[1], sk[2], sk[3];
      components.push_back({weight, core::Gaussian2({mk[0], mk[1]}, sigma)});
    }
    if (components.empty()) {
      throw py::value_error("weights: step " + std::to_string(t) +
                            " has no component of weight > 0");
    }
    p.steps.emplace_back(std::move(components));
  }
  return p;
}

/// Tracks as (agent id, t_s, x_m, y_m) rows, agent after agent.
py::array trackRows(const std::vector<core::AgentTrack>& tracks) {
  py::ssize_t rows = 0;
  for (const auto& a : tracks) rows += static_cast<py::ssize_t>(a.size());
  DoubleArray out = newArray({rows, 4});
  double* o = out.mutable_data();
  for (const auto& a : tracks) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      *o++ = a.id;
      *o++ = a.t_s[i];
      *o++ = a.p_world[i].x();
      *o++ = a.p_world[i].y();
    }
  }
  return out;
}

py::array readTracks(const std::string& path, long long frame_step, double frame_dt) {
  prediction::DatasetFormat format;
  format.frame_step = frame_step;
  format.dt_s = frame_dt;
  if (const std::string problem = format.validate(); !problem.empty()) {
    throw py::value_error(problem);
  }
  return trackRows(prediction::readTrajectoryFile(path, format, 1).scene.agents);
}

prediction::SyntheticWalkersOptions walkersOptions(int agents, std::uint64_t seed, double area_m) {
  prediction::SyntheticWalkersOptions options;
  options.agents = agents;
  options.seed = seed;
  options.area_m = area_m;
  return options;
}

}  // namespace

std::vector<core::AgentTrack> toTracks(const py::handle& tracks) {
  std::vector<core::AgentTrack> out;
  if (py::isinstance<py::dict>(tracks)) {
    for (const auto& item : tracks.cast<py::dict>()) {
      const std::string what = "tracks[" + std::string(py::repr(item.first)) + "]";
      // Python and NumPy integers (anything with __index__), not bools or floats.
      if (!PyIndex_Check(item.first.ptr()) || PyBool_Check(item.first.ptr())) {
        throw py::value_error(what + ": agent ids (the keys) must be integers");
      }
      const auto key = py::reinterpret_steal<py::int_>(PyNumber_Index(item.first.ptr()));
      if (!key) throw py::error_already_set();
      const int id = agentId(static_cast<double>(key.cast<long long>()), what);
      const DoubleArray a = finiteArray(item.second, {-1, 3}, what, "(n, 3): t_s, x_m, y_m rows");
      if (a.shape(0) == 0) throw py::value_error(what + ": the track has no sample");
      std::vector<Eigen::Vector3d> rows(static_cast<std::size_t>(a.shape(0)));
      for (py::ssize_t r = 0; r < a.shape(0); ++r) rows[r] = {a.at(r, 0), a.at(r, 1), a.at(r, 2)};
      out.push_back(trackOf(id, std::move(rows)));
    }
    return out;
  }
  const DoubleArray a =
      finiteArray(tracks, {-1, 4}, "tracks", "(N, 4): agent id, t_s, x_m, y_m rows");
  // Agents in the order of their first row.
  std::vector<int> order;
  std::map<int, std::vector<Eigen::Vector3d>> rows;
  for (py::ssize_t r = 0; r < a.shape(0); ++r) {
    const int id = agentId(a.at(r, 0), "tracks row " + std::to_string(r));
    auto [it, inserted] = rows.try_emplace(id);
    if (inserted) order.push_back(id);
    it->second.push_back({a.at(r, 1), a.at(r, 2), a.at(r, 3)});
  }
  for (int id : order) out.push_back(trackOf(id, std::move(rows[id])));
  return out;
}

py::dict predictionsDict(std::vector<core::PredictedTrajectory> predictions) {
  py::dict d;
  for (auto& p : predictions) {
    const int id = p.agent_id;
    d[py::int_(id)] = py::cast(std::move(p));
  }
  return d;
}

std::vector<core::PredictedTrajectory> toPredictions(const py::handle& predictions) {
  if (predictions.is_none()) return {};
  py::iterable values;
  if (py::isinstance<py::dict>(predictions)) {
    values = predictions.attr("values")();
  } else if (py::isinstance<py::iterable>(predictions)) {
    values = predictions.cast<py::iterable>();
  } else {
    throw py::value_error("predictions: expected a dict {agent id: Prediction} or a list of them");
  }
  std::vector<core::PredictedTrajectory> out;
  for (const auto& v : values) {
    if (!py::isinstance<core::PredictedTrajectory>(v)) {
      throw py::value_error("predictions: expected covnav.Prediction values, got " +
                            std::string(py::str(py::type::of(v).attr("__name__"))));
    }
    out.push_back(v.cast<const core::PredictedTrajectory&>());
  }
  return out;
}

namespace {

/// covnav.predictors, models_dir and data_root: the registry and the folders.
void bindRegistryAndFolders(py::module_& m) {
  m.def(
      "predictors", [] { return prediction::PredictorRegistry::instance().names(); },
      "The registered predictor names (docs/predictors.md).");
  m.def(
      "models_dir", [] { return prediction::resolveModelsDir(""); },
      "The folder Predictor reads model files from by default ($COVNAV_MODELS, the installed "
      "share/covnav/models, or the source tree's models/).");
  m.def(
      "data_root",
      [](const std::string& value) -> py::object {
        const std::string root = prediction::findDataRoot(value);
        return root.empty() ? py::object(py::none()) : py::object(py::str(root));
      },
      py::arg("value") = "",
      "The ETH/UCY data folder (value, else $COVNAV_DATA, else ../shared/data/eth_ucy beside the "
      "source tree), or None when there is none.");
}

/// covnav.read_tracks, synthetic_walkers and synthetic_recording: tracks as (N, 4) rows.
void bindTrackSources(py::module_& m) {
  m.def("read_tracks", &readTracks, py::arg("path"), py::arg("frame_step") = 10,
        py::arg("frame_dt") = 0.4,
        "Reads a `frame id x y` file (the ETH/UCY format; time = frame / frame_step * frame_dt) "
        "into an (N, 4) float64 array of (agent id, t_s, x_m, y_m) rows, as `covnav predict` "
        "reads it.");
  m.def(
      "synthetic_walkers",
      [](int agents, std::uint64_t seed, double area_m, double t0_s) {
        return trackRows(
            prediction::syntheticObservation(walkersOptions(agents, seed, area_m), t0_s).agents);
      },
      py::kw_only(), py::arg("agents") = 10, py::arg("seed") = 1, py::arg("area_m") = 15.0,
      py::arg("t0_s") = 100.0,
      "The seeded synthetic crowd of `covnav bench predict` (prediction::syntheticObservation): "
      "every walker's 8 samples at 0.4 s up to t0_s in an area_m square, as (N, 4) rows of "
      "(agent id, t_s, x_m, y_m).");
  m.def(
      "synthetic_recording",
      [](int agents, std::uint64_t seed, double area_m, int frames) {
        return trackRows(
            prediction::syntheticRecording(walkersOptions(agents, seed, area_m), frames)
                .scene.agents);
      },
      py::kw_only(), py::arg("agents") = 10, py::arg("seed") = 1, py::arg("area_m") = 15.0,
      py::arg("frames") = 40,
      "The same walkers recorded over `frames` frames of 0.4 s from t = 0 "
      "(prediction::syntheticRecording; some enter late and leave early), as (N, 4) rows of "
      "(agent id, t_s, x_m, y_m): a crowd to drive through.");
}

/// covnav.Prediction: one agent's predicted mixtures, arrays as copies.
void bindPredictionClass(py::module_& m) {
  py::class_<core::PredictedTrajectory>(
      m, "Prediction",
      "One agent's predicted future: step k is the Gaussian mixture of its position at "
      "times[k] = t0_s + (k + 1) dt_s. Arrays are float64 copies: weights (K, T), means (K, T, 2) "
      "in m, covariances (K, T, 2, 2) in m^2, world frame; K is the largest component count of "
      "a step, and a step with fewer components is padded with weight 0 and NaN.")
      .def(py::init(&makePrediction), py::arg("agent_id"), py::arg("t0_s"), py::arg("dt_s"),
           py::arg("weights"), py::arg("means"), py::arg("covariances"))
      .def_readonly("agent_id", &core::PredictedTrajectory::agent_id)
      .def_readonly("t0_s", &core::PredictedTrajectory::t0_s)
      .def_readonly("dt_s", &core::PredictedTrajectory::dt_s)
      .def_property_readonly("horizon", &core::PredictedTrajectory::horizon)
      .def_property_readonly("times", &timesOf)
      .def_property_readonly("weights", &weightsOf)
      .def_property_readonly("means", &meansOf)
      .def_property_readonly("covariances", &covariancesOf)
      .def("__repr__", [](const core::PredictedTrajectory& p) {
        std::ostringstream os;
        os << "Prediction(agent_id=" << p.agent_id << ", t0_s=" << p.t0_s << ", dt_s=" << p.dt_s
           << ", steps=" << p.steps.size() << ", components=" << componentCount(p) << ")";
        return os.str();
      });
}

/// covnav.Predictor: a registered predictor; predict() releases the GIL.
void bindPredictorClass(py::module_& m) {
  py::class_<PyPredictor>(m, "Predictor",
                          "A registered predictor built from model files (docs/predictors.md).")
      .def(py::init([](const std::string& name, const py::object& models,
                       const std::string& model_set, unsigned seed, int samples, double alpha,
                       const std::string& network_backend) {
             prediction::PredictorOptions options;
             options.seed = seed;
             options.samples = samples;
             options.alpha = alpha;
             options.network_backend = network_backend;
             const std::string dir = models.is_none() ? "" : py::str(models).cast<std::string>();
             return PyPredictor{prediction::makePredictor(name, dir, model_set, options)};
           }),
           py::arg("name"), py::arg("models") = py::none(), py::arg("model_set") = "all5",
           py::kw_only(), py::arg("seed") = 0u, py::arg("samples") = 0, py::arg("alpha") = 0.0,
           py::arg("network_backend") = "")
      .def_property_readonly("name", [](const PyPredictor& p) { return p.predictor->name(); })
      .def_property_readonly(
          "online",
          [](const PyPredictor& p) {
            return dynamic_cast<const prediction::OnlinePredictor*>(p.predictor.get()) != nullptr;
          })
      .def(
          "predict",
          [](const PyPredictor& self, const py::object& tracks, const py::object& t0) {
            const std::vector<core::AgentTrack> agents = toTracks(tracks);
            double t0_s = -std::numeric_limits<double>::infinity();
            if (t0.is_none()) {
              for (const auto& a : agents) t0_s = std::max(t0_s, a.t_s.back());
              if (agents.empty()) return py::dict();
            } else {
              t0_s = toFiniteNumber(t0, "t0");
            }
            std::vector<core::PredictedTrajectory> predictions;
            {
              py::gil_scoped_release release;
              const prediction::Observation obs = prediction::resampleObservation(agents, t0_s);
              if (!obs.agents.empty()) predictions = self.predictor->predict(obs);
            }
            return predictionsDict(std::move(predictions));
          },
          py::arg("tracks"), py::arg("t0") = py::none(),
          "Predicts every agent seen in the 2.8 s up to t0 (default: the latest sample), the "
          "tracks resampled onto the 0.4 s grid as `covnav predict` does. tracks: an (N, 4) array "
          "of (agent id, t_s, x_m, y_m) rows or a dict {agent id: (n, 3) array of (t_s, x_m, "
          "y_m)}. "
          "Returns {agent id: Prediction} (12 steps of 0.4 s); empty when nobody is observed. "
          "The GIL is released while the predictor runs.");
}

}  // namespace

void bindPrediction(py::module_& m) {
  bindRegistryAndFolders(m);
  bindTrackSources(m);
  bindPredictionClass(m);
  bindPredictorClass(m);
}

}  // namespace covnav::python
