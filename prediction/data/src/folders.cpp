#include "covnav/prediction/folders.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"

#ifndef COVNAV_SOURCE_DIR
#define COVNAV_SOURCE_DIR "."
#endif

namespace covnav::prediction {

namespace fs = std::filesystem;

namespace {

std::string defaultDataRoot() {
  return (fs::path(COVNAV_SOURCE_DIR) / ".." / "shared" / "data" / "eth_ucy")
      .lexically_normal()
      .string();
}

/// <dir of `file`>/../share/covnav/<sub> when that folder exists, else empty.
std::string installedShareBeside(const fs::path& file, const std::string& sub) {
  std::error_code ec;
  const fs::path dir = file.parent_path() / ".." / "share" / "covnav" / sub;
  return fs::is_directory(dir, ec) ? dir.lexically_normal().string() : std::string();
}

/// `value`, else $<env>, else the installed package's share/covnav/<share_sub> (found next to the
/// covnav library, then next to the executable), else <source tree>/<source_sub>.
std::string resolvePackageFolder(const std::string& value, const char* env,
                                 const std::string& share_sub, const std::string& source_sub) {
  if (!value.empty()) return value;
  if (const char* v = std::getenv(env); v && *v) return v;
  // The installed layout: <prefix>/lib/libcovnav_prediction.so and <prefix>/share/covnav/...
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&resolveModelsDir), &info) != 0 && info.dli_fname) {
    std::error_code ec;
    const fs::path lib = fs::weakly_canonical(fs::path(info.dli_fname), ec);
    if (!ec) {
      if (auto dir = installedShareBeside(lib, share_sub); !dir.empty()) return dir;
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    if (auto dir = installedShareBeside(exe, share_sub); !dir.empty()) return dir;
  }
  return (fs::path(COVNAV_SOURCE_DIR) / source_sub).string();
}

}  // namespace

std::string findDataRoot(const std::string& value) {
  std::string chosen = value;
  if (chosen.empty()) {
    if (const char* env = std::getenv("COVNAV_DATA"); env && *env) chosen = env;
  }
  if (chosen.empty()) chosen = defaultDataRoot();
  std::error_code ec;
  return fs::is_directory(chosen, ec) ? chosen : std::string();
}

std::string resolveDataRoot(const std::string& value) {
  const std::string found = findDataRoot(value);
  if (!found.empty()) return found;
  std::string where;
  if (!value.empty()) {
    where = "the given folder " + value;
  } else if (const char* env = std::getenv("COVNAV_DATA"); env && *env) {
    where = std::string("COVNAV_DATA=") + env;
  } else {
    where = "the default " + defaultDataRoot();
  }
  throw Error("ETH/UCY data folder not found (" + where +
              "); set the data folder (or COVNAV_DATA) to the folder holding eth/ hotel/ univ/ "
              "zara1/ zara2/");
}

std::string resolveModelsDir(const std::string& value) {
  return resolvePackageFolder(value, "COVNAV_MODELS", "models", "models");
}

std::string resolveScenariosDir(const std::string& value) {
  return resolvePackageFolder(value, "COVNAV_SCENARIOS", "scenarios", "scenarios/data");
}

bool isModelSetName(const std::string& name) { return name == "all5" || isSplitName(name); }

}  // namespace covnav::prediction
