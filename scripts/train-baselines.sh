#!/usr/bin/env bash
# The learned baselines of issue 14, one training after another, resumable: re-run it after an
# interruption (a finished model is skipped, a started one resumes from its checkpoint).
# Order: both eth models first (the paper's comparison is on ETH), then social_lstm for hotel,
# univ, zara1, zara2 and all5, then trajectron the same way. One thread each; all5 with one epoch
# (every scene's train part appears in four of its five parts). Each training runs from a fresh
# private copy of build/ (so rebuilding meanwhile is safe and fixes reach the next training).
# Log: out/train-baselines.log. Usage: nice -n 19 scripts/train-baselines.sh [MODEL:SPLIT...]
# ($BUILD_DIR: the build folder to copy, default build).
set -euo pipefail
cd "$(dirname "$0")/.."
items=("$@")
if [ ${#items[@]} -eq 0 ]; then
  items=(social_lstm:eth trajectron:eth)
  for m in social_lstm trajectron; do
    for s in hotel univ zara1 zara2 all5; do items+=("$m:$s"); done
  done
fi
mkdir -p out
log=out/train-baselines.log
for item in "${items[@]}"; do
  model=${item%%:*} split=${item#*:}
  if [ -f "models/${model}_${split}.pt" ] && [ ! -f "models/checkpoints/${model}_${split}.ckpt" ]; then
    echo "== ${model} ${split}: done (models/${model}_${split}.pt)" >> "$log"; continue
  fi
  copy=out/train-$model-$split
  rm -rf "$copy" && mkdir -p "$copy/bin" "$copy/lib"
  cp "${BUILD_DIR:-build}/bin/covnav" "$copy/bin/" && cp -P "${BUILD_DIR:-build}"/lib/*.so* "$copy/lib/"
  "$copy/bin/covnav" --help > /dev/null  # a copy taken mid-link fails here, not hours later
  extra="--threads 1"
  [ "$split" = all5 ] && extra="$extra --epochs 1"
  echo "== ${model} ${split}: $(date -u +%T)" >> "$log"
  "$copy/bin/covnav" train "$model" --split "$split" --resume --no-progress $extra >> "$log" 2>&1
  rm -f "models/checkpoints/${model}_${split}.ckpt"
  rm -rf "$copy"
done
