#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// The two disjoint halves of a split's val part (docs/calibration.md): post-hoc calibration is
/// fitted on the calibration half, predictors are compared and chosen on the selection half, and
/// the test scene is read only for the final table.
enum class ValHalf { kCalibration, kSelection };

/// The seed of the val split every committed calibration file was fitted with.
inline constexpr std::uint64_t kValHalfSeed = 20261111;

/// "calibration" or "selection".
std::string valHalfName(ValHalf half);

/// A stable 64-bit key of a pedestrian (scene, agent id): FNV-1a of the scene name and the id,
/// finished by splitmix64 (the same on every platform and run).
std::uint64_t pedestrianKey(const std::string& scene, int agent_id);

/// The half a pedestrian (scene, agent id) belongs to: bit 0 of splitmix64(pedestrianKey ^
/// splitmix64(seed)). A pedestrian's
/// windows all fall in one half; the scene name is the file stem, so the same val file gives the
/// same halves in every split that holds it (the all5 set holds each val file four times).
ValHalf valHalfOf(const std::string& scene, int agent_id, std::uint64_t seed = kValHalfSeed);

/// The windows with their targets restricted to the pedestrians of one half (observations keep
/// every agent, so neighbours are unchanged); windows left without a target are dropped.
std::vector<Window> restrictToValHalf(std::vector<Window> windows, ValHalf half,
                                      std::uint64_t seed = kValHalfSeed);

/// trainingWindows(root, model_set, "val") restricted to one half.
std::vector<Window> valHalfWindows(const std::string& root, const std::string& model_set,
                                   ValHalf half, std::uint64_t seed = kValHalfSeed);

}  // namespace covnav::prediction
