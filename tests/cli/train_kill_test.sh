#!/usr/bin/env bash
# Training survives SIGKILL: `covnav train covnet_cv` (the cheapest trainer on the shared resumable
# loop, prediction/src/networks/nn_torch.cpp runTrainLoop) on a synthetic data root is killed in the middle
# of epoch 2 and again in the middle of epoch 3, resumed each time with --resume, and:
# - each resume starts at the epoch after the last one the killed run's log reports finished
#   (at most the interrupted epoch is lost);
# - until the training completes, the model file is the previous complete model, byte for byte
#   (never a half-written file); afterwards it is a new file that `covnav predict` loads;
# - the twice-killed training ends with the same model as one uninterrupted training (same seed,
#   one thread): the same best epoch and validation figures, the same predictions.
# Usage: train_kill_test.sh PATH/TO/covnav
set -u
covnav=$1
tmp=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fails=0; passes=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { passes=$((passes + 1)); }

. "$(dirname "$0")/synthetic_walkers.sh"
write_walker_root "$tmp/data"
models=$tmp/models
model=$models/covnet_cv_eth.pt
train=("$covnav" train covnet_cv --split eth --data "$tmp/data" --models "$models" --threads 1 --no-progress)

# The base model (a cv fit) and a previous complete covnet_cv model (one epoch), then a fresh start.
"$covnav" train cv --split eth --data "$tmp/data" --models "$models" --no-progress > "$tmp/cv.log" 2>&1 \
  || { fail "covnav train cv"; cat "$tmp/cv.log"; exit 1; }
"${train[@]}" --epochs 1 > "$tmp/previous.log" 2>&1 || { fail "first training"; cat "$tmp/previous.log"; exit 1; }
cp "$model" "$tmp/previous.pt"
rm -rf "$models/checkpoints"

loads() {  # loads FILE_DIR OUT: covnav predict reads the covnet_cv model of the eth split
  "$covnav" predict --predictor covnet_cv --models "$1" --model-set eth --tracks "$tmp/data/walk.txt" \
    --t0 12 --out "$2" > /dev/null 2>&1
}

# kill_during LOG EPOCH ARGS...: starts the training, waits until LOG reports epoch EPOCH finished
# (the line comes after the epoch's checkpoint), lets the next epoch run for 0.05 s, and kills it
# with SIGKILL. Sets `finished` to the last epoch the log reports finished. An epoch of the
# synthetic data takes about 0.3 s on an idle machine (a 0.5 s wait let it finish there).
kill_during() {
  local log=$1 epoch=$2; shift 2
  "${train[@]}" "$@" > "$log" 2>&1 &
  pid=$!
  local waited=0
  until grep -q "epoch $epoch/3:" "$log"; do
    if ! kill -0 "$pid" 2>/dev/null; then fail "training ended before epoch $epoch:"; tail -3 "$log"; return; fi
    sleep 0.05; waited=$((waited + 1))
    if [ "$waited" -gt 2400 ]; then fail "no epoch $epoch in 120 s"; break; fi
  done
  sleep 0.05
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  pid=""
  finished=$(grep -o "epoch [0-9]*/3:" "$log" | tail -1 | grep -o "[0-9]*/" | tr -d /)
}

# still_previous WHEN: the model file is the previous complete one.
still_previous() {
  if cmp -s "$model" "$tmp/previous.pt"; then ok; else fail "$1: the model file changed before the training finished"; fi
}

kill_during "$tmp/run1.log" 1 --epochs 3
done1=$finished
still_previous "after the kill in epoch 2"
[ -s "$models/checkpoints/covnet_cv_eth.ckpt" ] && ok || fail "no checkpoint after epoch $done1"
kill_during "$tmp/run2.log" 2 --epochs 3 --resume
done2=$finished
if grep -q "resumed from .*covnet_cv_eth.ckpt at epoch $((done1 + 1)) " "$tmp/run2.log"; then ok
else fail "the first resume does not start at epoch $((done1 + 1)):"; grep -m1 resumed "$tmp/run2.log"; fi
still_previous "after the kill in epoch 3"
"${train[@]}" --epochs 3 --resume > "$tmp/run3.log" 2>&1 || fail "the last resume failed: $(tail -2 "$tmp/run3.log")"
if grep -q "resumed from .*covnet_cv_eth.ckpt at epoch $((done2 + 1)) " "$tmp/run3.log"; then ok
else fail "the second resume does not start at epoch $((done2 + 1)):"; grep -m1 resumed "$tmp/run3.log"; fi
# Never an epoch twice: each epoch is finished by exactly one of the three runs.
for e in 1 2 3; do
  n=$(cat "$tmp/run1.log" "$tmp/run2.log" "$tmp/run3.log" | grep -c "epoch $e/3:")
  [ "$n" -eq 1 ] && ok || fail "epoch $e finished $n times over the three runs"
done
if ! cmp -s "$model" "$tmp/previous.pt" && loads "$models" "$tmp/resumed.jsonl"; then ok
else fail "the finished training left no new loadable model"; fi

# One uninterrupted training gives the same model.
mkdir -p "$tmp/straight"
cp "$models/cv_eth.json" "$tmp/straight/"
"$covnav" train covnet_cv --split eth --data "$tmp/data" --models "$tmp/straight" --threads 1 --no-progress \
  --epochs 3 > "$tmp/straight.log" 2>&1 || fail "uninterrupted training failed"
summary() { grep "train / .* val samples" "$1" | sed -E 's/, [0-9.]+ s( .*)?$//'; }
if [ -n "$(summary "$tmp/run3.log")" ] && [ "$(summary "$tmp/run3.log")" = "$(summary "$tmp/straight.log")" ] &&
   loads "$tmp/straight" "$tmp/straight.jsonl" && cmp -s "$tmp/resumed.jsonl" "$tmp/straight.jsonl"; then ok
else
  fail "resumed and uninterrupted trainings differ:"; summary "$tmp/run3.log"; summary "$tmp/straight.log"
fi

echo "train kill: $passes passed, $fails failed (killed after epochs $done1 and $done2)"
[ "$fails" -eq 0 ]
