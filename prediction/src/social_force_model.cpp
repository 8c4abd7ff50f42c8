#include "covnav/prediction/social_force_model.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"

namespace covnav::prediction {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormatName = "covnav-sfm";

std::string retrainHint(const std::string& split, const std::string& goals) {
  return "regenerate it with `covnav train sfm --split " + (split.empty() ? "SPLIT" : split) +
         " --goals " + (goals.empty() ? "gt|cv|transformer" : goals) + "`";
}

json paramsJson(const SocialForceParams& p) {
  return {{"relaxation_time_s", p.relaxation_time_s},
          {"repulsion_mps2", p.repulsion_mps2},
          {"repulsion_range_m", p.repulsion_range_m},
          {"anisotropy", p.anisotropy},
          {"agent_radius_m", p.agent_radius_m},
          {"obstacle_repulsion_mps2", p.obstacle_repulsion_mps2},
          {"obstacle_range_m", p.obstacle_range_m},
          {"max_speed_factor", p.max_speed_factor},
          {"substeps", p.substeps},
          {"standing_speed_mps", p.standing_speed_mps},
          {"goal_softening_m", p.goal_softening_m},
          {"cutoff_ranges", p.cutoff_ranges}};
}

json growthJson(const GrowthParams& g) {
  return {{"obs_noise_long_m", g.obs_noise_long_m},
          {"obs_noise_lat_m", g.obs_noise_lat_m},
          {"vel_noise_long_mps", g.vel_noise_long_mps},
          {"vel_noise_lat_mps", g.vel_noise_lat_mps},
          {"vel_noise_per_speed_long", g.vel_noise_per_speed_long},
          {"vel_noise_per_speed_lat", g.vel_noise_per_speed_lat},
          {"accel_psd_long", g.accel_psd_long},
          {"accel_psd_lat", g.accel_psd_lat}};
}

/// Reads a required field, naming the file and the key on a missing or mistyped value.
template <typename V>
V field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) {
    throw Error(where + ": missing field '" + key + "'");
  }
  try {
    return j.at(key).get<V>();
  } catch (const json::exception&) {
    throw Error(where + ": field '" + key + "' has the wrong type (" +
                std::string(j.at(key).type_name()) + ")");
  }
}

}  // namespace

std::string SocialForceModel::validate() const {
  if (goals.empty()) return "goals is empty";
  if (split.empty()) return "split is empty";
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return "dt_s must be > 0";
  if (obs_len < 1 || pred_len < 1) return "obs_len and pred_len must be >= 1";
  if (const std::string p = params.validate(); !p.empty()) return "params: " + p;
  if (const std::string p = growth.validate(); !p.empty()) return "growth: " + p;
  if (const std::string p = fp_noise.validate(); !p.empty()) return "fp_noise: " + p;
  if (fp_noise.accel_psd_long != 0.0 || fp_noise.accel_psd_lat != 0.0) {
    return "fp_noise: plain FP has no process noise (accel_psd_long/lat must be 0)";
  }
  if (const std::string p = fp_q_noise.validate(); !p.empty()) return "fp_q_noise: " + p;
  return {};
}

std::string socialForceModelPath(const std::string& models_dir, const std::string& goals,
                                 const std::string& split) {
  return (fs::path(models_dir) / ("sfm_" + goals + "_" + split + ".json")).string();
}

void saveSocialForceModel(const SocialForceModel& m, const std::string& path) {
  if (const std::string p = m.validate(); !p.empty()) {
    throw Error(path + ": refusing to save an invalid model: " + p);
  }
  json j;
  j["format"] = kFormatName;
  j["format_version"] = SocialForceModel::kFormatVersion;
  j["model"] = "sfm";
  j["goals"] = m.goals;
  j["split"] = m.split;
  j["dt_s"] = m.dt_s;
  j["obs_len"] = m.obs_len;
  j["pred_len"] = m.pred_len;
  j["training_command"] = m.training_command;
  j["params"] = paramsJson(m.params);
  j["growth"] = growthJson(m.growth);
  auto noise_json = [](const FpNoise& n) {
    return json{{"obs_noise_m", n.obs_noise_m},
                {"accel_psd_long", n.accel_psd_long},
                {"accel_psd_lat", n.accel_psd_lat}};
  };
  j["fp_noise"] = noise_json(m.fp_noise);
  j["fp_q_noise"] = noise_json(m.fp_q_noise);
  const auto& f = m.fit;
  j["fit_report"] = {{"windows_available", f.windows_available},
                     {"windows_used", f.windows_used},
                     {"targets", f.targets},
                     {"initial_cost", f.initial_cost},
                     {"final_cost", f.final_cost},
                     {"ade_initial_m", f.ade_initial_m},
                     {"fde_initial_m", f.fde_initial_m},
                     {"ade_fitted_m", f.ade_fitted_m},
                     {"fde_fitted_m", f.fde_fitted_m},
                     {"start_costs", f.start_costs},
                     {"best_start", f.best_start},
                     {"iterations", f.iterations},
                     {"converged", f.converged},
                     {"seconds", f.seconds},
                     {"summary", f.summary}};
  j["growth_fit_report"] = {{"samples", m.growth_fit.samples},
                            {"mean_nll", m.growth_fit.mean_nll},
                            {"iterations", m.growth_fit.iterations},
                            {"converged", m.growth_fit.converged},
                            {"summary", m.growth_fit.summary}};
  j["fp_noise_fit_report"] = {{"windows_used", m.fp_fit.windows_used},
                              {"targets", m.fp_fit.targets},
                              {"mean_nll_q", m.fp_fit.mean_nll_q},
                              {"mean_nll_plain", m.fp_fit.mean_nll_plain},
                              {"plain_ml_obs_noise_m", m.fp_fit.plain_ml_obs_noise_m},
                              {"mean_nll_plain_ml", m.fp_fit.mean_nll_plain_ml},
                              {"iterations", m.fp_fit.iterations},
                              {"converged", m.fp_fit.converged},
                              {"seconds", m.fp_fit.seconds},
                              {"summary", m.fp_fit.summary}};
  j["validation"] = json::array();
  for (const auto& v : m.validation) {
    j["validation"].push_back({{"predictor", v.predictor},
                               {"ade_m", v.ade_m},
                               {"fde_m", v.fde_m},
                               {"nll", v.nll},
                               {"ppei1", v.ppei1},
                               {"ppei3", v.ppei3}});
  }
  core::writeFileAtomic(path, j.dump(2) + "\n");
}

SocialForceModel loadSocialForceModel(const std::string& path, const std::string& expected_split,
                                      const std::string& expected_goals) {
  const std::string hint = retrainHint(expected_split, expected_goals);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(path + ": SFM model file not found; " + hint +
                " (or pass --models DIR pointing at a folder that holds it)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the SFM model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  json j;
  try {
    j = json::parse(buffer.str());
  } catch (const json::parse_error& e) {
    throw Error(path + ": not a valid SFM model file (truncated or not JSON: " +
                std::string(e.what()) + "); " + hint);
  }
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != kFormatName) {
    throw Error(path + ": not a covnav SFM model file (no \"format\": \"" + kFormatName + "\"); " +
                hint);
  }
  const int version = field<int>(j, "format_version", path);
  if (version != SocialForceModel::kFormatVersion) {
    throw Error(path + ": SFM model format version " + std::to_string(version) +
                ", this build reads version " + std::to_string(SocialForceModel::kFormatVersion) +
                "; " + hint);
  }
  SocialForceModel m;
  m.goals = field<std::string>(j, "goals", path);
  m.split = field<std::string>(j, "split", path);
  if (!expected_split.empty() && m.split != expected_split) {
    throw Error(path + ": fitted on split '" + m.split + "', expected '" + expected_split + "'; " +
                hint);
  }
  if (!expected_goals.empty() && m.goals != expected_goals) {
    throw Error(path + ": fitted with goals '" + m.goals + "', expected '" + expected_goals +
                "'; " + hint);
  }
  m.dt_s = field<double>(j, "dt_s", path);
  m.obs_len = field<int>(j, "obs_len", path);
  m.pred_len = field<int>(j, "pred_len", path);
  m.training_command = field<std::string>(j, "training_command", path);
  const std::string pw = path + ": params";
  const json& p = j.contains("params") ? j["params"] : json();
  m.params.relaxation_time_s = field<double>(p, "relaxation_time_s", pw);
  m.params.repulsion_mps2 = field<double>(p, "repulsion_mps2", pw);
  m.params.repulsion_range_m = field<double>(p, "repulsion_range_m", pw);
  m.params.anisotropy = field<double>(p, "anisotropy", pw);
  m.params.agent_radius_m = field<double>(p, "agent_radius_m", pw);
  m.params.obstacle_repulsion_mps2 = field<double>(p, "obstacle_repulsion_mps2", pw);
  m.params.obstacle_range_m = field<double>(p, "obstacle_range_m", pw);
  m.params.max_speed_factor = field<double>(p, "max_speed_factor", pw);
  m.params.substeps = field<int>(p, "substeps", pw);
  m.params.standing_speed_mps = field<double>(p, "standing_speed_mps", pw);
  m.params.goal_softening_m = field<double>(p, "goal_softening_m", pw);
  m.params.cutoff_ranges = field<double>(p, "cutoff_ranges", pw);
  const std::string gw = path + ": growth";
  const json& g = j.contains("growth") ? j["growth"] : json();
  m.growth.obs_noise_long_m = field<double>(g, "obs_noise_long_m", gw);
  m.growth.obs_noise_lat_m = field<double>(g, "obs_noise_lat_m", gw);
  m.growth.vel_noise_long_mps = field<double>(g, "vel_noise_long_mps", gw);
  m.growth.vel_noise_lat_mps = field<double>(g, "vel_noise_lat_mps", gw);
  m.growth.vel_noise_per_speed_long = field<double>(g, "vel_noise_per_speed_long", gw);
  m.growth.vel_noise_per_speed_lat = field<double>(g, "vel_noise_per_speed_lat", gw);
  m.growth.accel_psd_long = field<double>(g, "accel_psd_long", gw);
  m.growth.accel_psd_lat = field<double>(g, "accel_psd_lat", gw);
  auto read_noise = [&](const char* key) {
    const std::string where = path + ": " + key;
    const json& f = j.contains(key) ? j[key] : json();
    FpNoise n;
    n.obs_noise_m = field<double>(f, "obs_noise_m", where);
    n.accel_psd_long = field<double>(f, "accel_psd_long", where);
    n.accel_psd_lat = field<double>(f, "accel_psd_lat", where);
    return n;
  };
  m.fp_noise = read_noise("fp_noise");
  m.fp_q_noise = read_noise("fp_q_noise");
  // Reports are informative: read what is there, never fail on them.
  try {
    if (j.contains("fit_report") && j["fit_report"].is_object()) {
      const json& r = j["fit_report"];
      m.fit.windows_available = r.value("windows_available", std::size_t{0});
      m.fit.windows_used = r.value("windows_used", std::size_t{0});
      m.fit.targets = r.value("targets", std::size_t{0});
      m.fit.initial_cost = r.value("initial_cost", 0.0);
      m.fit.final_cost = r.value("final_cost", 0.0);
      m.fit.ade_initial_m = r.value("ade_initial_m", 0.0);
      m.fit.fde_initial_m = r.value("fde_initial_m", 0.0);
      m.fit.ade_fitted_m = r.value("ade_fitted_m", 0.0);
      m.fit.fde_fitted_m = r.value("fde_fitted_m", 0.0);
      m.fit.start_costs = r.value("start_costs", std::vector<double>());
      m.fit.best_start = r.value("best_start", 0);
      m.fit.iterations = r.value("iterations", 0);
      m.fit.converged = r.value("converged", false);
      m.fit.seconds = r.value("seconds", 0.0);
      m.fit.summary = r.value("summary", std::string());
    }
    if (j.contains("growth_fit_report") && j["growth_fit_report"].is_object()) {
      const json& r = j["growth_fit_report"];
      m.growth_fit.samples = r.value("samples", std::size_t{0});
      m.growth_fit.mean_nll = r.value("mean_nll", 0.0);
      m.growth_fit.iterations = r.value("iterations", 0);
      m.growth_fit.converged = r.value("converged", false);
      m.growth_fit.summary = r.value("summary", std::string());
    }
    if (j.contains("fp_noise_fit_report") && j["fp_noise_fit_report"].is_object()) {
      const json& r = j["fp_noise_fit_report"];
      m.fp_fit.windows_used = r.value("windows_used", std::size_t{0});
      m.fp_fit.targets = r.value("targets", std::size_t{0});
      m.fp_fit.mean_nll_q = r.value("mean_nll_q", 0.0);
      m.fp_fit.mean_nll_plain = r.value("mean_nll_plain", 0.0);
      m.fp_fit.plain_ml_obs_noise_m = r.value("plain_ml_obs_noise_m", 0.0);
      m.fp_fit.mean_nll_plain_ml = r.value("mean_nll_plain_ml", 0.0);
      m.fp_fit.iterations = r.value("iterations", 0);
      m.fp_fit.converged = r.value("converged", false);
      m.fp_fit.seconds = r.value("seconds", 0.0);
      m.fp_fit.summary = r.value("summary", std::string());
    }
    if (j.contains("validation") && j["validation"].is_array()) {
      for (const auto& v : j["validation"]) {
        if (!v.is_object()) continue;
        SfmValidationRow row;
        row.predictor = v.value("predictor", std::string());
        row.ade_m = v.value("ade_m", 0.0);
        row.fde_m = v.value("fde_m", 0.0);
        row.nll = v.value("nll", 0.0);
        row.ppei1 = v.value("ppei1", 0.0);
        row.ppei3 = v.value("ppei3", 0.0);
        m.validation.push_back(row);
      }
    }
  } catch (const json::exception&) {
    // A mistyped report field leaves the rest of the report at its defaults.
  }
  if (const std::string problem = m.validate(); !problem.empty()) {
    throw Error(path + ": invalid SFM model: " + problem + "; " + hint);
  }
  if (std::abs(m.dt_s - 0.4) > 1e-9 || m.obs_len != 8 || m.pred_len != 12) {
    std::ostringstream os;
    os << path << ": fitted for dt " << m.dt_s << " s, " << m.obs_len << " observed and "
       << m.pred_len << " predicted steps; covnav's protocol is 0.4 s, 8 and 12; " << hint;
    throw Error(os.str());
  }
  return m;
}

}  // namespace covnav::prediction
