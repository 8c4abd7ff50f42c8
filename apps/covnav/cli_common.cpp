#include "cli_common.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "covnav/prediction/predictor_registry.h"

#ifndef COVNAV_SOURCE_DIR
#define COVNAV_SOURCE_DIR "."
#endif

namespace covnav::apps {

namespace fs = std::filesystem;

std::string resolveModelsDir(const std::string& cli_value) {
  if (!cli_value.empty()) return cli_value;
  if (const char* env = std::getenv("COVNAV_MODELS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path() / ".." / "share" / "covnav" / "models";
    if (fs::is_directory(installed, ec)) return installed.lexically_normal().string();
  }
  return (fs::path(COVNAV_SOURCE_DIR) / "models").string();
}

void requireRegisteredPredictor(const std::string& name) {
  const auto& registry = covnav::prediction::PredictorRegistry::instance();
  if (registry.contains(name)) return;
  std::string known;
  for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown predictor '" + name + "' (known: " + known + ")");
}

}  // namespace covnav::apps
