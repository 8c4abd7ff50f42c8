#!/usr/bin/env bash
# The sanitizer build: AddressSanitizer + UndefinedBehaviorSanitizer (clang-14, libclang-rt-14-dev;
# UB is fatal: -fno-sanitize-recover=undefined) of the code that does not link libtorch (core,
# collision, planner, navigation, covnav::prediction_data, covnav::scenario_format), its tests and the
# libFuzzer targets of tests/fuzz (their seed corpora replayed), in build-asan/ (-O1, coverage
# for libFuzzer). The CLI and everything torch-linked stay in the gcc build (scripts/build.sh).
# Usage: scripts/sanitize.sh [--build-only] [CMAKE_ARGS...]   (scripts/fuzz.sh builds through it;
# e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache, kept in build-asan's cache like any configure option)
# Tests left out here, because they are statistical runs of minutes under the sanitizers and run in
# the gcc build (ctest there): see SLOW below. Cost and findings: docs/results.md, "Sanitizers and
# fuzzing (issue 15)".
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build-asan
build_only=0
if [[ ${1:-} == --build-only ]]; then build_only=1; shift; fi
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
flags+=" -fsanitize=fuzzer-no-link"  # coverage for the libFuzzer targets, in every covnav object
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCOVNAV_WITH_TORCH=OFF -DCOVNAV_BUILD_FUZZERS=ON -DBUILD_SHARED_LIBS=OFF \
  -DCOVNAV_BUILD_BENCH=OFF "$@" >/dev/null
cmake --build "$dir" -j"$(nproc)"
[[ $build_only == 1 ]] && exit 0

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Statistical tests of minutes under the sanitizers (each runs in the gcc build's ctest).
SLOW='Hdr\.TruthsDrawnFromTheMixtureAreUniformInLevel|Hdr\.GeneralPathIsConvergedAtItsDefaults'
SLOW+='|PlannerScene\.PlansAroundStaticBlockInCorridor'
# Monte Carlo checks of arithmetic the other sanitized tests cover (15-35 s each here).
SLOW+='|Hdr\.ThreeComponentMixtureMatchesMonteCarlo|SharedDraw\.CapsuleTermMatchesMonteCarlo'
SLOW+='|Metrics\.OverconfidentPredictorIsDetected|Metrics\.CalibratedGaussianHitsTheIdeals'
cd "$dir"
ctest --output-on-failure -j"$(nproc)" -E "$SLOW"
