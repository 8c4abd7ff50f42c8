#include "covnav/prediction/social_force_model.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "model_json.h"

namespace covnav::prediction {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormatName = "covnav-sfm";

std::string retrainHint(const std::string& split, const std::string& goals) {
  return "regenerate it with `covnav train sfm --split " + (split.empty() ? "SPLIT" : split) +
         " --goals " + (goals.empty() ? "gt|cv|transformer" : goals) + "`";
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

/// An informative section (a fit report): read what is there, the struct's defaults for the
/// rest; a missing or mistyped section leaves the defaults.
template <typename T>
void optionalSection(const json& j, const char* key, T* out) {
  if (!j.contains(key) || !j.at(key).is_object()) return;
  try {
    *out = j.at(key).get<T>();
  } catch (const json::exception&) {
    *out = T{};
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
  j["params"] = m.params;
  j["growth"] = m.growth;
  j["fp_noise"] = m.fp_noise;
  j["fp_q_noise"] = m.fp_q_noise;
  j["fit_report"] = m.fit;
  j["growth_fit_report"] = m.growth_fit;
  j["fp_noise_fit_report"] = m.fp_fit;
  j["validation"] = m.validation;
  core::writeFileAtomic(path, j.dump(2) + "\n");
}

SocialForceModel loadSocialForceModel(const std::string& path, const std::string& expected_split,
                                      const std::string& expected_goals) {
  const std::string hint = retrainHint(expected_split, expected_goals);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(path + ": SFM model file not found; " + hint +
                " (or set the models folder to one that holds it)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the SFM model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  json j;
  try {
    j = json::parse(buffer.str());
  } catch (const json::exception& e) {  // parse errors and number overflow (1e400)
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
  m.params = detail::requiredSection<SocialForceParams>(j, "params", path);
  m.growth = detail::requiredSection<GrowthParams>(j, "growth", path);
  m.fp_noise = detail::requiredSection<FpNoise>(j, "fp_noise", path);
  m.fp_q_noise = detail::requiredSection<FpNoise>(j, "fp_q_noise", path);
  // Reports are informative: read what is there, never fail on them.
  optionalSection(j, "fit_report", &m.fit);
  optionalSection(j, "growth_fit_report", &m.growth_fit);
  optionalSection(j, "fp_noise_fit_report", &m.fp_fit);
  if (j.contains("validation") && j["validation"].is_array()) {
    for (const auto& v : j["validation"]) {
      if (!v.is_object()) continue;
      try {
        m.validation.push_back(v.get<SfmValidationRow>());
      } catch (const json::exception&) {
        // A mistyped row is left out.
      }
    }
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
