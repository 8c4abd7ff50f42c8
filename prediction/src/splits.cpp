#include "covnav/prediction/splits.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "covnav/core/error.h"

#ifndef COVNAV_SOURCE_DIR
#define COVNAV_SOURCE_DIR "."
#endif

namespace covnav::prediction {

namespace fs = std::filesystem;

const std::vector<std::string>& splitNames() {
  static const std::vector<std::string> kNames = {"eth", "hotel", "univ", "zara1", "zara2"};
  return kNames;
}

bool isSplitName(const std::string& name) {
  const auto& n = splitNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {
std::string defaultDataRoot() {
  return (fs::path(COVNAV_SOURCE_DIR) / ".." / "shared" / "data" / "eth_ucy")
      .lexically_normal()
      .string();
}
}  // namespace

std::string findDataRoot(const std::string& cli_value) {
  std::string chosen = cli_value;
  if (chosen.empty()) {
    if (const char* env = std::getenv("COVNAV_DATA"); env && *env) chosen = env;
  }
  if (chosen.empty()) chosen = defaultDataRoot();
  std::error_code ec;
  return fs::is_directory(chosen, ec) ? chosen : std::string();
}

std::string resolveDataRoot(const std::string& cli_value) {
  const std::string found = findDataRoot(cli_value);
  if (!found.empty()) return found;
  std::string where;
  if (!cli_value.empty()) {
    where = "--data " + cli_value;
  } else if (const char* env = std::getenv("COVNAV_DATA"); env && *env) {
    where = std::string("COVNAV_DATA=") + env;
  } else {
    where = "the default " + defaultDataRoot();
  }
  throw Error("ETH/UCY data directory not found (" + where +
              "); pass --data DIR or set COVNAV_DATA to the folder holding eth/ hotel/ univ/ "
              "zara1/ zara2/");
}

std::vector<std::string> splitFiles(const std::string& root, const std::string& split,
                                    const std::string& part) {
  if (!isSplitName(split)) {
    throw Error("unknown split '" + split + "' (expected eth, hotel, univ, zara1 or zara2)");
  }
  const fs::path dir = fs::path(root) / split / part;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": split folder not found");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".txt") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(dir.string() + ": no .txt trajectory files");
  return files;
}

std::vector<Window> loadFileWindows(const std::string& path, const DatasetFormat& format,
                                    const WindowOptions& options) {
  RecordedScene rec = readTrajectoryFile(path, format);
  rec.scene.name = fs::path(path).stem().string();
  return buildWindows(rec, options);
}

std::vector<Window> loadSplitWindows(const std::string& root, const std::string& split,
                                     const std::string& part, const DatasetFormat& format,
                                     const WindowOptions& options) {
  std::vector<Window> all;
  for (const auto& f : splitFiles(root, split, part)) {
    auto w = loadFileWindows(f, format, options);
    all.insert(all.end(), std::make_move_iterator(w.begin()), std::make_move_iterator(w.end()));
  }
  return all;
}

}  // namespace covnav::prediction
