#!/usr/bin/env bash
# Trains MODEL (default: goal) for the five splits and all5, resuming from checkpoints, so it can
# be re-run after an interruption. Logs to out/train-<model>.log. Usage: scripts/train-all.sh [MODEL]
# Extra `covnav train` options (e.g. --threads 1) come from $TRAIN_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-goal}
mkdir -p out
# Run from a private copy of the binary and libraries, so rebuilding build/ meanwhile is safe.
copy=out/train-$model
rm -rf "$copy" && mkdir -p "$copy/bin" "$copy/lib"
cp build/bin/covnav "$copy/bin/" && cp -P build/lib/*.so* "$copy/lib/"
bin=$copy/bin
for split in eth hotel univ zara1 zara2 all5; do
  if [ -f "models/${model}_${split}.pt" ] && [ ! -f "models/checkpoints/${model}_${split}.ckpt" ]; then
    echo "== ${model} ${split}: done (models/${model}_${split}.pt)"; continue
  fi
  echo "== ${model} ${split}: $(date -u +%T)"
  "$bin/covnav" train "$model" --split "$split" --resume --no-progress ${TRAIN_ARGS:-}
  rm -f "models/checkpoints/${model}_${split}.ckpt"
done
