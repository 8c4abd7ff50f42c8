#!/usr/bin/env bash
# Reproduces the paper's Table I: installs the dependencies, builds, and evaluates the committed
# models (CovarianceNet and its baselines) on the five ETH/UCY leave-one-out splits
# (../shared/data/eth_ucy, or $COVNAV_DATA), writing the table to stdout and JSON + plots to out/.
# (This was scripts/main-job.sh until the main job became `covnav demo`.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/bin/covnav evaluate --predictor cv --predictor sfm_fp --predictor sfm_fp_q \
  --predictor sfm_fp_gtgoal --predictor covnet --predictor covnet_k --predictor covnet_cal \
  --predictor covnet_cv --split all --json out/evaluate.json --plot out/plots "$@"
