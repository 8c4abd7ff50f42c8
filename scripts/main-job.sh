#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and evaluates the baselines on the five
# ETH/UCY leave-one-out splits (../shared/data/eth_ucy, or $COVNAV_DATA), writing the table to
# stdout and JSON + plots to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/bin/covnav evaluate --predictor cv --predictor linear --split all \
  --json out/evaluate.json --plot out/plots "$@"
