#!/usr/bin/env bash
# Opens a closed-loop HTML replay written by `covnav run` in headless Chromium (Debian's
# chromium; --no-sandbox because CI runs as root) and checks that the page's script drew every
# frame without a script error (the replay reports it in #status).
# Usage: replay_browser_test.sh PATH/TO/covnav. Exit 77 (skipped) when chromium is missing, except
# under CI (CI=true or CI=1, as the data tests' runningInCi()), where a missing browser fails.
set -u
covnav=$1
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "replay_browser_test: no chromium (scripts/install-deps.sh installs it)"
  if [ "${CI:-}" = true ] || [ "${CI:-}" = 1 ]; then echo "FAIL: CI needs chromium"; exit 1; fi
  exit 77
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scen=$(dirname "$0")/../../scenarios/data
"$covnav" scenarios generate "$scen/crossing.yaml" --episodes 2 --out "$tmp/sets" >/dev/null || exit 1
"$covnav" run "$tmp/sets/crossing.yaml" --predictor cv --episodes 1 --iterations 100 \
  --refine-iterations 3 --out "$tmp/run" --no-progress >/dev/null || exit 1
page=$(ls "$tmp"/run/replays/*.html | head -1)
[ -s "$page" ] || { echo "FAIL: no replay written"; exit 1; }
frames=$(grep -o '"t":' "$page" | wc -l)
dom=$(timeout 120 "$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" \
  --virtual-time-budget=10000 --dump-dom "file://$page" 2>"$tmp/chromium.log")
status=$(grep -o 'id="status">[^<]*' <<<"$dom" | sed 's/.*>//')
echo "replay_browser_test: $(basename "$page"): $status"
if [[ "$status" =~ ^ok:\ rendered\ ([0-9]+)\ frames,\ ([0-9]+)\ inked ]] && \
   [ "${BASH_REMATCH[1]}" -ge 10 ] && [ "${BASH_REMATCH[2]}" -gt 1000 ]; then
  exit 0
fi
echo "FAIL: the replay did not render (status '$status'); chromium said:"; tail -5 "$tmp/chromium.log"
exit 1
