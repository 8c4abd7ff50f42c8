#include "covnav/prediction/splits.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "covnav/core/error.h"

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

std::string benchmarkSceneOf(const std::string& stem) {
  // The data README's test scenes, and the two training-only files.
  static const std::vector<std::pair<std::string, std::string>> kPrefixes = {
      {"biwi_eth", "eth"},     {"biwi_hotel", "hotel"},    {"students001", "univ"},
      {"students003", "univ"}, {"crowds_zara01", "zara1"}, {"crowds_zara02", "zara2"},
      {"crowds_zara03", ""},   {"uni_examples", ""}};
  for (const auto& [prefix, scene] : kPrefixes) {
    if (stem.compare(0, prefix.size(), prefix) == 0) return scene;
  }
  return stem;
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

std::vector<Window> trainingWindows(const std::string& root, const std::string& model_set,
                                    const std::string& part) {
  std::vector<Window> all;
  for (const auto& s : model_set == "all5" ? splitNames() : std::vector<std::string>{model_set}) {
    auto w = loadSplitWindows(root, s, part);
    all.insert(all.end(), std::make_move_iterator(w.begin()), std::make_move_iterator(w.end()));
  }
  if (all.empty()) {
    const WindowOptions w;
    throw Error((fs::path(root) / (model_set == "all5" ? "*" : model_set) / part).string() +
                ": no window of " + std::to_string(w.obs_len + w.pred_len) +
                " frames with at least " + std::to_string(w.min_targets) +
                " full-length agents in its files, so nothing can be fitted or trained on it");
  }
  return all;
}

}  // namespace covnav::prediction
