#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "covnav/prediction/dataset.h"

namespace covnav::test {

/// The shared ETH/UCY folder used by tests ($COVNAV_DATA or ../shared/data/eth_ucy of the repo),
/// or empty when it is missing.
std::string sharedDataRoot();
/// True when running under CI (CI=true), where missing shared data is a failure, not a skip.
bool runningInCi();

/// One straight walker for synthetic scenes: starts at p0 (m) at frame `first`, velocity v (m/s),
/// present for `frames` annotated frames.
struct Walker {
  int id;
  Eigen::Vector2d p0;
  Eigen::Vector2d v;
  std::int64_t first;
  int frames;
};

/// The message of the covnav::Error that f throws, or "" when it throws none.
std::string errorOf(const std::function<void()>& f);

/// A models folder for tests that build every registered predictor: the files of `models_dir`
/// plus, for each file of `fallback_dir` (tests/golden/models: the tiny random-weight models of
/// the learned baselines) that `models_dir` lacks, that file. A network whose trained model is
/// not committed yet is so still built and checked with its architecture. Made once per process
/// (in the temporary folder, removed at exit); returns its path.
std::string modelsWithFallbacks(const std::string& models_dir, const std::string& fallback_dir);

/// Renders walkers to ETH/UCY text (frame step 10, dt 0.4 s), rows sorted by frame.
std::string walkersToText(const std::vector<Walker>& walkers);

}  // namespace covnav::test

/// Skips the test when `path` (a committed model file) is missing; fails under CI.
#define COVNAV_REQUIRE_FILE(path)                                               \
  if (!std::filesystem::exists(path)) {                                         \
    if (::covnav::test::runningInCi()) FAIL() << (path) << " missing under CI"; \
    GTEST_SKIP() << (path) << " not found";                                     \
  }

/// Puts the shared data root in `var`; fails under CI when missing, skips otherwise.
#define COVNAV_REQUIRE_SHARED_DATA(var)                                                   \
  const std::string var = ::covnav::test::sharedDataRoot();                               \
  if (var.empty()) {                                                                      \
    if (::covnav::test::runningInCi()) {                                                  \
      FAIL() << "shared ETH/UCY data missing under CI (expected ../shared/data/eth_ucy)"; \
    }                                                                                     \
    GTEST_SKIP() << "shared ETH/UCY data not found";                                      \
  }
