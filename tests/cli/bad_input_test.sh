#!/usr/bin/env bash
# The bad-input corpus (tests/data/bad/, docs/input_errors.md): runs the covnav command of every
# manifest row on its file and checks the expected error text, a non-zero exit below 124 (1 for
# an input error, 2 for a usage error: no signal, no timeout within 10 s; the exact code where the
# row's fifth column gives it) and that nothing was written. Rows that need the ETH/UCY data
# ({data}) are skipped, and counted, when it is not there.
# Usage: bad_input_test.sh PATH/TO/covnav
set -u
covnav=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
bad=$here/data/bad
repo=$(cd "$here/.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0; skipped=0
data=${COVNAV_DATA:-$repo/../shared/data/eth_ucy}
# A good tracks file for the rows that test model files.
awk 'BEGIN { for (f = 0; f < 12; f++) for (id = 1; id <= 3; id++)
  printf "%d\t%d\t%.3f\t%.3f\n", 10 * f, id, 0.5 * f + id, 0.1 * f * id }' > "$tmp/tracks.txt"
row=0
while IFS=$'\t' read -r file install_as command expected want_rc; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  row=$((row + 1))
  if [[ "$command" == *"{data}"* && ! -d "$data" ]]; then skipped=$((skipped + 1)); continue; fi
  src=$bad/$file
  [[ "$file" == @* ]] && src=$repo/${file#@}
  if [ ! -e "$src" ]; then echo "FAIL: row $row: no file $src"; fails=$((fails + 1)); continue; fi
  out_dir=$tmp/out$row; models=$repo/models
  if [ "$install_as" != "-" ]; then
    # A models folder of the shipped files with this row's file in place of one of them.
    models=$tmp/models$row; mkdir -p "$models"
    for m in "$repo"/models/*; do ln -s "$m" "$models/"; done
    rm -f "$models/$install_as"; cp "$src" "$models/$install_as"
  fi
  cmd=${command//\{file\}/$src}; cmd=${cmd//\{out\}/$out_dir}; cmd=${cmd//\{models\}/$models}
  cmd=${cmd//\{tracks\}/$tmp/tracks.txt}; cmd=${cmd//\{data\}/$data}
  read -r -a argv <<<"$cmd"
  out=$(cd "$tmp" && timeout 10 "$covnav" "${argv[@]}" 2>&1); rc=$?
  if [ "$rc" -eq 0 ] || [ "$rc" -ge 124 ] || ! grep -qF -- "$expected" <<<"$out" ||
     { [ -n "$want_rc" ] && [ "$rc" -ne "$want_rc" ]; } || [ -e "$out_dir" ]; then
    echo "FAIL: $file: covnav $cmd exited $rc (want ${want_rc:-1 or 2}), wrote ${out_dir##*/}: $([ -e "$out_dir" ] && echo yes || echo no), output lacks '$expected':"
    echo "$out" | tail -3
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
done < "$bad/manifest.tsv"
echo "bad input: $passes passed, $fails failed$([ "$skipped" -gt 0 ] && echo ", $skipped skipped (no ETH/UCY data at $data)")"
[ "$fails" -eq 0 ] && [ "$passes" -ge 30 ]
