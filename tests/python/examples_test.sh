#!/usr/bin/env bash
# Runs the examples of examples/python (docs/python.md) with the module of the build tree; each
# must exit 0 and write its PNG into OUT_DIR; the loop example must print its success and promise.
# Usage: examples_test.sh PYTHON EXAMPLES_DIR OUT_DIR (ctest python.Examples sets PYTHONPATH)
set -euo pipefail
python=$1; examples=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
fail() { echo "python examples: FAILED: $*"; exit 1; }
# Two examples read biwi_eth from the shared ETH/UCY data: skipped (77) without it, except in CI.
if ! "$python" -c 'import covnav, sys; sys.exit(covnav.data_root() is None)'; then
  [[ ${CI:-} == true || ${CI:-} == 1 ]] && fail "the ETH/UCY data is missing (set COVNAV_DATA)"
  echo "python examples: skipped, no ETH/UCY data (set COVNAV_DATA)"; exit 77
fi
for example in predict_eth plan_crowd drive_loop; do
  log=$out/$example.log
  "$python" "$examples/$example.py" --out "$out/$example.png" >"$log" 2>&1 \
    || { cat "$log"; fail "$example.py exited non-zero"; }
  cat "$log"
  [[ -s $out/$example.png ]] || fail "$example.py wrote no $out/$example.png"
  [[ $(head -c 8 "$out/$example.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] \
    || fail "$out/$example.png is not a PNG"
done
grep -qE '^success: (True|False)' "$out/drive_loop.log" || fail "drive_loop.py printed no success"
grep -qE '^promised risk: [0-9.]+' "$out/drive_loop.log" || fail "drive_loop.py printed no promise"
echo "python examples: 3 passed, PNGs in $out"
