// The HDR level (prediction/data/src/hdr.cpp) on real many-component mixtures: the predictions of
// a registered predictor (default trajectron, 25 components per step) on the first windows of a
// split part, each truth's level timed at the default accuracy and compared with a finer
// quadrature (the reference: 4x the angular pieces, 2x the nodes, on every piece).
//
//   build/bin/bench_hdr [--predictor trajectron] [--split eth] [--part test] [--windows 40]
//                       [--data DIR] [--models DIR]
//
// Prints the CPU time per truth, the largest and mean absolute difference from the reference,
// and how many components the mixtures had. Needs ETH/UCY (../shared/data/eth_ucy or --data).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "covnav/core/number_text.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/hdr.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"

namespace {

using namespace covnav::prediction;

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// The command line's settings.
struct BenchArgs {
  std::string predictor_name = "trajectron", split = "eth", part = "test", data, models;
  int max_windows = 40;
};

/// Reads the options into args; 0, or 2 after printing what was wrong.
int parseArgs(int argc, char** argv, BenchArgs& args) {
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_hdr: %s needs a value\n", k.c_str());
      return 2;
    }
    const std::string v = argv[i + 1];
    if (k == "--predictor") {
      args.predictor_name = v;
    } else if (k == "--split") {
      args.split = v;
    } else if (k == "--part") {
      args.part = v;
    } else if (k == "--windows") {
      std::int64_t w = 0;
      const std::string problem = covnav::core::parseInteger(v, 1, 100000, &w);
      if (!problem.empty()) {
        std::fprintf(stderr, "bench_hdr: --windows: %s\n", problem.c_str());
        return 2;
      }
      args.max_windows = static_cast<int>(w);
    } else if (k == "--data") {
      args.data = v;
    } else if (k == "--models") {
      args.models = v;
    } else {
      std::fprintf(stderr, "bench_hdr: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  return 0;
}

/// Every k-th window, at most max_windows, so the sample spans the recording.
std::vector<Window> sampleWindows(const std::vector<Window>& windows_all, int max_windows) {
  std::vector<Window> windows;
  const std::size_t stride = std::max<std::size_t>(1, windows_all.size() / max_windows);
  for (std::size_t w = 0; w < windows_all.size() && windows.size() < std::size_t(max_windows);
       w += stride) {
    windows.push_back(windows_all[w]);
  }
  return windows;
}

/// One predicted mixture and the truth it is scored on.
struct Case {
  covnav::core::GaussianMixture2 mixture;
  Eigen::Vector2d truth;
};

/// The predictor's mixtures and truths of every target step of the windows; adds their
/// component counts to components.
std::vector<Case> collectCases(const Predictor& predictor, const std::vector<Window>& windows,
                               std::size_t& components) {
  std::vector<Case> cases;
  for (const auto& w : windows) {
    const auto pred = predictWindow(predictor, w);
    for (std::size_t a = 0; a < w.targets.size(); ++a) {
      const std::size_t idx = w.targets[a];
      const auto& steps = pred[idx].steps;
      for (std::size_t k = 0; k < steps.size(); ++k) {
        cases.push_back({steps[k], w.future[idx].p_world[k]});
        components += steps[k].components().size();
      }
    }
  }
  return cases;
}

/// The reference accuracy: 4x the angular pieces, 2x the nodes, on every piece, every cut.
HdrOptions referenceHdrOptions() {
  HdrOptions fine;
  fine.angle_pieces *= 4;
  fine.angle_nodes *= 2;
  fine.concentric_angles *= 4;
  fine.min_piece_nodes = 0;   // every piece at full order
  fine.merge_cut_widths = 0;  // every radial cut kept
  return fine;
}

/// Prints the figures of the default levels against the reference ones (t0..t1 and t1..t2 the
/// CPU times of each).
void printComparison(const BenchArgs& args, std::size_t windows, std::size_t components,
                     const std::vector<double>& fast, const std::vector<double>& ref, double t0,
                     double t1, double t2) {
  double max_err = 0.0, sum_err = 0.0;
  int inside1_fast = 0, inside1_ref = 0, inside3_fast = 0, inside3_ref = 0;
  for (std::size_t i = 0; i < fast.size(); ++i) {
    const double e = std::abs(fast[i] - ref[i]);
    max_err = std::max(max_err, e);
    sum_err += e;
    inside1_fast += fast[i] < kIdealPpei1;
    inside1_ref += ref[i] < kIdealPpei1;
    inside3_fast += fast[i] < kIdealPpei3;
    inside3_ref += ref[i] < kIdealPpei3;
  }
  const double n = static_cast<double>(fast.size());
  std::printf("bench_hdr: %s on %s/%s, %zu windows, %zu truths, %.1f components per mixture\n",
              args.predictor_name.c_str(), args.split.c_str(), args.part.c_str(), windows,
              fast.size(), components / n);
  std::printf("  default accuracy: %.3f ms CPU per truth\n", 1e3 * (t1 - t0) / n);
  std::printf(
      "  reference (4x pieces, 2x nodes on every piece, every cut): %.3f ms CPU per truth\n",
      1e3 * (t2 - t1) / n);
  std::printf("  |level - reference|: max %.2e, mean %.2e\n", max_err, sum_err / n);
  std::printf("  HDR_1 %.2f %% (reference %.2f %%), HDR_3 %.2f %% (reference %.2f %%)\n",
              100.0 * inside1_fast / n, 100.0 * inside1_ref / n, 100.0 * inside3_fast / n,
              100.0 * inside3_ref / n);
}

}  // namespace

int main(int argc, char** argv) {
  BenchArgs args;
  if (const int rc = parseArgs(argc, argv, args); rc != 0) return rc;
  try {
    const auto windows_all = loadSplitWindows(resolveDataRoot(args.data), args.split, args.part);
    const std::vector<Window> windows = sampleWindows(windows_all, args.max_windows);
    const auto predictor =
        makePredictor(args.predictor_name, resolveModelsDir(args.models), args.split);
    std::size_t components = 0;
    const std::vector<Case> cases = collectCases(*predictor, windows, components);
    if (cases.empty()) {
      std::fprintf(stderr, "bench_hdr: no truths in %zu windows\n", windows.size());
      return 1;
    }
    std::vector<double> fast(cases.size()), ref(cases.size());
    const double t0 = cpuSeconds();
    for (std::size_t i = 0; i < cases.size(); ++i)
      fast[i] = hdrLevel(cases[i].mixture, cases[i].truth);
    const double t1 = cpuSeconds();
    const HdrOptions fine = referenceHdrOptions();
    for (std::size_t i = 0; i < cases.size(); ++i)
      ref[i] = hdrLevel(cases[i].mixture, cases[i].truth, fine);
    const double t2 = cpuSeconds();
    printComparison(args, windows.size(), components, fast, ref, t0, t1, t2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_hdr: %s\n", e.what());
    return 1;
  }
  return 0;
}
