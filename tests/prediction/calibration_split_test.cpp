#include <gtest/gtest.h>

#include <map>
#include <set>

#include "common/test_data.h"
#include "covnav/prediction/calibration_split.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/splits.h"

using namespace covnav::prediction;

namespace {

std::vector<Window> walkersWindows(int walkers) {
  std::vector<covnav::test::Walker> w;
  for (int id = 0; id < walkers; ++id) {
    w.push_back({id, {0.3 * id, 0.0}, {1.0, 0.1 * (id % 3)}, 10 * (id % 5), 30});
  }
  return buildWindows(parseTrajectoryText(covnav::test::walkersToText(w), "walkers_val"));
}

}  // namespace

TEST(ValHalves, DisjointCompleteAndSeeded) {
  const auto windows = walkersWindows(200);
  std::size_t targets = 0;
  for (const auto& w : windows) targets += w.targets.size();
  const auto cal = restrictToValHalf(windows, ValHalf::kCalibration);
  const auto sel = restrictToValHalf(windows, ValHalf::kSelection);
  std::set<int> cal_ids, sel_ids;
  std::size_t cal_n = 0, sel_n = 0;
  for (const auto& w : cal) {
    for (auto i : w.targets) cal_ids.insert(w.observation.agents[i].id), ++cal_n;
  }
  for (const auto& w : sel) {
    for (auto i : w.targets) sel_ids.insert(w.observation.agents[i].id), ++sel_n;
  }
  for (int id : cal_ids) EXPECT_EQ(sel_ids.count(id), 0u) << "pedestrian " << id << " in both";
  EXPECT_EQ(cal_n + sel_n, targets);
  EXPECT_EQ(cal_ids.size() + sel_ids.size(), 200u);
  // Roughly balanced: 200 fair coin flips land in [70, 130] with probability > 0.9999.
  EXPECT_GT(cal_ids.size(), 70u);
  EXPECT_GT(sel_ids.size(), 70u);
  // Another seed gives other halves; the same seed the same ones.
  int moved = 0;
  for (int id = 0; id < 200; ++id) {
    EXPECT_EQ(valHalfOf("walkers_val", id), valHalfOf("walkers_val", id));
    moved += valHalfOf("walkers_val", id, 1) != valHalfOf("walkers_val", id);
  }
  EXPECT_GT(moved, 60);
  EXPECT_LT(moved, 140);
}

TEST(SharedData, ValHalvesShareNoPedestrianInEverySplit) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  for (const auto& split : splitNames()) {
    std::map<std::pair<std::string, int>, ValHalf> seen;
    std::size_t per_half[2] = {0, 0};
    for (ValHalf half : {ValHalf::kCalibration, ValHalf::kSelection}) {
      for (const auto& w : valHalfWindows(root, split, half)) {
        for (auto i : w.targets) {
          const auto key = std::make_pair(w.scene, w.observation.agents[i].id);
          const auto [it, added] = seen.emplace(key, half);
          EXPECT_EQ(it->second, half) << split << ": " << key.first << " " << key.second;
          per_half[half == ValHalf::kSelection] += added;
        }
      }
    }
    // Both halves hold a fair share of the pedestrians.
    const double n = static_cast<double>(per_half[0] + per_half[1]);
    EXPECT_GT(per_half[0] / n, 0.4) << split;
    EXPECT_GT(per_half[1] / n, 0.4) << split;
  }
}
