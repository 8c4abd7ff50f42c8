#!/usr/bin/env bash
# The closed loop through a tracker (docs/results.md, "Through a tracker"): the recommended
# predictor and cv through the five ETH/UCY crossing sets, shard 0 of 6 (every 6th episode: 20
# per scene, 100 per predictor and point), at each tracker setting below and without a tracker;
# SHARD=0/12 runs half of those episodes (every 12th: 50 per predictor and point).
# One folder per point and predictor under results/closed_loop/tracker/; resumable (covnav run
# skips the episodes a folder holds); wall times to results/closed_loop/wall_times.tsv.
# The _inflate points: the robot inflates its predictions by its tracker's noise (what keeping
# the promise under noise would take). Two workers side by side on two cores:
#   PREDICTORS=recommended scripts/tracker_runs.sh & PREDICTORS=cv scripts/tracker_runs.sh
# Usage: [ONLY="label ..."] [PREDICTORS="recommended cv"] scripts/tracker_runs.sh
set -uo pipefail
cd "$(dirname "$0")/.."
covnav=${COVNAV:-build/bin/covnav}
out=results/closed_loop/tracker
sets=(scenarios/data/closed_loop/{eth,hotel,univ,zara1,zara2}.yaml)
times=results/closed_loop/wall_times.tsv
mkdir -p "$out"
points=(  # one setting of each kind first, so a run that stops early has covered each
  "perfect|"
  "noise0.2|--tracker-noise 0.2"
  "dropout0.3|--tracker-dropout 0.3"
  "latency300|--tracker-latency-ms 300"
  "range6|--tracker-range 6"
  "ghosts1|--tracker-ghosts 1"
  "noise0.1|--tracker-noise 0.1"
  "noise0.05|--tracker-noise 0.05"
  "dropout0.1|--tracker-dropout 0.1"
  "latency100|--tracker-latency-ms 100"
  "range10|--tracker-range 10"
  "noise0.2_inflate0.2|--tracker-noise 0.2 --tracker-inflate 0.2"
  "noise0.1_inflate0.1|--tracker-noise 0.1 --tracker-inflate 0.1"
)
for p in "${points[@]}"; do
  label=${p%%|*}
  flags=${p#*|}
  if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $label "* ]]; then continue; fi
  for predictor in ${PREDICTORS:-recommended cv}; do
    dir=$out/${label}_$predictor
    shard=${SHARD:-0/6}
    file=$dir/episodes_${shard%/*}of${shard#*/}.jsonl
    if [ -s "$file" ] && [ "$(wc -l < "$file")" -ge $((600 / ${shard#*/})) ]; then continue; fi
    start=$(date +%s)
    # shellcheck disable=SC2086
    nice -n 10 "$covnav" run "${sets[@]}" --predictor "$predictor" --delta 0.05 $flags \
      --shard "$shard" --jobs 1 --out "$dir" --no-progress --no-replays > "$dir.log" 2>&1
    rc=$?
    end=$(date +%s)
    n=$( [ -s "$file" ] && wc -l < "$file" || echo 0)
    printf '%s\t%s\t%s\t%s\t%s\n' "tracker/${label}_$predictor" "$shard" "$n" "$((end - start))" \
      "$(date -u +%FT%TZ)" >> "$times"
    [ $rc -eq 0 ] || echo "tracker_runs: $label $predictor failed (rc $rc), see $dir.log" >&2
  done
done
