#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz; clang-14, ASan + UBSan, in build-asan/ through
# scripts/sanitize.sh --build-only) and runs each for SECONDS, one after the other, from its seed
# corpus (tests/fuzz/corpus/<target>/; new inputs go to build-asan/fuzz/corpus/<target>/, crashes
# to build-asan/fuzz/findings/<target>/). Exits non-zero on the first finding.
# Usage: scripts/fuzz.sh SECONDS [TARGET...]   (default: every target)
# Each finding becomes a regression test (a file in tests/data/bad or a unit test) and a fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(fuzz_trajectory_reader fuzz_scenario_loader fuzz_model_file)
bash scripts/sanitize.sh --build-only
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  work=build-asan/fuzz/corpus/$t findings=build-asan/fuzz/findings/$t
  mkdir -p "$work" "$findings"
  echo "== fuzz: $t for $seconds s"
  # -max_len: 64 KiB covers the seeds (the largest, a model archive, is 12 KB) and lets the
  # fuzzer grow files past them; -timeout: an input taking 10 s is a finding (a hang).
  build-asan/fuzz/"$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work" "tests/fuzz/corpus/$t" 2>&1 \
    | grep -vE '^#[0-9]+\s+(NEW|REDUCE|pulse)' || { echo "fuzz: $t FAILED (see $findings/)"; exit 1; }
done
