#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite with ctest; then the sanitizer
# build of the libtorch-free code (scripts/sanitize.sh: its tests and the fuzz corpora replayed)
# and, with COVNAV_FUZZ_SECONDS=N > 0, N seconds of each fuzz target (scripts/fuzz.sh; default 0:
# CI replays the corpora only, to stay under its 30-minute budget).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)"
cd ..
bash scripts/sanitize.sh
fuzz_s=${COVNAV_FUZZ_SECONDS:-0}
if [[ $fuzz_s -gt 0 ]]; then bash scripts/fuzz.sh "$fuzz_s"; fi
