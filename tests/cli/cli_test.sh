#!/usr/bin/env bash
# End-to-end checks of the covnav command line: help, exit codes, error messages, --test-file.
# Usage: cli_test.sh PATH/TO/covnav
set -u
covnav=$1
fails=0; passes=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

expect() {  # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  local out rc
  out=$("$@" 2>&1); rc=$?
  if ! [[ "$rc" =~ ^($code)$ ]] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: '$*' exited $rc (want $code), output lacks /$pattern/:"; echo "$out" | tail -5
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
}

expect 0 "evaluate" -- "$covnav" --help
expect 0 "--predictor" -- "$covnav" evaluate --help
expect 0 "--split" -- "$covnav" train --help
expect 2 "" -- "$covnav"
expect 2 "bogus" -- "$covnav" evaluate --predictor cv --split eth --bogus
expect 2 "split" -- "$covnav" evaluate --predictor cv --split nowhere
expect 2 "unknown predictor 'nope'" -- "$covnav" evaluate --predictor nope --split eth
expect 2 "bootstrap" -- "$covnav" evaluate --predictor cv --split eth --bootstrap 1
expect 1 "data folder not found.*--data DIR" -- "$covnav" evaluate --predictor cv --split eth --data "$tmp/none"
expect 2 "model" -- "$covnav" train nomodel --split eth
expect 2 "threads" -- "$covnav" train covnet --split eth --threads 0
expect 2 "repeats" -- "$covnav" bench predict --repeats 0
expect 2 "min-seconds" -- "$covnav" bench predict --min-seconds nan
expect 2 "agents" -- "$covnav" bench predict --agents 0
expect 2 "unknown predictor 'nope'" -- "$covnav" bench predict --predictor nope
expect 2 "method" -- "$covnav" calibrate nomethod --base cv --split eth
expect 2 "unknown predictor 'nope'" -- "$covnav" calibrate gsm --base nope --split eth
expect 2 "part" -- "$covnav" evaluate --predictor cv --split eth --part train
expect 2 "prior-strengths has no effect without --part nested" -- "$covnav" evaluate --predictor cv_igsm --split eth --prior-strengths 3
expect 2 "forgettings" -- "$covnav" evaluate --predictor cv_igsm --split eth --part nested --forgettings 1.5

# A data root of synthetic files: bad input gets file:line, good input gets its own row.
mkdir -p "$tmp/data/eth/train" "$tmp/data/eth/val" "$tmp/data/eth/test"
awk 'BEGIN { for (f = 0; f < 30; f++) for (id = 1; id <= 3; id++)
  printf "%d.0\t%d.0\t%.3f\t%.3f\n", 10 * f, id, 0.5 * f + id, 0.1 * f * id }' > "$tmp/good.txt"
for p in train val test; do cp "$tmp/good.txt" "$tmp/data/eth/$p/scene.txt"; done
printf '10\t1\t0\t0\n20\t1\tnan\t0\n' > "$tmp/bad.txt"
expect 1 "bad.txt:2: field 'x' is not finite" -- "$covnav" evaluate --predictor cv --split eth \
  --data "$tmp/data" --test-file "$tmp/bad.txt" --no-progress
expect 0 "\| cv \| good \| all \| 1 \| 33 \(3\) \|" -- "$covnav" evaluate --predictor cv --split eth \
  --data "$tmp/data" --test-file "$tmp/good.txt" --json "$tmp/out.json" --plot "$tmp/plots" \
  --dump "$tmp/dump" --no-progress
# --dump: one line per scored target with its truth (33 on the test file).
[ "$(grep -c '"truth"' "$tmp/dump/cv_good.jsonl")" -eq 33 ] && [ -s "$tmp/dump/cv_eth.jsonl" ] \
  && passes=$((passes + 1)) || { echo "FAIL: evaluate --dump"; fails=$((fails + 1)); }

# covnav predict: one line per agent and t0, on the 0.4 s file and on a 10 Hz file of the same walks.
expect 0 "wrote .*3 agent predictions at 1 t0" -- "$covnav" predict --predictor cv \
  --tracks "$tmp/good.txt" --t0 8 --out "$tmp/pred.jsonl"
[ "$(grep -c '"covariances"' "$tmp/pred.jsonl")" -eq 3 ] && grep -q '"t0_s":8.0' "$tmp/pred.jsonl" \
  && passes=$((passes + 1)) || { echo "FAIL: predict JSON Lines"; fails=$((fails + 1)); }
awk 'BEGIN { for (f = 0; f < 120; f++) for (id = 1; id <= 3; id++)
  printf "%d\t%d\t%.4f\t%.4f\n", f, id, 0.125 * f + id, 0.025 * f * id }' > "$tmp/fast.txt"
expect 0 "wrote .*6 agent predictions at 2 t0" -- "$covnav" predict --predictor covnet \
  --tracks "$tmp/fast.txt" --frame-step 1 --frame-dt 0.1 --t0 8 --t0 10 --out "$tmp/fast.jsonl"
expect 1 "oracle" -- "$covnav" predict --predictor sfm_gtgoal --tracks "$tmp/good.txt" --out "$tmp/o.jsonl"
expect 1 "no agent is observed" -- "$covnav" predict --predictor cv --tracks "$tmp/good.txt" \
  --t0 100 --out "$tmp/late.jsonl"
[ -s "$tmp/out.json" ] && grep -q '"per_horizon"' "$tmp/out.json" && [ -s "$tmp/plots/ppei_good.svg" ] \
  && passes=$((passes + 1)) || { echo "FAIL: JSON or plot missing"; fails=$((fails + 1)); }

# covnav plan: a synthetic scenario end to end (determinism: determinism_test.sh).
scen=$(dirname "$0")/../../scenarios/data
expect 2 "delta" -- "$covnav" plan --scenario "$scen/plaza.yaml" --delta 2
expect 2 "risk-model" -- "$covnav" plan --scenario "$scen/plaza.yaml" --risk-model margin:x
expect 2 "miscoverage must be a number in" -- "$covnav" plan --scenario "$scen/plaza.yaml" \
  --risk-model set:1.5
# The set model builds a conformal predictor at its alpha: a level the calibration data cannot
# support is refused before planning.
expect 1 "below the smallest" -- "$covnav" plan --scenario "$scen/plaza.yaml" \
  --predictor cv_conf --risk-model set:0.0001 --iterations 50 --out "$tmp/plan_set"
printf 'covnav_scenario: 1\nname: x\nmap: {bounds: {min: [0, 0], max: [1, 1]}}\ndelta: 0.1\n' > "$tmp/bad.yaml"
expect 1 "bad.yaml:1: needs 'start' and 'goal'" -- "$covnav" plan --scenario "$tmp/bad.yaml"
expect '[03]' "covnav plan: plaza" -- "$covnav" plan --scenario "$scen/plaza.yaml" --iterations 300 \
  --out "$tmp/plan_a"
if [ -s "$tmp/plan_a/plan.svg" ] && grep -q '"status"' "$tmp/plan_a/plan.json"; then
  passes=$((passes + 1))
else
  echo "FAIL: plan.svg/plan.json missing"; fails=$((fails + 1))
fi

expect 2 "risk-temporal" -- "$covnav" plan --scenario "$scen/plaza.yaml" --risk-temporal sometimes

# OMPL's own benchmark log, read by Debian's ompl_benchmark_statistics (ompl-demos) when present.
expect 0 "OMPL benchmark log" -- "$covnav" bench planner --planners sst --pedestrians 5 --runs 2 \
  --deadline-ms 20 --reference-ms 50 --cpu-time --ompl-log "$tmp/ompl" --no-progress
if command -v ompl_benchmark_statistics >/dev/null; then
  if (cd "$tmp/ompl" && ompl_benchmark_statistics ompl_5_pedestrians.log -d bench.db >/dev/null 2>&1) &&
     [ -s "$tmp/ompl/bench.db" ]; then
    passes=$((passes + 1))
  else
    echo "FAIL: ompl_benchmark_statistics could not read the OMPL benchmark log"; fails=$((fails + 1))
  fi
fi
# Closed loop: an episode set, two shards merged by covnav report, and --jobs 2 giving the same
# results as the two shards (separate processes, iteration budget).
expect 0 "plaza.yaml: 3 episodes" -- "$covnav" scenarios generate "$scen/plaza.yaml" --episodes 3 \
  --out "$tmp/sets"
[ "$(grep -c -- '- {start:' "$tmp/sets/plaza.yaml")" -eq 3 ] && passes=$((passes + 1)) \
  || { echo "FAIL: scenarios generate wrote no 3 episodes"; fails=$((fails + 1)); }
expect 2 "delta" -- "$covnav" run "$tmp/sets/plaza.yaml" --delta 2
expect 2 "shard" -- "$covnav" run "$tmp/sets/plaza.yaml" --shard 2/2
expect 2 "unknown predictor 'nope'.*oracle" -- "$covnav" run "$tmp/sets/plaza.yaml" --predictor nope
expect 2 "motion" -- "$covnav" run "$tmp/sets/plaza.yaml" --motion teleport
# The diagnostic transforms (docs/closed_loop.md, "Mean against spread"): truemean_ is an oracle.
expect 0 "truemean_cv \+ chance[^|]*\(oracle\)" -- "$covnav" run "$tmp/sets/plaza.yaml" \
  --predictor truemean_cv --predictor sharp_cv --episodes 1 --iterations 50 --refine-iterations 3 \
  --no-replays --out "$tmp/transforms" --no-progress
expect 1 "truemean_cv knows the future of replayed pedestrians only" -- "$covnav" run \
  "$tmp/sets/plaza.yaml" --predictor truemean_cv --motion reactive --episodes 1 --no-replays \
  --out "$tmp/transforms_reactive" --no-progress
expect 2 "unknown base predictor 'nope'" -- "$covnav" run "$tmp/sets/plaza.yaml" --predictor truemean_nope
loop=(--predictor cv --predictor none --episodes 2 --iterations 100 --refine-iterations 3 --no-replays)
for shard in 0/2 1/2; do
  expect 0 "covnav run: shard $shard" -- "$covnav" run "$tmp/sets/plaza.yaml" "${loop[@]}" \
    --shard "$shard" --out "$tmp/loop" --no-progress
done
expect 0 "covnav run: shard 0/1" -- "$covnav" run "$tmp/sets/plaza.yaml" "${loop[@]}" --jobs 2 \
  --out "$tmp/loop_jobs" --no-progress
expect 0 "covnav report: 4 episodes, 2 rows" -- "$covnav" report "$tmp/loop" --out "$tmp/report"
expect 0 "covnav report: 4 episodes, 2 rows" -- "$covnav" report "$tmp/loop_jobs" --out "$tmp/report_jobs"
strip() { grep -v -E '_ms"|"p50_ms"|"p95_ms"|"max_ms"' "$1"; }
if [ -s "$tmp/report/report.md" ] && [ -s "$tmp/report/realized_vs_promised.svg" ] && \
   grep -q '"collision_rate"' "$tmp/report/results.json" && grep -q '"ci95"' "$tmp/report/results.json" && \
   diff <(strip "$tmp/report/results.json") <(strip "$tmp/report_jobs/results.json") >/dev/null; then
  passes=$((passes + 1))
else
  echo "FAIL: covnav report files missing, or --jobs 2 results differ from the two shards"
  fails=$((fails + 1))
fi
expect 1 "does not exist" -- "$covnav" report "$tmp/nowhere"
# --episode K replays one drive of a run as it drove there (its own index, its random streams).
expect 0 "covnav run: shard 0/1" -- "$covnav" run "$tmp/sets/plaza.yaml" --predictor cv --episode 1 \
  --iterations 100 --refine-iterations 3 --no-replays --out "$tmp/one" --no-progress
expect 1 "episode 7: no scenario" -- "$covnav" run "$tmp/sets/plaza.yaml" --predictor cv \
  --episode 7 --no-replays --out "$tmp/seven" --no-progress
if python3 - "$tmp/one/episodes_0of1.jsonl" "$tmp"/loop/episodes_*.jsonl <<'PY'
import json, sys
one = [json.loads(l) for l in open(sys.argv[1])]
full = [json.loads(l) for f in sys.argv[2:] for l in open(f)]
match = [e for e in full if e['episode'] == 1 and e['predictor'] == 'cv']
sys.exit(0 if len(one) == 1 and one[0]['episode'] == 1 and len(match) == 1 and
         one[0]['robot'] == match[0]['robot'] and one[0]['status'] == match[0]['status'] else 1)
PY
then passes=$((passes + 1)); else echo "FAIL: --episode 1 drove otherwise than in the full run"; fails=$((fails + 1)); fi
# Runs that would merge or lose (issue 31, class 5): a resume with other settings, a second run
# of one shard into one folder at once, an empty report, two templates of one output name.
expect 1 "holds episodes run with other settings .*iterations: 100 in the folder, 50 now" -- \
  "$covnav" run "$tmp/sets/plaza.yaml" --predictor cv --episodes 2 --iterations 50 --no-replays \
  --shard 0/2 --out "$tmp/loop" --no-progress
# The refusal is checked against a lock held by util-linux's flock, so it cannot race a run that
# ends early on a fast or a loaded machine; that a running covnav holds the lock is checked next.
mkdir -p "$tmp/busy"
flock "$tmp/busy/.lock_0of1" sleep 60 &
holder=$!
for _ in $(seq 100); do flock -n -E 75 "$tmp/busy/.lock_0of1" true; [ $? -eq 75 ] && break; sleep 0.1; done
expect 1 "shard 0/1 is being run into this folder by another process" -- "$covnav" run \
  "$tmp/sets/plaza.yaml" --predictor cv --iterations 400 --no-replays --out "$tmp/busy" --no-progress
kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
[ ! -e "$tmp/busy/episodes_0of1.jsonl" ] && passes=$((passes + 1)) \
  || { echo "FAIL: the refused run wrote episodes"; fails=$((fails + 1)); }
"$covnav" run "$tmp/sets/plaza.yaml" --predictor cv --episodes 40 --iterations 400 --no-replays \
  --out "$tmp/busy2" --no-progress > "$tmp/busy2.txt" 2>&1 &
busy=$!
for _ in $(seq 300); do [ -s "$tmp/busy2/run_manifest.json" ] && break; sleep 0.1; done
flock -n -E 75 "$tmp/busy2/.lock_0of1" true; held=$?
kill "$busy" 2>/dev/null; wait "$busy" 2>/dev/null
[ "$held" -eq 75 ] && passes=$((passes + 1)) \
  || { echo "FAIL: a running covnav run did not hold its shard lock (flock said $held)"; fails=$((fails + 1)); }
mkdir -p "$tmp/empty_results"
expect 1 "no episodes in" -- "$covnav" report "$tmp/empty_results" --out "$tmp/empty_report"
expect 2 "would both be written to" -- "$covnav" scenarios generate "$scen/plaza.yaml" "$scen/plaza.yaml" \
  --episodes 2 --out "$tmp/sets_twice"
[ ! -e "$tmp/empty_report" ] && [ ! -e "$tmp/sets_twice" ] && passes=$((passes + 1)) \
  || { echo "FAIL: a refused report or generate wrote"; fails=$((fails + 1)); }
expect 1 "replays .*data folder not found \(the given folder .*none\).*--data DIR" -- "$covnav" run "$scen/closed_loop/eth.yaml" --episodes 1 \
  --data "$tmp/none" --out "$tmp/nodata"
# A run stopped while writing: the unfinished last line is dropped and that episode runs again.
printf '{"scenario": "plaza", "epis' >> "$tmp/loop/episodes_0of2.jsonl"
expect 0 "dropping an unfinished last line" -- "$covnav" run "$tmp/sets/plaza.yaml" "${loop[@]}" \
  --shard 0/2 --out "$tmp/loop" --no-progress
expect 0 "covnav report: 4 episodes, 2 rows" -- "$covnav" report "$tmp/loop" --out "$tmp/report2"
# An episode that ended in an internal error (one marked so in a copy of the folder): the resumed
# run reports it, writes its table and exits 1.
cp -r "$tmp/loop" "$tmp/loop_err"
python3 - "$tmp/loop_err/episodes_0of2.jsonl" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
e = json.loads(lines[-1])
e.update(status="error", success=False, collision=False, message="injected")
lines[-1] = json.dumps(e)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
expect 1 "1 episode\(s\) ended in an internal error; their rows are marked ERROR" -- "$covnav" run "$tmp/sets/plaza.yaml" \
  "${loop[@]}" --shard 0/2 --out "$tmp/loop_err" --no-progress

# covnav demo: the recommended predictor with the shipped all5 models through the synthetic
# crossing (one short episode), its picture, replay and summary; bad scenes and missing data.
expect 0 "demo" -- "$covnav" --help
expect 2 "unknown demo scene 'mars'" -- "$covnav" demo --scene mars
expect 2 "episodes" -- "$covnav" demo --episodes 0
expect 2 "--delta: 'nan' is not a number" -- "$covnav" demo --delta nan
expect 2 "--seed: '-1' is out of range \[0, 4294967295\]" -- "$covnav" demo --seed -1
expect 2 "--first-episode: '-1' is out of range" -- "$covnav" demo --first-episode -1
expect 1 "data folder not found.*--data DIR" -- "$covnav" demo --scene eth --data "$tmp/none"
"$covnav" demo --first-episode 1 --episodes 1 --iterations 150 --out "$tmp/demo" --no-progress > "$tmp/demo.txt" 2>&1
demo_rc=$?
[ "$demo_rc" -eq 0 ] && grep -q "predictor recommended = covnet_igsm, models all5 (" "$tmp/demo.txt" && \
  grep -q "^  realized risk  [01] / 1 episodes" "$tmp/demo.txt" && grep -q "^  promised risk" "$tmp/demo.txt" && \
  grep -q "^  latency        per cycle" "$tmp/demo.txt" && grep -q "^  clearance" "$tmp/demo.txt" && \
  [ -s "$tmp/demo/crossing_streams_ep1.svg" ] && grep -q "<script" "$tmp/demo/crossing_streams_ep1.html" && \
  grep -q '"success_rate"' "$tmp/demo/summary.json" && [ "$(wc -l < "$tmp/demo/episodes.jsonl")" -eq 1 ] \
  && passes=$((passes + 1)) || { echo "FAIL: covnav demo (exit $demo_rc):"; tail -20 "$tmp/demo.txt"; fails=$((fails + 1)); }
# Bad options (docs/input_errors.md): one strict parser and one range check in every subcommand,
# exit 2 before any work, naming the flag.
risk=(risk --mean 0,0 --cov 1,0,1 --point 1,0 --radius 0.5)
expect 2 "--samples: '-1' is out of range \[1, 100000000\]" -- "$covnav" "${risk[@]}" --method mc --samples -1
expect 2 "--min-seconds: '1e308' is out of range \[0, 3600\]" -- "$covnav" bench collision --min-seconds 1e308
expect 2 "--min-seconds: '1e308' is out of range \[0, 3600\]" -- "$covnav" bench predict --min-seconds 1e308
expect 2 "--radius: empty value" -- "$covnav" risk --mean 0,0 --cov 1,0,1 --point 1,0 --radius ''
expect 2 "--radius: '0x1' is not a number" -- "$covnav" risk --mean 0,0 --cov 1,0,1 --point 1,0 --radius 0x1
for seeded in "train cv --split eth" "run $tmp/sets/plaza.yaml" "${risk[*]} --method mc"; do
  read -r -a words <<<"$seeded"
  expect 2 "--seed: '-1' is out of range \[0, 4294967295\]" -- "$covnav" "${words[@]}" --seed -1
done
for mean in 0,0, 0,,0; do
  expect 2 "--mean: empty item .*\(a leading, trailing or doubled comma\)" -- "$covnav" risk --mean "$mean" \
    --cov 1,0,1 --point 1,0 --radius 0.5
done
expect 2 "--episodes: '1e3' is not an integer" -- "$covnav" scenarios generate "$scen/plaza.yaml" --episodes 1e3
expect 2 "--t0: '$(printf '9%.0s' {1..32})...' \(404 characters\) is out of the range" -- "$covnav" predict \
  --predictor cv --tracks "$tmp/good.txt" --out "$tmp/never.jsonl" --t0 "$(printf '9%.0s' {1..400})e400"
# Options that would do nothing.
expect 2 "--samples has no effect without --method mc" -- "$covnav" "${risk[@]}" --samples 10
expect 2 "--probe-radius has no effect without --risk-calibration" -- "$covnav" evaluate --predictor cv \
  --split eth --data "$tmp/data" --probe-radius 0.5
expect 2 "--probe-radius: 'nan' is not a number" -- "$covnav" evaluate --predictor cv --split eth \
  --data "$tmp/data" --risk-calibration --probe-radius nan
expect 2 "--goals has no effect without the sfm model" -- "$covnav" train goal --split eth --goals cv
expect 2 "--gammas has no effect without the method aci" -- "$covnav" calibrate gsm --base cv --split eth --gammas 0.01
expect 2 "--held-out has no effect without the method ogsm" -- "$covnav" calibrate gsm --base cv --split eth --held-out scene
expect 2 "held-out" -- "$covnav" calibrate ogsm --base cv --split eth --held-out split
expect 2 "--refine-iterations has no effect" -- "$covnav" run "$tmp/sets/plaza.yaml" --no-refine --refine-iterations 3
# Conflicting options are refused where parsed (issue 31, class 6).
expect 2 "--delta has no effect without the planner \(--controller planner\)" -- "$covnav" run \
  "$tmp/sets/plaza.yaml" --controller orca --delta 0.1 --out "$tmp/never_run"
expect 2 "--deadline-ms has no effect without a deadline budget \(not with --iterations\)" -- "$covnav" plan \
  --scenario "$scen/plaza.yaml" --iterations 100 --deadline-ms 5 --out "$tmp/never_plan"
expect 2 "--cpu-time has no effect without a deadline budget" -- "$covnav" plan \
  --scenario "$scen/plaza.yaml" --iterations 100 --cpu-time --out "$tmp/never_plan"
expect 2 "--shard 0/60000 with --jobs 2 makes sub-shards of 120000, more than 100000" -- "$covnav" run \
  "$tmp/sets/plaza.yaml" --shard 0/60000 --jobs 2 --out "$tmp/never_run"
[ ! -e "$tmp/never_plan" ] && [ ! -e "$tmp/never_run" ] && passes=$((passes + 1)) \
  || { echo "FAIL: a refused plan or run wrote"; fails=$((fails + 1)); }
# Mistyped commands and names.
expect 2 "covnav: unknown command 'evalute'; did you mean 'evaluate'\?" -- "$covnav" evalute --predictor cv
expect 2 "covnav bench: unknown command 'predcit'; did you mean 'predict'\?" -- "$covnav" bench predcit
expect 2 "unknown predictor 'covent'; did you mean 'covnet'\?.*covnav predictors" -- "$covnav" predict \
  --predictor covent --tracks "$tmp/good.txt" --out "$tmp/never.jsonl"
# Output paths checked before the work.
expect 2 "--json: .* is a folder; give a file name" -- "$covnav" evaluate --predictor cv --split eth \
  --data "$tmp/data" --json "$tmp" --no-progress
expect 2 "--models: .*good.txt exists and is not a folder" -- "$covnav" train cv --split eth --data "$tmp/data" \
  --models "$tmp/good.txt"
expect 2 "--out: .*p.jsonl: .*good.txt is not a folder" -- "$covnav" predict --predictor cv \
  --tracks "$tmp/good.txt" --out "$tmp/good.txt/p.jsonl"
[ ! -e "$tmp/never.jsonl" ] && passes=$((passes + 1)) || { echo "FAIL: a refused command wrote"; fails=$((fails + 1)); }
# covnav predictors, and --help pointing to it with the ranges.
expect 0 "covnet$" -- "$covnav" predictors --names
expect 0 "model files: covnet_<set>.pt, sfm_transformer_<set>.json, goal_<set>.pt" -- "$covnav" predictors
expect 0 "sfm_gtgoal  \[oracle" -- "$covnav" predictors
expect 0 "covnav predictors" -- "$covnav" evaluate --help
expect 0 "in \[1, 64\]" -- "$covnav" train --help

# docs/cli.md has a section for every command and subcommand that --help lists: the top level,
# then the groups (the commands docs/cli.md documents by subcommand; each costs one start-up).
subcommands() { "$covnav" "$@" --help | awk '/^Subcommands:/ { f = 1; next } f && /^  [a-z]/ { print $1 }'; }
cli_doc=$(dirname "$0")/../../docs/cli.md
listed=0
while read -r name; do
  listed=$((listed + 1))
  grep -q "^## \`covnav $name\`$" "$cli_doc" || { echo "FAIL: docs/cli.md has no section '## \`covnav $name\`'"; fails=$((fails + 1)); }
done < <(for c in $(subcommands); do
           if grep -q "^## \`covnav $c [a-z-]*\`$" "$cli_doc"; then
             for s in $(subcommands "$c"); do echo "$c $s"; done
           else
             echo "$c"
           fi
         done)
[ "$listed" -ge 15 ] && passes=$((passes + 1)) || { echo "FAIL: only $listed commands found in --help"; fails=$((fails + 1)); }

echo "cli: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
