#include "covnav/prediction/kinematic_model.h"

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

constexpr const char* kFormatName = "covnav-kinematic";

std::string retrainHint(KinematicMean mean, const std::string& set) {
  return "regenerate it with `covnav train " + kinematicModelName(mean) + " --split " +
         (set.empty() ? "SET" : set) + "`";
}

}  // namespace

std::string kinematicModelName(KinematicMean mean) {
  return mean == KinematicMean::kConstantVelocity ? "cv" : "linear";
}

std::string kinematicModelPath(const std::string& models_dir, KinematicMean mean,
                               const std::string& model_set) {
  return (fs::path(models_dir) / (kinematicModelName(mean) + "_" + model_set + ".json")).string();
}

std::string KinematicModel::validate() const {
  if (split.empty()) return "split is empty";
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return "dt_s must be > 0";
  if (options.mean != mean) return "options.mean differs from mean";
  return options.validate();
}

KinematicModel fitKinematicModel(KinematicMean mean, const std::string& model_set,
                                 const std::vector<Window>& train_windows) {
  KinematicModel m;
  m.mean = mean;
  m.split = model_set;
  m.options.mean = mean;
  if (!train_windows.empty()) m.dt_s = train_windows.front().observation.dt_s;
  m.options.growth = fitGrowthParams(mean, train_windows, &m.fit);
  return m;
}

void saveKinematicModel(const KinematicModel& m, const std::string& path) {
  if (const std::string p = m.validate(); !p.empty()) {
    throw Error(path + ": refusing to save an invalid model: " + p);
  }
  json j;
  j["format"] = kFormatName;
  j["format_version"] = KinematicModel::kFormatVersion;
  j["model"] = kinematicModelName(m.mean);
  j["split"] = m.split;
  j["dt_s"] = m.dt_s;
  j["training_command"] = m.training_command;
  j["growth"] = m.options.growth;
  j["standing_speed_mps"] = m.options.standing_speed_mps;
  j["unknown_speed_std_mps"] = m.options.unknown_speed_std_mps;
  j["fit_report"] = m.fit;
  core::writeFileAtomic(path, j.dump(2) + "\n");
}

KinematicModel loadKinematicModel(const std::string& path, KinematicMean expected_mean,
                                  const std::string& expected_set) {
  const std::string hint = retrainHint(expected_mean, expected_set);
  const std::string name = kinematicModelName(expected_mean);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw Error(path + ": " + name + " model file not found; " + hint +
                " (or set the models folder to one that holds it)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the " + name + " model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  KinematicModel m;
  m.mean = expected_mean;
  m.options.mean = expected_mean;
  try {
    const json j = json::parse(buffer.str());
    if (!j.is_object() || j.value("format", std::string()) != kFormatName) {
      throw Error(path + ": not a covnav " + name + " model file (no \"format\": \"" + kFormatName +
                  "\"); " + hint);
    }
    const int version = j.at("format_version").get<int>();
    if (version != KinematicModel::kFormatVersion) {
      throw Error(path + ": " + name + " model format version " + std::to_string(version) +
                  ", this build reads version " + std::to_string(KinematicModel::kFormatVersion) +
                  "; " + hint);
    }
    if (j.at("model").get<std::string>() != name) {
      throw Error(path + ": holds model '" + j.at("model").get<std::string>() + "', expected '" +
                  name + "'; " + hint);
    }
    m.split = j.at("split").get<std::string>();
    if (!expected_set.empty() && m.split != expected_set) {
      throw Error(path + ": fitted on '" + m.split + "', expected '" + expected_set + "'; " + hint);
    }
    m.dt_s = j.at("dt_s").get<double>();
    m.training_command = j.value("training_command", std::string());
    m.options.growth = j.at("growth").get<GrowthParams>();
    m.options.standing_speed_mps = j.value("standing_speed_mps", m.options.standing_speed_mps);
    m.options.unknown_speed_std_mps =
        j.value("unknown_speed_std_mps", m.options.unknown_speed_std_mps);
    if (j.contains("fit_report")) m.fit = j.at("fit_report").get<GrowthFitReport>();
  } catch (const json::exception& e) {
    throw Error(path + ": not a valid " + name + " model file (" + e.what() + "); " + hint);
  }
  if (const std::string p = m.validate(); !p.empty()) {
    throw Error(path + ": invalid " + name + " model: " + p + "; " + hint);
  }
  return m;
}

}  // namespace covnav::prediction
