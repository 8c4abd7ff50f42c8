#!/usr/bin/env bash
# The whole training pipeline in dependency order, resumable: goal predictors, then
# CovarianceNet around cv, then (once sfm_goal exists) CovarianceNet around sfm_goal.
# Usage: scripts/train-pipeline.sh [MODEL...]   (default: goal covnet_cv covnet)
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(goal covnet_cv covnet)
for m in "${models[@]}"; do scripts/train-all.sh "$m"; done
