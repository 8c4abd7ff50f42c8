#!/usr/bin/env bash
# The same seed gives the same JSON: `covnav evaluate`, `covnav plan` and `covnav run` (iteration
# budget) each run twice in separate processes, their JSON compared with the timing fields
# removed. The only fields removed (jq, at any depth):
#   plan:  timings            (PlanResult::timings: setup, search, first solution, refine, total,
#                              wall total, in ms)
#   run:   planning_ms, prediction_ms, refine_ms   (per cycle, episodes_*.jsonl)
#          latency_ms, latency_p95_ms               (per row, results_*.json)
#   evaluate: none (its JSON has no timing field: compared byte for byte).
# Usage: determinism_test.sh PATH/TO/covnav
set -u
covnav=$1
scen=$(dirname "$0")/../../scenarios/data
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
timing='walk(if type == "object" then del(.timings, .planning_ms, .prediction_ms, .refine_ms,
  .latency_ms, .latency_p95_ms) else . end)'

# same WHAT FILE_A FILE_B: the two files are the same JSON (or JSON Lines) without timing fields.
same() {
  local what=$1 a=$2 b=$3
  if [ ! -s "$a" ] || [ ! -s "$b" ]; then
    echo "FAIL: $what: $a or $b missing or empty"; fails=$((fails + 1)); return
  fi
  if diff <(jq -S -c "$timing" "$a") <(jq -S -c "$timing" "$b") > "$tmp/diff.txt"; then
    passes=$((passes + 1))
  else
    echo "FAIL: $what: two runs differ:"; head -c 2000 "$tmp/diff.txt"; echo
    fails=$((fails + 1))
  fi
}
# run NAME -- command...: runs the command, failing the test on a non-zero exit.
run() {
  local name=$1; shift 2
  if ! "$@" > "$tmp/$name.log" 2>&1; then
    echo "FAIL: $name exited non-zero:"; tail -5 "$tmp/$name.log"; fails=$((fails + 1))
  fi
}

# evaluate: a data root of 14 curved, noisy walkers (synthetic_walkers.sh) as the eth split;
# a Gaussian, a calibrated, an online-learning and a sampling predictor, the bootstrap intervals
# and the risk-calibration probes.
. "$(dirname "$0")/synthetic_walkers.sh"
write_walker_root "$tmp/data"
for r in a b; do
  run "evaluate_$r" -- "$covnav" evaluate --predictor cv --predictor covnet_gsm --predictor covnet_ogsm \
    --predictor social_lstm_sampled --split eth --data "$tmp/data" --bootstrap 200 --risk-calibration \
    --json "$tmp/evaluate_$r.json" --no-progress
done
same "covnav evaluate" "$tmp/evaluate_a.json" "$tmp/evaluate_b.json"
cmp -s "$tmp/evaluate_a.json" "$tmp/evaluate_b.json" && passes=$((passes + 1)) \
  || { echo "FAIL: covnav evaluate: the JSON files are not byte-identical"; fails=$((fails + 1)); }

# plan: the plaza scenario with the recommended predictor, refinement on, and the shared-draw
# risk model.
for r in a b; do
  run "plan_$r" -- "$covnav" plan --scenario "$scen/plaza.yaml" --predictor covnet_gsm --iterations 300 \
    --out "$tmp/plan_$r"
  run "plan_shared_$r" -- "$covnav" plan --scenario "$scen/crossing.yaml" --risk-temporal shared-draw \
    --iterations 300 --out "$tmp/plan_shared_$r"
done
same "covnav plan" "$tmp/plan_a/plan.json" "$tmp/plan_b/plan.json"
same "covnav plan (shared-draw)" "$tmp/plan_shared_a/plan.json" "$tmp/plan_shared_b/plan.json"

# run: two generated plaza episodes, the recommended predictor, sampled pedestrians (the seeded
# streams).
run generate -- "$covnav" scenarios generate "$scen/plaza.yaml" --episodes 2 --out "$tmp/sets"
for r in a b; do
  run "run_$r" -- "$covnav" run "$tmp/sets/plaza.yaml" --predictor covnet_gsm --motion sampled \
    --iterations 100 --refine-iterations 3 --no-replays --no-progress --out "$tmp/run_$r"
done
same "covnav run (episodes)" "$tmp/run_a/episodes_0of1.jsonl" "$tmp/run_b/episodes_0of1.jsonl"
same "covnav run (results)" "$tmp/run_a/results_0of1.json" "$tmp/run_b/results_0of1.json"
# The timing fields were there to remove, and nothing else was removed: the stripped files still
# hold every other field (a check that the filter is as narrow as this file says).
if jq -e '.timings.total_ms' "$tmp/plan_a/plan.json" > /dev/null &&
   [ "$(jq -c "$timing | paths" "$tmp/plan_a/plan.json" | wc -l)" -eq \
     "$(jq -c 'del(.timings) | paths' "$tmp/plan_a/plan.json" | wc -l)" ] &&
   head -1 "$tmp/run_a/episodes_0of1.jsonl" | jq -e '.cycle_log[0].planning_ms' > /dev/null; then
  passes=$((passes + 1))
else
  echo "FAIL: the timing fields named here are not where this test expects them"; fails=$((fails + 1))
fi

echo "determinism: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
