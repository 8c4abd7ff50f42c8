#include "covnav/prediction/calibration_split.h"

#include "covnav/prediction/splits.h"

namespace covnav::prediction {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

std::string valHalfName(ValHalf half) {
  return half == ValHalf::kCalibration ? "calibration" : "selection";
}

std::uint64_t pedestrianKey(const std::string& scene, int agent_id) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
  auto mix = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ull;
  };
  for (char c : scene) mix(static_cast<unsigned char>(c));
  mix(0);
  const auto id = static_cast<std::uint32_t>(agent_id);
  for (int b = 0; b < 4; ++b) mix(static_cast<unsigned char>(id >> (8 * b)));
  return splitmix64(h);
}

ValHalf valHalfOf(const std::string& scene, int agent_id, std::uint64_t seed) {
  return (splitmix64(pedestrianKey(scene, agent_id) ^ splitmix64(seed)) & 1u) == 0
             ? ValHalf::kCalibration
             : ValHalf::kSelection;
}

std::vector<Window> restrictToValHalf(std::vector<Window> windows, ValHalf half,
                                      std::uint64_t seed) {
  std::vector<Window> out;
  out.reserve(windows.size());
  for (auto& w : windows) {
    std::vector<std::size_t> kept;
    for (std::size_t idx : w.targets) {
      if (valHalfOf(w.scene, w.observation.agents[idx].id, seed) == half) kept.push_back(idx);
    }
    if (kept.empty()) continue;
    w.targets = std::move(kept);
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<Window> valHalfWindows(const std::string& root, const std::string& model_set,
                                   ValHalf half, std::uint64_t seed) {
  return restrictToValHalf(trainingWindows(root, model_set, "val"), half, seed);
}

}  // namespace covnav::prediction
